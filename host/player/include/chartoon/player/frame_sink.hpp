// What exported frames go into, one after another in order: image files, a video.
#pragma once

#include <chartoon/cairo_renderer.hpp>

#include <string>

namespace chartoon::player {

struct FrameFormat {
    int width = 640, height = 480;
    double fps = 25;
    std::size_t frames = 0;
};

class FrameSink {
public:
    enum class Needs { Pixels, Svg };
    virtual ~FrameSink() = default;
    virtual Needs needs() const { return Needs::Pixels; }
    virtual void begin(const FrameFormat& format) = 0;
    // Frames come in order, 0, 1, 2, …; exactly one of pixels and svg is set, as needs() asks.
    virtual void write(std::size_t index, const RasterCanvas* pixels, const std::string* svg) = 0;
    // Completes the output (a video's trailer, renames into place).
    virtual void finish() = 0;
    // What was written, for the summary ("out.mp4", "frames/frame_%04d.png").
    virtual std::string describe() const = 0;
};

} // namespace chartoon::player
