#include "mouth_cues.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon::formats {

namespace {
const char* const shapes[] = {"A", "B", "C", "D", "E", "F", "G", "H", "X"};
}

bool rhubarbShape(const std::string& s) {
    for (const char* x : shapes)
        if (s == x) return true;
    return false;
}

ImportedData mouthCuesToData(std::vector<MouthCue> cues, const std::string& file) {
    if (cues.empty()) throw Error("there are no mouth cues", file);
    for (std::size_t i = 0; i < cues.size(); ++i) {
        MouthCue& c = cues[i];
        if (!std::isfinite(c.start) || !std::isfinite(c.end) || c.start < 0 || c.end > limits::duration)
            throw Error("a cue's times must be from 0 to " + formatNumber(limits::duration) + " s", file, c.line);
        if (c.end < c.start) throw Error("the cue ends (" + formatNumber(c.end) + " s) before it starts (" + formatNumber(c.start) + " s)", file, c.line);
        if (!rhubarbShape(c.shape)) throw Error("'" + c.shape + "' is not a mouth shape (A to H, or X)", file, c.line);
        if (i > 0 && c.start < cues[i - 1].start)
            throw Error("the cue starts (" + formatNumber(c.start) + " s) before the one before it (" + formatNumber(cues[i - 1].start) + " s)", file, c.line);
        if (i > 0 && cues[i - 1].end > c.start) cues[i - 1].end = c.start;
    }
    // One cue per shape shown: a shape repeated where it already is, and cues of no length
    // followed by another at the same time, show nothing new.
    std::vector<MouthCue> kept;
    for (auto& c : cues) {
        if (!kept.empty() && kept.back().shape == c.shape && kept.back().end >= c.start) {
            kept.back().end = std::max(kept.back().end, c.end);
            continue;
        }
        if (!kept.empty() && kept.back().start == kept.back().end && kept.back().start == c.start) kept.pop_back();
        kept.push_back(std::move(c));
    }
    cues = std::move(kept);
    ImportedData d;
    LabelTrack track;
    track.name = "mouth";
    for (const auto& c : cues) track.labels.push_back({c.start, c.end, c.shape});
    d.labels.push_back(std::move(track));
    for (const char* s : shapes) {
        Channel& ch = d.animation.channel(std::string("viseme.") + s);
        ch.knots.push_back({0, 0});
        for (const auto& c : cues) {
            if (c.shape != s) continue;
            ch.knots.push_back({c.start, 0});
            ch.knots.push_back({c.start, 1});
            ch.knots.push_back({c.end, 1});
            ch.knots.push_back({c.end, 0});
        }
    }
    return d;
}

} // namespace chartoon::formats
