#!/usr/bin/env bash
# `cmake --install` of a build into a temporary prefix, and a 10-line consumer
# (tests/install/consumer) built against it with find_package(rdopt) at the
# compiler's default C++ standard: the consumer, the installed rdopt and the
# installed Python module must agree on a design's E_task.
#
#   tests/install/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix/install.log"
cmake -S "$src/tests/install/consumer" -B "$prefix/consumer" -DCMAKE_PREFIX_PATH="$prefix" > "$prefix/configure.log"
cmake --build "$prefix/consumer" > "$prefix/build.log" 2>&1 || { cat "$prefix/build.log"; exit 1; }
problem="$src/problems/arm.yaml"
consumer=$("$prefix/consumer/app" "$problem")
cli=$("$prefix/bin/rdopt" eval --problem "$problem" --modules "P F O F O F" --lengths 0.1,0.05,0.2,0.1,0.15,0.045 |
      awk '/^E_task/ {print $2}')
version=$("$prefix/bin/rdopt" --version | awk '{print $2}')
echo "consumer: $consumer; installed rdopt: E_task $cli, version $version"
[[ "$consumer" == "rdopt $version E_task $cli" ]] || { echo "FAIL: the consumer and the installed rdopt disagree"; exit 1; }
# The Python module, where the build has one: below the prefix, where that
# interpreter looks for packages of a prefix.
if ls "$build"/python/rdopt*.so > /dev/null 2>&1; then
  module=$(find "$prefix" -name 'rdopt*.so' -path '*python3*')
  [[ -n "$module" ]] || { echo "FAIL: no Python module installed"; exit 1; }
  py=$(PYTHONPATH=$(dirname "$module") /usr/bin/python3 -c "
import rdopt
p = rdopt.load_problem('$problem')
r = rdopt.evaluate(p, 'P F O F O F', [0.1, 0.05, 0.2, 0.1, 0.15, 0.045])
print(rdopt.__version__, f'{r.e_task:.6f}')")
  echo "python module ($(realpath --relative-to="$prefix" "$module")): $py"
  [[ "$py" == "$version $cli" ]] || { echo "FAIL: the installed Python module disagrees"; exit 1; }
fi
echo "PASS"
