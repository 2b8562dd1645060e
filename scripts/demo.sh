#!/usr/bin/env bash
# Quick start (1): set up, build, and run the main job on the bundled repertoire.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
./build/bin/chartoon render repertoire/faces/default.ctface -o out/default.png
./build/bin/chartoon render repertoire/faces/default.ctface \
  --set brow.left.y=1 --set brow.right.y=1 --set mouth.smile=1 --set mouth.open=0.8 \
  -o out/default-surprised.png
./build/bin/chartoon render repertoire/faces/default.ctface -a repertoire/animations/default.ctanim \
  --size 640x480 -o out/default.mp4
echo "Rendered the default face: $(pwd)/out/default.png (neutral), $(pwd)/out/default-surprised.png,"
echo "and its animation as a video: $(pwd)/out/default.mp4"
# With a display, the studio opens on the default face.
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${CI:-}" ]; then
  echo "Opening the studio (chartoon-studio) on the default face…"
  exec ./build/bin/chartoon-studio repertoire/faces/default.ctface
fi
