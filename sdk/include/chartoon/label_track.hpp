// Label tracks: text over spans of time (the phonemes or words of a spoken sentence), as
// lip-sync tools write them and as the Animation Editor shows them under the score.
#pragma once

#include <chartoon/export.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace chartoon {

// A text label over a time span (a phoneme, a word); a point label has start == end.
struct CHARTOON_API Label {
    double start = 0, end = 0; // seconds
    std::string text;
    friend bool operator==(const Label&, const Label&) = default;
};

struct CHARTOON_API LabelTrack {
    std::string name; // "phonemes", "words", …
    std::vector<Label> labels; // in time order (by start, then end)
    friend bool operator==(const LabelTrack&, const LabelTrack&) = default;
};

// The track in which an importer of frames marks the frames it made up (filled between the
// tracked ones: the tracker lost the face, the app dropped frames): each run of them a label,
// from its first frame's time to the end of its last. Calibration looks only at the frames
// the source really sent (docs/mapping.md, "Rests"), and the score shows where they are.
inline constexpr const char* gapsTrackName = "gaps";

// The gaps track of `filled` (one flag per frame at `fps`), each run labelled `why`; a track
// with no labels when nothing was filled. Inline: a plugin calls it without a new host symbol.
inline LabelTrack gapsTrack(const std::vector<bool>& filled, double fps, const std::string& why) {
    LabelTrack t{gapsTrackName, {}};
    for (std::size_t f = 0; f < filled.size(); ++f) {
        if (!filled[f]) continue;
        std::size_t end = f;
        while (end < filled.size() && filled[end]) ++end;
        t.labels.push_back({static_cast<double>(f) / fps, static_cast<double>(end) / fps, why});
        f = end;
    }
    return t;
}

// Per frame of `frames` at `fps`, whether a gaps track among `tracks` marks it made up.
inline std::vector<bool> filledFrames(const std::vector<LabelTrack>& tracks, std::size_t frames, double fps) {
    std::vector<bool> out(frames, false);
    if (!(fps > 0)) return out;
    for (const auto& t : tracks)
        if (t.name == gapsTrackName)
            for (const auto& l : t.labels) {
                // Frames f with start ≤ f / fps < end, found from the times, not by walking.
                const double first = std::ceil(l.start * fps - 1e-6), last = std::ceil(l.end * fps - 1e-6);
                for (double f = std::max(0.0, first); f < last && f < static_cast<double>(frames); ++f) out[static_cast<std::size_t>(f)] = true;
            }
    return out;
}

} // namespace chartoon
