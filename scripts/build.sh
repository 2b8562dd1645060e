#!/usr/bin/env bash
# Configures and builds CharToon into ./build, and the web player into ./build-web (two jobs:
# the machines have two cores).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE="${CHARTOON_BUILD_TYPE:-RelWithDebInfo}" >/dev/null
cmake --build build -j "${CHARTOON_JOBS:-2}"
bash scripts/build-web.sh
