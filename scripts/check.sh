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

# Left out of the sanitized suite (each over a minute there, 3-9 min for some;
# the whole suite would take ~45 min on 2 cores): the tests that run whole
# searches again and again to compare fronts - determinism across workers,
# the clock, resumes against uninterrupted runs. Their code runs sanitized in
# the tests kept (every command, a resumed run, a stopped worker killed at
# the silence limit, the enumeration and the hybrid against it).
slow='Hybrid\.SameSeed|Hybrid\.AHungWorker|Hybrid\.AStructureBudgets|Enumerate\.AResumed|Enumerate\.TheFirstFill'
slow+='|Cli\.AnInfiniteTime|Cli\.AKilled|Cli\.AComplete'
# 16 resumes of a damaged store per method; its checks run sanitized in
# Cli.ATamperedStoreIsRefusedNotACrash and the store fuzzer.
slow+='|Store\.ADamaged'
# The catalog task end to end (a hybrid and a black-box run, ~280 s sanitized);
# its catalog code runs sanitized in the model, problems and structure tests.
slow+='|Cli\.ACatalogsTask'
# Every representative of the paper's fronts through rdopt export and
# mujoco-compile (~150 s sanitized); the writers run sanitized in export_tests,
# rdopt export in CliExport.ExportWritesTheRunsUrdfOfADesign.
slow+='|CliExport\.MujocoLoads'
# Nor the two that assert a release build's wall time (a stopped worker does
# not hold a 5-s run past 9 s; a 1,200-target black box ends near its 3 s):
# sanitized, one evaluation can take longer than the margin.
slow+='|Cli\.AStoppedWorker|Cli\.ATimedBlackbox'
# Under mpirun, one MPI front comparison and the resume checks run sanitized
# (below); the black box's, the enumeration's and the killed rank's are
# the repeated-search kind.
slow+='|Mpi\.TheBlackBox|Mpi\.TheEnumeration|Mpi\.AKilled'

echo "check: ASan + UBSan suite (all but the repeated-search tests)" >&2
build sanitize
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -E "$slow|Mpi\."
# The MPI tests without leak checking: Open MPI's runtime itself leaks by
# LeakSanitizer's count (its plugins, hwloc, opal: 122 kB in 3,360
# allocations in a 10-structure run); memory errors and UB are still fatal.
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -R "Mpi\." -E "$slow"

echo "check: TSan threaded tests" >&2
build tsan solver_tests
threaded='ThreadPool.*:Ik.*:BlackBox.*:JointSparse.SameResultOnAnyThread:StructureSolve.TheFrontDoesNotDependOnTheThreads'
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 build-tsan/tests/solver_tests --gtest_filter="$threaded" \
  --gtest_brief=1

echo "check: fuzz targets" >&2
bash tests/fuzz/run.sh "${1:-30}"
echo "check: all clean" >&2
