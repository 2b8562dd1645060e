#!/usr/bin/env bash
# Installs every Debian 12 package that CharToon's build, programs and tests need.
# Idempotent and non-interactive; run as root (or through sudo).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config
  # libraries of the SDK, the components and the command
  libcairo2-dev libgdk-pixbuf-2.0-dev libboost-dev
  libcli11-dev nlohmann-json3-dev
  # mapping expressions (.ctmap) and the Lottie check (rlottie plays what we export)
  libmuparser-dev librlottie-dev
  # the player's live sources (VMC is OSC) and its sound (read by libsndfile, heard through PortAudio)
  liblo-dev libsndfile1-dev portaudio19-dev zlib1g-dev
  libavcodec-dev libavformat-dev libswscale-dev libswresample-dev libavutil-dev libavfilter-dev
  # lip-sync from the sound alone: PocketSphinx and its US English model, speech resampled to 16 kHz
  libpocketsphinx-dev libsphinxbase-dev pocketsphinx-en-us libsamplerate0-dev
  # the web player: WebAssembly from the same C++ (emscripten), and the browser its tests drive
  emscripten nodejs chromium
  # the web player's TypeScript declarations, compiled by its tests
  node-typescript
  # the studio
  libwxgtk3.2-dev
  # the score's text, the same glyphs on every machine (its golden picture depends on them)
  fonts-dejavu-core
  # tests (the studio's under a virtual display; speech synthesised with known phoneme times)
  catch2 python3 xvfb xauth ffmpeg libespeak-ng-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm comes with Debian's nodejs as a package of its own, and inside a nodejs from elsewhere.
if ! command -v npm >/dev/null; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends npm
fi

# The tests' npm packages, at the versions their lock files name, again only when a lock file
# changed: the browser tests' puppeteer-core (it drives Debian's chromium and downloads no
# browser), and osc-min, the OSC encoder of the VMC sender test.
root="$(cd "$(dirname "$0")/.." && pwd)"
for dir in "$root/web/tests" "$root/tests/senders"; do
  if ! cmp -s "$dir/package-lock.json" "$dir/node_modules/.chartoon-installed-lock" 2>/dev/null; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
    cp "$dir/package-lock.json" "$dir/node_modules/.chartoon-installed-lock"
  fi
done
