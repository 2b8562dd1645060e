#!/usr/bin/env bash
# The web player's benchmark (docs/web.md, "Performance"): the size of the shipped module, and
# frames a second in headless chromium on the default face and on `chartoon bench`'s
# 100-parameter synthetic face. After scripts/build.sh; prints a table.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/bench-web
rm -rf "$out" && mkdir -p "$out"
build/bin/chartoon bench --write-synthetic "$out/synthetic-100.ctface" >/dev/null
build/bin/chartoon export-web repertoire/faces/default.ctface repertoire/animations/default.ctanim -o "$out/site" >/dev/null
mkdir -p "$out/site/face"
build/bin/chartoon export-web "$out/synthetic-100.ctface" "$out/synthetic-100.ctmovie" -o "$out/synthetic" >/dev/null
cp "$out/synthetic/face/synthetic-100.ctface" "$out/site/face/" && cp "$out/synthetic/synthetic-100.ctmovie" "$out/site/"

wasm=build-web/dist/chartoon-engine.wasm js=build-web/dist/chartoon-engine.mjs
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
printf 'module: %s bytes of wasm (%s gzip -9) + %s bytes of JavaScript (%s gzip -9)\n' \
  "$(stat -c %s $wasm)" "$(gzip -9 -c $wasm | wc -c)" "$(stat -c %s $js)" "$(gzip -9 -c $js | wc -c)"
node web/tests/bench.mjs --site "$out/site" \
  --faces face/default.ctface:default.ctanim,face/synthetic-100.ctface:synthetic-100.ctmovie "$@"
