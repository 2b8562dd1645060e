#!/usr/bin/env bash
# Renders every production to a video (with sound where there is speech), into OUT_DIR
# (default build/productions):  bash repertoire/productions/render.sh [OUT_DIR]
# The Performer trio and the speech take their real data from ../shared/realdata (beside the
# project, as CI has it); without it they are refused and the rest is still rendered.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/../.."
C=${CHARTOON:-build/bin/chartoon}
out=${1:-build/productions}
mkdir -p "$out"
real=${CHARTOON_REALDATA:-$(cd "$here/../../.." && pwd)/shared/realdata}
status=0

"$C" render "$here/nine-faces/nine-faces.ctscene" -o "$out/nine-faces.mp4"
"$C" render "$here/line-heads/line-heads.ctscene" -o "$out/line-heads.mp4"
"$C" render "$here/lily/lily.ctface" -a "$here/lily/lily.ctanim" -o "$out/lily.mp4"

pgo=$real/papagayo-pgo/example1.pgo wav=$real/papagayo-pgo/example1.wav take=$real/livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv
if [ -f "$pgo" ] && [ -f "$wav" ] && [ -f "$take" ]; then
    sunny=$here/nine-faces/faces/sunny.ctface
    # Lip-sync of Papagayo's example: from its hand-made labels, and from its sound alone.
    "$C" lipsync "$sunny" "$pgo" --audio "$wav" -o "$out/speech-labels.ctanim"
    "$C" render "$sunny" -a "$out/speech-labels.ctanim" -o "$out/speech-labels.mp4"
    "$C" lipsync "$sunny" "$wav" --compare "$pgo" -o "$out/speech-sound.ctanim"
    "$C" render "$sunny" -a "$out/speech-sound.ctanim" -o "$out/speech-sound.mp4"
    "$C" lipsync "$sunny" "$wav" --transcript "Short term treasury bills fell slightly." --compare "$pgo" -o "$out/speech-transcript.ctanim"
    "$C" render "$sunny" -a "$out/speech-transcript.ctanim" -o "$out/speech-transcript.mp4"
    # Lily says the sentence at the start of her animation, the rest of her moving as it does.
    "$C" lipsync "$here/lily/lily.ctface" "$pgo" --audio "$wav" --merge "$here/lily/lily.ctanim" -o "$out/lily-speaks.ctanim"
    "$C" render "$here/lily/lily.ctface" -a "$out/lily-speaks.ctanim" -o "$out/lily-speaks.mp4"
    # The Performer trio, played on the clock as the player plays it, and recorded.
    "$C" play "$here/performer-trio/performer-trio.ctscene" --input "performer=$take" --headless --record "$out/performer-trio.mp4"
else
    echo "render.sh: no real data at $real (papagayo-pgo/, livelinkface-jmtechart/): the Performer trio and the speech are not rendered" >&2
    status=1
fi
ls -l "$out"/*.mp4
exit $status
