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
  libsqlite3-dev zlib1g-dev pybind11-dev python3-dev python3-optuna python3-numpy
  librsvg2-bin chromium python3-matplotlib
  clang libclang-rt-14-dev clang-format faketime
  libopenmpi-dev openmpi-bin
  libmujoco-dev libmujoco-samples libjs-three
  libfcl-dev
)
# Node for the report's browser test: Debian's, unless a node and npm are there already.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

say() { echo "bootstrap: $*" >&2; }

# apt-get's output kept in the log; a line on stderr every 25 packages
# downloaded, unpacked and set up, with the minutes so far.
apt_progress() {
  awk -v start="$(date +%s)" '
    function report(what, n) {
      if (n % 25 == 0 || n == total) {
        printf "bootstrap: apt: %s %d of %s packages (%d min)\n", what, n, total ? total : "?", (systime() - start) / 60 > "/dev/stderr"
        fflush("/dev/stderr")
      }
    }
    { for (i = 1; i < NF; i++) if ($(i + 1) == "newly") total = $i }
    /^Get:/ { report("downloaded", ++got) }
    /^Unpacking / { report("unpacked", ++unpacked) }
    /^Setting up / { report("set up", ++set_up) }
  '
}

apt_install() {
  $sudo apt-get install -y --no-install-recommends "$@" 2>&1 | tee -a /tmp/rdopt-apt.log | apt_progress
}

if ((${#missing[@]})); then
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "bootstrap: need root to install: ${missing[*]}" >&2; exit 2; }
    sudo="sudo"
  fi
  say "installing ${#missing[@]} Debian packages with their dependencies: ${missing[*]}"
  if ((${#missing[@]} > 10)); then
    say "(on a fresh Debian 12 that is ~440 packages, ~2.9 GB on disk, 10-25 min)"
  fi
  say "log: /tmp/rdopt-apt.log"
  export DEBIAN_FRONTEND=noninteractive
  : >/tmp/rdopt-apt.log
  # Try without refreshing the package lists first (fast when they are
  # current), then with.
  if ! apt_install "${missing[@]}"; then
    say "refreshing the package lists (apt-get update)"
    $sudo apt-get update >>/tmp/rdopt-apt.log 2>&1
    apt_install "${missing[@]}" || {
      tail -20 /tmp/rdopt-apt.log >&2
      echo "bootstrap: apt-get install failed (log: /tmp/rdopt-apt.log)" >&2
      exit 2
    }
  fi
  say "packages installed"
fi

# puppeteer-core (npm) drives Debian's chromium in the report's test.
if [[ ! -d build/npm/node_modules/puppeteer-core ]]; then
  say "installing puppeteer-core from npm into build/npm (~10 MB, ~1 min)"
  mkdir -p build/npm
  npm install --prefix build/npm --no-audit --no-fund --loglevel=error puppeteer-core@23.9.0 >/tmp/rdopt-npm.log 2>&1 || {
    tail -20 /tmp/rdopt-npm.log >&2
    echo "bootstrap: npm install puppeteer-core failed (log: /tmp/rdopt-npm.log)" >&2
    exit 2
  }
fi

# The build's log kept in build/; a line on stderr at every tenth of it.
build_progress() {
  awk -v start="$(date +%s)" '
    match($0, /^\[ *[0-9]+%\]/) {
      p = substr($0, RSTART + 1, RLENGTH - 2) + 0
      if (p >= shown + 10) {
        shown = p - p % 10
        printf "bootstrap: build %d%% (%d min)\n", shown, (systime() - start) / 60 > "/dev/stderr"
        fflush("/dev/stderr")
      }
    }'
}

# Warnings are errors here (and so in CI); a plain cmake build only warns.
say "configuring and building rdopt into build/ (a first build takes 5-15 min on 2 cores; log: build/bootstrap-build.log)"
cmake -S . -B build -DCMAKE_BUILD_TYPE="${RDOPT_BUILD_TYPE:-Release}" -DRDOPT_WARNINGS_AS_ERRORS=ON >/dev/null
if ! cmake --build build -j"$(nproc)" 2>&1 | tee build/bootstrap-build.log | build_progress; then
  grep -E "error|warning:|Error" build/bootstrap-build.log | head -40 >&2
  echo "bootstrap: build failed (log: build/bootstrap-build.log)" >&2
  exit 1
fi
say "built build/cli/rdopt"
