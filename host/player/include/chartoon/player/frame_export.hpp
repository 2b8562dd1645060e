// Rendering a face's frames on all cores and handing them to a sink in order. The static
// background is rendered once per worker; every frame depends only on its time, so the
// output is the same with one thread or many.
#pragma once

#include <chartoon/face.hpp>
#include <chartoon/player/frame_sink.hpp>
#include <chartoon/player/value_source.hpp>

#include <functional>
#include <optional>

namespace chartoon::player {

struct ExportOptions {
    int width = 640, height = 480;
    double fps = 25;
    double from = 0, to = -1; // to < 0: the source's end
    unsigned threads = 0;     // 0: every core
    std::optional<Colour> background;
};

struct ExportSummary {
    std::size_t frames = 0;
    double seconds = 0; // wall time
    unsigned threads = 1;
};

// The frame count for a span at a rate: every frame whose time is in [from, to].
std::size_t frameCount(double from, double to, double fps);

ExportSummary exportFrames(const Face& face, const ValueSource& source, const ExportOptions& options, FrameSink& sink,
                           const std::function<void(std::size_t done, std::size_t total)>& progress = {});

} // namespace chartoon::player
