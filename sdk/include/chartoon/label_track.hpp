// Label tracks: text over spans of time (the phonemes or words of a spoken sentence), as
// lip-sync tools write them and as the Animation Editor shows them under the score.
#pragma once

#include <chartoon/export.hpp>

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

} // namespace chartoon
