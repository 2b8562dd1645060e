#!/usr/bin/env bash
# Builds the Nine Faces from their bare heads (bases/) and the repertoire's features, with
# nothing but `chartoon insert`. Both eyes (both brows, both ears) share one set of parameters
# (--share-parameters), so that each face has 10 to 12 (the paper's had 6 to 12).
#   bash repertoire/productions/nine-faces/assemble.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../../.."
C=${CHARTOON:-build/bin/chartoon}
F=repertoire/features
B=$here/bases
O=$here/faces
mkdir -p "$O"
q() { "$C" "$@" >/dev/null; }

start() { cp "$B/$1.ctface" "$O/$1.ctface"; face=$O/$1.ctface; }
pair() { # FEATURE/VARIANT Y DX SCALE [LAYER]
    q insert "$face" $F/$1.ctpart --at $((200 - $3)),$2 --scale $4 --prefix left. --share-parameters --layer ${5:-fg0} -o "$face"
    q insert "$face" $F/$1.ctpart --at $((200 + $3)),$2 --scale $4 --flip h --prefix right. --share-parameters --layer ${5:-fg0} -o "$face"
}
one() { # FEATURE/VARIANT Y SCALE [LAYER]
    q insert "$face" $F/$1.ctpart --at 200,$2 --scale $3 --layer ${4:-fg0} -o "$face"
}

start sunny; pair eyes/round 235 55 1.1; pair brows/plain 185 55 1.1 fg1; one mouths/lips 360 1.1
start dot;   pair eyes/dot 240 60 1.2; one noses/button 300 1.3; one mouths/line 365 1.2
start aiko;  pair eyes/anime 240 52 1.1; pair brows/edge 178 52 0.9 fg1; one mouths/pout 365 1.2
start grump; pair eyes/almond 240 62 1.1; pair brows/bushy 195 62 1.1 fg1; one noses/long 300 1.2; one mouths/grin 370 1
start kit;   pair ears/cat 108 78 1.6; pair eyes/dot 240 58 1.2; one noses/button 300 1.1; one mouths/line 360 1.1
start elwin; pair ears/elf 270 122 1.4; pair eyes/almond 240 50 1; pair brows/joint 190 50 0.9 fg1; one mouths/pout 370 1.2
start jumbo; pair ears/big 260 142 1.7; pair eyes/round 235 55 1; one mouths/grin 365 1
start hawk;  pair eyes/almond 235 50 1; pair brows/plain 190 50 1 fg1; one noses/hook 300 1.3; one mouths/line 375 1.1
start bruno; pair eyes/dot 240 60 1.1; pair brows/joint 188 60 1.1 fg1; one noses/broad 305 1.2; one mouths/lips 375 1
for f in "$O"/*.ctface; do echo "$(basename "$f" .ctface): $("$C" profile "$f" | grep -c '<parameter ') parameters"; done
