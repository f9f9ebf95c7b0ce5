#!/usr/bin/env bash
# Soak test (issue 8, item 5), not part of CI: 10,000 frames of random motion
# on a small scene, each an incremental update of the one before, compared
# with a full build every 1,000 frames and at the end; prints the resident
# set at frame 100 and at the end. Extra arguments go to penumbra-soak
# (--frames N, --check K, --seed S). Uses the ordinary build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${PENUMBRA_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPENUMBRA_BUILD_FUZZ=ON > /dev/null
ninja -C "$build" penumbra-soak
exec "$build/fuzz/penumbra-soak" "$@"
