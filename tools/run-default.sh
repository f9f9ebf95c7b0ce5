#!/usr/bin/env bash
# The main job on the default scene (data/office-145.scene.json, 4 frames of
# the box moving above the desk): the complete discontinuity mesh of frame 0,
# the incremental update through frames 1-3, exact irradiance everywhere
# (contract outputs under out/default/run), a picture of frame 0, and the
# EN 12464-1 calculation grid of the floor and desk (out/default/en12464).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/bootstrap.sh
BUILD_DIR=${PENUMBRA_BUILD_DIR:-build}
rm -rf out/default
mkdir -p out/default
"$BUILD_DIR/app/batch/penumbra-batch" run data/office-145.scene.json --out out/default/run
"$BUILD_DIR/app/batch/penumbra-batch" sensor-grid data/office-145.scene.json --out out/default/en12464
xvfb-run -a "$BUILD_DIR/app/render/penumbra-render" out/default/run/frame_0000.vtp \
  --edges out/default/run/frame_0000_edges.vtp --out out/default/frame_0000.png
echo "outputs: out/default/run (frame_KKKK.vtp, frame_KKKK_edges.vtp, stats.json), out/default/frame_0000.png," \
  "out/default/en12464"
