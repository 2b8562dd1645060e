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

# Cards: each variant of the shared-mechanism features (features/<feature>/) on a bare card,
# a pair (left., right. mirrored) for eyes, brows and ears. Contact sheets and tests use them.
cards=$out/cards
mkdir -p $cards
pair() { # FEATURE VARIANT BASE LX,Y RX,Y [SCALE]
    local face=$cards/$1-$2.ctface
    $C insert repertoire/faces/bases/$3.ctface $F/$1/$2.ctpart --at $4 --scale ${6:-1} --prefix left. -o $face
    $C insert $face $F/$1/$2.ctpart --at $5 --scale ${6:-1} --flip h --prefix right. -o $face
}
for v in round almond dot anime; do pair eyes $v card-pair 130,95 270,95 1.3; done
for v in plain joint edge bushy; do pair brows $v card-pair 130,100 270,100 1.3; done
for v in lips line grin pout; do $C insert repertoire/faces/bases/card-one.ctface $F/mouths/$v.ctpart --at 120,70 -o $cards/mouths-$v.ctface; done
for v in button hook long broad; do $C insert repertoire/faces/bases/card-one.ctface $F/noses/$v.ctpart --at 120,105 --scale 1.4 -o $cards/noses-$v.ctface; done
pair ears round card-head 84,185 316,185 1.4
pair ears big card-head 82,175 318,175 1.4
pair ears elf card-head 84,185 316,185 1.4
pair ears cat card-head 130,84 270,84 1.4
