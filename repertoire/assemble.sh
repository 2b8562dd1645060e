#!/usr/bin/env bash
# Builds the assembled repertoire faces from a bare head and the repertoire features, with
# nothing but `chartoon insert`. Run after changing a feature:  bash repertoire/assemble.sh
set -euo pipefail
cd "$(dirname "$0")/.."
C=${CHARTOON:-build/bin/chartoon}
F=repertoire/features
out=repertoire/faces

# A round face: repertoire eyes (the right one mirrored), point-skeleton brows with a joint,
# the mouth.
face=$out/round.ctface
$C insert repertoire/faces/bases/round-head.ctface $F/eye.ctpart --at 145,235 --prefix left. -o $face
$C insert $face $F/eye.ctpart --at 255,235 --flip h --prefix right. -o $face
$C insert $face $F/brow-joint.ctpart --at 143,180 --scale 1.1 --prefix left. --layer fg1 -o $face
$C insert $face $F/brow-joint.ctpart --at 257,180 --scale 1.1 --flip h --prefix right. --layer fg1 -o $face
$C insert $face $F/mouth.ctpart --at 200,360 -o $face

# A long face: edge-skeleton brows with four control points, an edge-skeleton upper lip over
# the mouth, smaller eyes.
face=$out/long.ctface
$C insert repertoire/faces/bases/long-head.ctface $F/eye.ctpart --at 150,220 --scale 0.85 --prefix left. -o $face
$C insert $face $F/eye.ctpart --at 250,220 --scale 0.85 --flip h --prefix right. -o $face
$C insert $face $F/brow-edge.ctpart --at 148,172 --prefix left. --layer fg1 -o $face
$C insert $face $F/brow-edge.ctpart --at 252,172 --flip h --prefix right. --layer fg1 -o $face
$C insert $face $F/mouth.ctpart --at 200,376 --scale 0.8 -o $face
$C insert $face $F/upper-lip-edge.ctpart --at 200,366 --scale 0.95 --layer fg2 -o $face
