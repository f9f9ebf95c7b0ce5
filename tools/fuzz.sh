#!/usr/bin/env bash
# Fuzzing (issue 8, item 4), not part of CI: builds the libFuzzer targets of
# fuzz/ with clang, AddressSanitizer and UBSan in build-fuzz/, replays the
# kept regression inputs, then fuzzes each target for a bounded time.
#
#   tools/fuzz.sh [SECONDS_PER_TARGET]     (default 300)
#
# Corpora grow in build-fuzz/corpus/<target>/ (seeded from the scenes in
# data/ and tests/); a crashing input lands in build-fuzz/findings/. Keep it
# in fuzz/regressions/<target>/ once fixed, and for the geometry target add
# the scene it prints as a hard case in data/hard/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
# Debian 12's clang (14) with its libFuzzer runtime: apt-get install clang
# libclang-rt-14-dev (or the versioned clang-16 ...: set PENUMBRA_FUZZ_CXX/CC).
cxx=${PENUMBRA_FUZZ_CXX:-clang++}
cc=${PENUMBRA_FUZZ_CC:-clang}
command -v "$cxx" > /dev/null || { echo "error: tools/fuzz.sh needs $cxx (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
build=${PENUMBRA_FUZZ_BUILD_DIR:-build-fuzz}
CC=$cc CXX=$cxx cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DPENUMBRA_SANITIZE=ON -DPENUMBRA_BUILD_FUZZ=ON -DPENUMBRA_BUILD_BENCHMARKS=OFF > /dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
# CGAL downcasts its DCEL records by design (tools/ubsan.supp says why).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tools/ubsan.supp}
# The scene layer's tests under the same sanitizers first (minutes to build).
ninja -C "$build" penumbra_sanitized_scene_tests
"$build/fuzz/penumbra_sanitized_scene_tests" --gtest_brief=1
ninja -C "$build" penumbra_fuzz_scene_loader penumbra_fuzz_geometry

mkdir -p "$build/findings"
for target in scene_loader geometry; do
  corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  if [ "$target" = scene_loader ]; then
    cp -n data/*.scene.json data/known/*.scene.json data/hard/*.scene.json tests/app/data/bad/*.scene.json \
      tests/data/scenes/*.scene.json "$corpus"/ 2> /dev/null || true
    extra=(-dict=fuzz/scene.dict -max_len=4096)
  else
    extra=(-max_len=64)
  fi
  regressions=(fuzz/regressions/$target/*)
  if [ -e "${regressions[0]}" ]; then
    echo "== $target: replaying ${#regressions[@]} regression inputs"
    "$build/fuzz/penumbra_fuzz_$target" "${regressions[@]}"
  fi
  echo "== $target: fuzzing for $seconds s"
  "$build/fuzz/penumbra_fuzz_$target" "$corpus" "${extra[@]}" -max_total_time="$seconds" \
    -artifact_prefix="$build/findings/$target-" -print_final_stats=1
done
