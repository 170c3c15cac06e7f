#!/usr/bin/env bash
# The checks beyond the test suite, run by CI after scripts/test.sh:
#   1. the whole ctest suite built with AddressSanitizer + UndefinedBehavior-
#      Sanitizer (the `sanitize` preset, -O1), UBSan halting on the first error;
#   2. the threaded tests (the IK thread pool, the black box's evaluation
#      threads, the job runner's pools) built with ThreadSanitizer (`tsan`);
#   3. each libFuzzer target for a bounded time from its corpus
#      (tests/fuzz/run.sh).
# Any finding fails the run. Needs scripts/bootstrap.sh's packages.
#
#   bash scripts/check.sh [FUZZ_SECONDS_EACH]    # default 30
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

build() {  # preset [targets...]
  local preset=$1 dir=build-$1
  shift
  cmake --preset "$preset" >/dev/null
  if ! cmake --build "$dir" -j"$jobs" ${1:+--target "$@"} >"$dir/check-build.log" 2>&1; then
    grep -E "error|warning:|Error" "$dir/check-build.log" | head -40 >&2
    echo "check: the $preset build failed (log: $dir/check-build.log)" >&2
    exit 1
  fi
}

# Left out of the sanitized suite: the tests labelled `slow` (repeated whole
# searches, over a minute each sanitized) and `timing` (a release build's wall
# time) - the labels and why are in tests/CMakeLists.txt.
echo "check: ASan + UBSan suite (all but the repeated-search tests)" >&2
build sanitize
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -LE "slow|timing" -E "^Mpi\."
# The MPI tests without leak checking: Open MPI's runtime itself leaks by
# LeakSanitizer's count (its plugins, hwloc, opal: 122 kB in 3,360
# allocations in a 10-structure run); memory errors and UB are still fatal.
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -LE "slow|timing" -R "^Mpi\."

echo "check: TSan threaded tests" >&2
build tsan solver_tests
threaded='ThreadPool.*:Ik.*:BlackBox.*:JointSparse.SameResultOnAnyThread:StructureSolve.TheFrontDoesNotDependOnTheThreads'
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 build-tsan/tests/solver_tests --gtest_filter="$threaded" \
  --gtest_brief=1

echo "check: fuzz targets" >&2
bash tests/fuzz/run.sh "${1:-30}"
echo "check: all clean" >&2
