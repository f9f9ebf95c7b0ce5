#!/usr/bin/env bash
# The algorithms test suite built with AddressSanitizer and UBSan
# (-DPENUMBRA_SANITIZE=ON, -O1) in build-asan/, run in one shard per core
# with leak detection on and the first report fatal. Not part of CI: about
# seven times the ordinary suite's time (docs/robustness.md §5).
#   tools/sanitize.sh [extra gtest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/bootstrap.sh > /dev/null
build=${PENUMBRA_ASAN_BUILD_DIR:-build-asan}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" -DPENUMBRA_SANITIZE=ON -DPENUMBRA_BUILD_BENCHMARKS=OFF > /dev/null
fi
ninja -C "$build" penumbra_algorithms_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tools/ubsan.supp
shards=$(nproc)
pids=()
for ((i = 0; i < shards; ++i)); do
  GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i "$build/tests/penumbra_algorithms_tests" --gtest_brief=1 "$@" \
    > "$build/sanitized-shard-$i.log" 2>&1 &
  pids+=($!)
done
status=0
for ((i = 0; i < shards; ++i)); do
  if wait "${pids[$i]}"; then
    echo "shard $i: $(grep -E '^\[  PASSED  \]' "$build/sanitized-shard-$i.log" || true)"
  else
    status=1
    echo "shard $i failed: see $build/sanitized-shard-$i.log" >&2
    tail -n 30 "$build/sanitized-shard-$i.log" >&2
  fi
done
exit $status
