#!/usr/bin/env bash
# Makes Lily's 32-second animation: her expressions (lily.cttimeline, played by `chartoon
# express`) and the rest of her motion (motion.py) into lily.ctanim.
#   bash repertoire/productions/lily/animate.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../../.."
C=${CHARTOON:-build/bin/chartoon}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$C" express "$here/lily.ctface" "$here/lily.cttimeline" --vary 5 -o "$tmp/expressions.ctanim" 2>/dev/null
python3 "$here/motion.py" "$tmp/expressions.ctanim" "$tmp/lily.ctanim"
"$C" validate "$tmp/lily.ctanim" >/dev/null
mv "$tmp/lily.ctanim" "$here/lily.ctanim"
echo "wrote $here/lily.ctanim: $(grep -c '<channel' "$here/lily.ctanim") channels"
