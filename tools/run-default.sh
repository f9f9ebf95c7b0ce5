#!/usr/bin/env bash
# The main job on the default scene. Until the discontinuity mesh and the app
# exist it is an exact sensor-grid probe of the floor and the desk: CSV,
# summary and false-colour PNGs under out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/bootstrap.sh
BUILD_DIR=${PENUMBRA_BUILD_DIR:-build}
rm -rf out/default
mkdir -p out
# The calculation grid of EN 12464-1 (its spacing, its statistics) ...
"$BUILD_DIR/app/batch/penumbra-batch" sensor-grid data/office-145.scene.json --out out/default/en12464
# ... and a 3 cm grid for a picture of the penumbra (about 15 s).
"$BUILD_DIR/app/batch/penumbra-batch" sensor-grid data/office-145.scene.json --out out/default/fine --spacing 0.03
echo "outputs in out/default/en12464 and out/default/fine"
