#!/usr/bin/env bash
# `cmake --install` of a build into a temporary prefix, and a 10-line consumer
# (tests/install/consumer) built against it with find_package(rdopt) at the
# compiler's default C++ standard: the consumer, the installed rdopt and the
# installed Python module must agree on a design's E_task. The installed
# headers are the API: all below include/rdopt/, each including only the
# standard library, Eigen and other installed rdopt headers, and each
# compiling on its own.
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
# The API's shape: include/ holds rdopt/ alone; no header includes a private
# dependency (yaml-cpp, Ceres, Ipopt, ...) or a header that was not installed.
[[ "$(ls "$prefix/include")" == "rdopt" ]] || { echo "FAIL: include/ holds $(ls "$prefix/include")"; exit 1; }
headers=$(cd "$prefix/include" && find rdopt -name '*.hpp' | sort)
bad=0
for h in $headers; do
  while read -r inc; do
    case "$inc" in
      \<Eigen/*\> | \<sys/types.h\>) ;;
      \<rdopt/*\> | \"rdopt/*\")
        f=${inc:1:${#inc}-2}
        [[ -f "$prefix/include/$f" ]] || { echo "FAIL: $h includes $inc, which is not installed"; bad=1; } ;;
      \<*/*\> | \<*.h\> | \"*) echo "FAIL: $h includes $inc (not the standard library, Eigen or rdopt)"; bad=1 ;;
    esac
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*\([<"][^>"]*[>"]\).*/\1/p' "$prefix/include/$h")
done
[[ $bad == 0 ]] || exit 1
n=$(echo "$headers" | wc -l)
eigen=$(pkg-config --cflags eigen3)
for h in $headers; do
  echo "#include <$h>" | c++ -std=c++20 -fsyntax-only -I"$prefix/include" $eigen -x c++ - ||
    { echo "FAIL: <$h> does not compile on its own"; exit 1; }
done
echo "installed headers: $n below include/rdopt/, each compiling on its own with only Eigen"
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
