#!/usr/bin/env bash
# Builds Lily, the rich face: the repertoire's eyes, brows, nose, mouth and ears (each eye, brow
# and ear its own parameters), her own parts (parts/: 24 locks of hair, cheeks, tongue,
# earrings, tears, a sweat drop, freckles, a bow) inserted with `chartoon insert`, then her head turn, nod,
# breath, shrug and hair bounce given to every part as translations (head_turn.py).
#   bash repertoire/productions/lily/assemble.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../../.."
C=${CHARTOON:-build/bin/chartoon}
F=repertoire/features
P=$here/parts
face=$here/lily.ctface
cp "$here/bases/lily-head.ctface" "$face"
q() { "$C" insert "$face" "$@" -o "$face" >/dev/null; }
pair() { # PART LX,Y RX,Y SCALE LAYER
    q "$1" --at "$2" --scale "$4" --prefix left. --layer "$5"
    q "$1" --at "$3" --scale "$4" --flip h --prefix right. --layer "$5"
}
# The fringe (ten locks across the forehead) over the face; the sides (seven a side, longer
# downwards) behind the ears and earrings.
n=0
lock() { n=$((n + 1)); q $P/lock.ctpart --at "$1" --scale "$2" ${4:+--flip $4} --prefix "lock$(printf %02d $n)." --layer "$3"; }
for x in 150 172 194 216 238 260 282 304 326 348; do lock $x,112 1.0 fg2 $([ $x -gt 250 ] && echo h); done
for i in 0 1 2 3 4 5 6; do lock $((122 - 4 * i)),$((130 + 26 * i)) 1.$((4 + i)) fg0; done
for i in 0 1 2 3 4 5 6; do lock $((378 + 4 * i)),$((130 + 26 * i)) 1.$((4 + i)) fg0 h; done
pair $F/ears/round.ctpart 106,290 394,290 1.5 fg0
pair $P/earring.ctpart 100,326 400,326 1.2 fg0
pair $F/eyes/round.ctpart 193,258 307,258 1.15 fg1
q $F/noses/button.ctpart --at 250,320 --scale 1.3 --layer fg1
pair $P/cheek.ctpart 168,332 332,332 1 fg1
q $F/mouths/lips.ctpart --at 250,374 --scale 1 --layer fg1
q $P/tongue.ctpart --at 250,381 --layer fg2
pair $P/tear.ctpart 190,290 310,290 1 fg2
q $P/sweat.ctpart --at 372,222 --layer fg3
q $P/freckles.ctpart --at 250,318 --layer fg1
pair $F/brows/edge.ctpart 193,203 307,203 1.1 fg3
q $P/bow.ctpart --at 335,110 --layer fg3
python3 "$here/head_turn.py" "$face"
"$C" validate "$face" >/dev/null
echo "$face: $("$C" profile "$face" | grep -c '<parameter ') parameters"
