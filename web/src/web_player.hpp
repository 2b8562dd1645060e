// The engine behind the page's player: a face read by the SDK, the values of a time from an
// animation or a movie script, live frames of the ascii protocol, values the page sets, and
// the pose of them all drawn as canvas commands. The same reading and posing as the desktop's
// (docs/web.md); the page only fetches files and replays the commands.
#pragma once

#include "canvas_commands.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/face.hpp>
#include <chartoon/live_source.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace chartoon::web {

class WebPlayer {
public:
    WebPlayer();
    ~WebPlayer();

    // Reads a face the page has written into the module's file system (with the pictures it
    // names). Returns "" or what is wrong, as the desktop says it ("file:line: message"); on
    // failure the face shown before stays. The motion stays too, for the new face.
    std::string loadFace(const std::string& path);
    // A .ctanim or a .ctmovie (other names are refused), for the face loaded.
    std::string loadMotion(const std::string& path);
    void clearMotion();
    // What the last load warned about, one per line. (Not noexcept: embind binds no such member.)
    const std::string& warnings() const { return warnings_; }

    bool hasFace() const { return face_ != nullptr; }
    double faceWidth() const;
    double faceHeight() const;
    double duration() const;  // 0 without a motion
    double motionFps() const; // a movie script's rate; 0 for an animation or none

    int parameterCount() const;
    std::string parameterId(int i) const;
    double parameterMin(int i) const;
    double parameterMax(int i) const;
    double parameterNeutral(int i) const;
    // Holds a parameter at a value over whatever else drives it, until unset. Returns "" or why
    // not (no such parameter, not a number).
    std::string set(const std::string& id, double value);
    void unset(const std::string& id);
    void unsetAll();
    // The value drawn by the last frame; NaN for an unknown id.
    double value(const std::string& id) const;

    // Live mode: a fresh ascii decoder (the protocol of docs/live-protocol.md), fed one line
    // or message at a time. Returns what became of it: 0 frames, 1 consumed, 2 a line
    // malformed, 3 a line truncated (the other lines are still read); lastProblem() says why
    // for 2 and 3. Channels named as parameters set them.
    void liveStart();
    int liveReceive(const std::string& text);
    void liveStop();
    const std::string& lastProblem() const { return problem_; }
    std::uint64_t liveFrames() const noexcept { return liveFrames_; }
    std::uint64_t liveRefused() const noexcept { return liveRefused_; }

    // Poses the face at time t (seconds into the motion) and writes the frame's commands for
    // a canvas of width × height device pixels: the face fitted and centred, as `chartoon
    // render` fits it.
    void draw(double t, int width, int height);
    const CanvasCommands& commands() const noexcept { return commands_; }

private:
    class LiveSink;
    void valuesAt(double t);
    Registry registry_;
    std::unique_ptr<Face> face_;
    std::optional<Animation> animation_;
    std::optional<MovieScript> movie_;
    std::unique_ptr<ParameterValues> values_;
    std::vector<std::optional<double>> held_; // set() per parameter
    std::vector<double> live_;                // per parameter; NaN where no live channel says
    Pose pose_;
    CanvasCommands commands_;
    std::string warnings_, problem_;
    std::unique_ptr<LiveDecoder> decoder_;
    std::unique_ptr<LiveSink> sink_;
    std::uint64_t liveFrames_ = 0, liveRefused_ = 0;
};

} // namespace chartoon::web
