// Frames as numbered PNG or SVG files: a pattern with one printf number, frame_%04d.png.
#pragma once

#include <chartoon/player/frame_sink.hpp>

#include <filesystem>

namespace chartoon::player {

class ImageSequenceSink final : public FrameSink {
public:
    // Throws chartoon::Error when the pattern has no single %d-style number or an unknown
    // extension; the folder is made when missing.
    explicit ImageSequenceSink(std::string pattern);
    Needs needs() const override { return svg_ ? Needs::Svg : Needs::Pixels; }
    void begin(const FrameFormat& format) override;
    void write(std::size_t index, const RasterCanvas* pixels, const std::string* svg) override;
    void finish() override {}
    // The files written: "out/f000.png … out/f149.png" (the pattern before any is written).
    std::string describe() const override;
    std::filesystem::path fileFor(std::size_t index) const;

private:
    std::string pattern_;
    bool svg_ = false;
    std::size_t written_ = 0, first_ = 0, last_ = 0;
};

bool isImageSequencePattern(const std::string& output);

} // namespace chartoon::player
