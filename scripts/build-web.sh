#!/usr/bin/env bash
# Builds the web player into ./build-web (dist/ holds what `chartoon export-web` copies): the
# SDK and the first-party plugins compiled to WebAssembly with Debian's emscripten (docs/web.md).
set -euo pipefail
cd "$(dirname "$0")/.."
# emcc's optimiser needs Debian's node modules (acorn), which a node from elsewhere does not search.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
cmake --preset web >/dev/null
cmake --build build-web -j "${CHARTOON_JOBS:-2}"
