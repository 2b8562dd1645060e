// Video through FFmpeg's libraries: MP4 (H.264), WebM (VP9) or animated GIF, chosen by the
// file's extension, with an optional sound track (WAV, OGG, FLAC, … — whatever FFmpeg reads)
// muxed into MP4 (as AAC) and WebM (as Opus). Written to a temporary file and renamed.
#pragma once

#include <chartoon/player/frame_sink.hpp>

#include <filesystem>
#include <memory>

namespace chartoon::player {

struct VideoOptions {
    std::filesystem::path audio; // empty: no sound
    int quality = 23;            // constant-rate factor (lower is better); GIF ignores it
};

class VideoSink final : public FrameSink {
public:
    VideoSink(std::filesystem::path file, VideoOptions options = {});
    ~VideoSink() override;
    void begin(const FrameFormat& format) override;
    void write(std::size_t index, const RasterCanvas* pixels, const std::string* svg) override;
    void finish() override;
    std::string describe() const override { return file_.string(); }

    struct Impl;

private:
    std::filesystem::path file_;
    VideoOptions options_;
    std::unique_ptr<Impl> impl_;
};

bool isVideoFile(const std::filesystem::path& file);

// What a video file holds, read back with libavformat (for tests and summaries).
struct VideoInfo {
    std::string container, videoCodec, audioCodec;
    int width = 0, height = 0;
    double fps = 0;
    long frames = 0;          // video frames counted by demuxing
    double duration = 0;      // seconds, of the container
    double audioDuration = 0; // seconds of sound, 0 without
};
VideoInfo probeVideo(const std::filesystem::path& file);

} // namespace chartoon::player
