#!/usr/bin/env bash
# Rebuilds the productions' faces and animations from the repertoire (after changing a feature
# or an expression): the Nine Faces assembled and each given its instance of the timeline, the
# Line Heads' animations, Lily assembled and animated.  bash repertoire/productions/make.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../.."
C=${CHARTOON:-build/bin/chartoon}
bash "$here/nine-faces/assemble.sh"
# The same timeline on every face, each its own varied instance (a seed per face).
seed=1
for f in "$here"/nine-faces/faces/*.ctface; do
    n=$(basename "$f" .ctface)
    "$C" express "$f" "$here/nine-faces/nine-faces.cttimeline" --vary $seed -o "$here/nine-faces/animations/$n.ctanim" 2>/dev/null
    seed=$((seed + 1))
done
for f in "$here"/line-heads/faces/*.ctface; do
    n=$(basename "$f" .ctface)
    "$C" express "$f" "$here/nine-faces/nine-faces.cttimeline" --vary $seed -o "$here/line-heads/animations/$n.ctanim" 2>/dev/null
    seed=$((seed + 1))
done
bash "$here/lily/assemble.sh"
bash "$here/lily/animate.sh"
