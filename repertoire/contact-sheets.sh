#!/usr/bin/env bash
# Draws a contact sheet per feature of the repertoire — its variants in rows, the six basic
# expressions (and the blink, and for mouths the nine visemes) in columns — to look at before
# changing a feature or an expression:  bash repertoire/contact-sheets.sh [OUT_DIR]
# The sheets are for looking at, not kept in git (default OUT_DIR: build/contact-sheets).
set -euo pipefail
cd "$(dirname "$0")/.."
C=${CHARTOON:-build/bin/chartoon}
out=${1:-build/contact-sheets}
mkdir -p "$out"
X=repertoire/expressions
basic() { for e in happiness sadness surprise fear anger disgust; do echo $X/$1/$e.ctexpr; done; }
$C contact-sheet repertoire/faces/cards/eyes-*.ctface -x $(basic eyes) $X/eyes/blink.ctexpr $X/eyes/look-right.ctexpr -o "$out/eyes.png"
$C contact-sheet repertoire/faces/cards/brows-*.ctface -x $(basic brows) $X/brows/blink.ctexpr -o "$out/brows.png"
$C contact-sheet repertoire/faces/cards/mouths-*.ctface -x $(basic mouths) -o "$out/mouths.png"
$C contact-sheet repertoire/faces/cards/mouths-*.ctface -x $X/mouths/visemes --cell 150x110 -o "$out/visemes.png"
$C contact-sheet repertoire/faces/cards/noses-*.ctface -x $(basic noses) -o "$out/noses.png"
$C contact-sheet repertoire/faces/cards/ears-*.ctface -x $(basic ears) -o "$out/ears.png"
