#!/usr/bin/env bash
# Set-up on a fresh Debian 12 machine: Debian packages (only when one is
# missing), configure once, build. Idempotent and fast when nothing changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake ninja-build ccache libvtk9-dev libvtk9-qt-dev qtbase5-dev
  libcgal-dev libopenmesh-dev libgtest-dev libbenchmark-dev libembree-dev xvfb xauth
  libgl1-mesa-dri nlohmann-json3-dev libcli11-dev python3-vtk9 python3-dev libgoogle-perftools-dev)

missing=()
for package in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${PENUMBRA_BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" "$@"
