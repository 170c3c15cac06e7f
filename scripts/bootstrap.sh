#!/usr/bin/env bash
# Installs rdopt's Debian dependencies where missing (idempotent: a second run
# only checks) and builds it into build/. Run as root (or with sudo available).
#
#   bash scripts/bootstrap.sh            # install what is missing, build
#   RDOPT_BUILD_TYPE=Debug bash scripts/bootstrap.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libeigen3-dev coinor-libipopt-dev libceres-dev libsuitesparse-dev
  liburdfdom-dev liburdfdom-tools libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  libsqlite3-dev pybind11-dev python3-dev python3-optuna python3-numpy
  librsvg2-bin chromium python3-matplotlib
  clang libclang-rt-14-dev faketime
  libopenmpi-dev openmpi-bin
  libmujoco-dev libmujoco-samples
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "bootstrap: need root to install: ${missing[*]}" >&2; exit 2; }
    sudo="sudo"
  fi
  echo "bootstrap: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  # Try without refreshing the package lists first (fast when they are
  # current), then with.
  if ! $sudo apt-get install -y --no-install-recommends "${missing[@]}" >/tmp/rdopt-apt.log 2>&1; then
    $sudo apt-get update >>/tmp/rdopt-apt.log 2>&1
    $sudo apt-get install -y --no-install-recommends "${missing[@]}" >>/tmp/rdopt-apt.log 2>&1 || {
      tail -20 /tmp/rdopt-apt.log >&2
      echo "bootstrap: apt-get install failed (log: /tmp/rdopt-apt.log)" >&2
      exit 2
    }
  fi
fi

# Warnings are errors here (and so in CI); a plain cmake build only warns.
cmake -S . -B build -DCMAKE_BUILD_TYPE="${RDOPT_BUILD_TYPE:-Release}" -DRDOPT_WARNINGS_AS_ERRORS=ON >/dev/null
if ! cmake --build build -j"$(nproc)" > build/bootstrap-build.log 2>&1; then
  grep -E "error|warning:|Error" build/bootstrap-build.log | head -40 >&2
  echo "bootstrap: build failed (log: build/bootstrap-build.log)" >&2
  exit 1
fi
echo "bootstrap: built build/cli/rdopt" >&2
