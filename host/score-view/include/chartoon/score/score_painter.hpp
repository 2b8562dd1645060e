// Draws the score with Cairo: the overview strip with the visible window on it, the ruler in
// seconds and frames, the sound's waveform, label tracks, group bars, and one staff per
// parameter with its range (min, neutral line, max) and the channel's knots joined by
// straight lines; the selection, the slice and the playback cursor over them. Dense
// channels (more knots than pixels) are drawn as each pixel column's lowest and highest value,
// so the drawing costs the window's width, not the knots' count.
#pragma once

#include <chartoon/score/score_layout.hpp>

#include <cairo.h>

#include <optional>
#include <vector>

namespace chartoon::score {

// The sound's outline: the largest |sample| of each block of `blockSeconds`.
struct Waveform {
    std::vector<float> peaks;
    double blockSeconds = 0.005;
};

struct ScoreMarks {
    std::vector<core::KnotRef> knots;      // selected
    std::vector<core::LabelRef> labels;    // selected
    std::optional<std::pair<double, double>> slice; // [t0, t1]
    std::vector<std::string> sliceChannels;         // empty: every staff
    double cursor = 0;
    std::optional<Rect> rubberBand;
    const Waveform* waveform = nullptr;
};

// The ruler's step in seconds for a zoom: ticks at least `minPixels` apart, on whole frames when
// there is a frame rate (round seconds when one is near, else 1, 2, 5 × 10^k frames).
double rulerStep(double pixelsPerSecond, double minPixels, double fps);

void paintScore(cairo_t* cr, const ScoreLayout& layout, const Animation& animation, const std::vector<LabelTrack>& labels,
                const ScoreMarks& marks);

} // namespace chartoon::score
