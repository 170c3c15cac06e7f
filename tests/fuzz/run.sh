#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan, UBSan) and runs
# each for a bounded time from its corpus in tests/fuzz/corpus/ (the committed
# seeds, every crash found so far among them, are run first). A crash, a leak
# or an undefined behaviour fails the run and leaves the input in
# build-fuzz/findings/.
#
#   bash tests/fuzz/run.sh [SECONDS_EACH]     # default 30
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-30}
cmake --preset fuzz >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_problem fuzz_mesh fuzz_result fuzz_store >/dev/null
mkdir -p build-fuzz/findings
status=0
for target in problem mesh result store; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/$target/* "$work"/
  max_len=8192
  [[ $target == store ]] && max_len=32768
  if build-fuzz/tests/fuzz/fuzz_$target -max_total_time="$seconds" -max_len=$max_len -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix=build-fuzz/findings/$target- "$work" > build-fuzz/fuzz_$target.log 2>&1; then
    echo "fuzz_$target: $(grep -o 'Done [0-9]* runs in [0-9]* second(s)' build-fuzz/fuzz_$target.log | tail -1), no finding"
  else
    echo "fuzz_$target: FOUND a failure (build-fuzz/fuzz_$target.log, input in build-fuzz/findings/):"
    grep -E "ERROR|SUMMARY" build-fuzz/fuzz_$target.log | head -5
    status=1
  fi
  rm -rf "$work"
done
exit $status
