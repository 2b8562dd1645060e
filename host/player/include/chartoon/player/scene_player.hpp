// The Face Player's engine, without a window: a scene's faces, each posed at a time from its
// sources — files played on the clock, live inputs on their own threads — with hand-made
// animations over them, then drawn together on one canvas (docs/player.md). The window, the
// headless loop and `render` of a scene all run this.
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/cairo_renderer.hpp>
#include <chartoon/face.hpp>
#include <chartoon/frame_damage.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/player/latency.hpp>
#include <chartoon/player/live_input.hpp>
#include <chartoon/player/scene.hpp>
#include <chartoon/player/value_source.hpp>
#include <chartoon/pose.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace chartoon {
class Registry;
}

namespace chartoon::player {

struct ScenePlayerOptions {
    // Replaces inputs of the scene: id → a file, or id → a live endpoint (udp://…).
    std::map<std::string, std::string> inputFiles, inputEndpoints;
    // Listen on this address instead of each live input's own host (--listen 0.0.0.0).
    std::string listenHost;
    LiveInputOptions live;
    // Overrides every live input's silence hold (seconds) when ≥ 0.
    double hold = -2;
    // The files' largest action-unit intensity, for their maps (0: told from each take).
    double auScale = 0;
};

// One live input as the player shows it.
struct InputView {
    const LiveInput* input = nullptr;
    const LatencySamples* latency = nullptr;
};

class ScenePlayer {
public:
    // Loads the scene's faces, maps and files (paths relative to the scene) and makes its live
    // inputs, not yet listening. Throws chartoon::Error naming the file for anything missing or
    // broken; what is probably a mistake goes to `warnings`.
    ScenePlayer(const Registry& registry, Scene scene, ScenePlayerOptions options = {}, Diagnostics* warnings = nullptr);
    ~ScenePlayer();
    ScenePlayer(const ScenePlayer&) = delete;
    ScenePlayer& operator=(const ScenePlayer&) = delete;

    // Starts and stops every live input's thread; start() throws for an endpoint it cannot take.
    void start();
    void stop();

    const Scene& scene() const;
    // The longest file source or animation (0 when only live inputs play).
    double duration() const;
    // How long one pass of them lasts, looping: a file of frames shows its last frame for a
    // frame's time before it starts again (ValueSource::loopLength).
    double loopLength() const;
    bool hasLiveInputs() const;
    // Wakes on every live push (for a player that shows packets as they arrive).
    FrameSignal& signal();

    // Every face's values at play time t (files and animations; live values as of `now`),
    // posed for paint() unless `posed` is false (a dropped frame needs the values alone).
    void update(double t, LiveClock::time_point now = LiveClock::now(), bool posed = true);
    // Draws the last update whole; the canvas is the scene's size …
    void paint(RasterCanvas& canvas);
    // … or any size, the scene scaled by `scale` (a window drawing it at the size it shows it;
    // each face is then placed on whole pixels and its cached background drawn again at that
    // size, once per scale).
    void paint(RasterCanvas& canvas, double scale);
    // The same for a player drawing every frame into one canvas: when it is the canvas this
    // drew into last, at the same scale, only the pixels where the frame differs are drawn
    // again (docs/architecture.md, "Drawing only what changed"). Returns them; empty when
    // nothing changed. A caller that draws on the canvas itself says where with drawnOver.
    PixelRect paintChanges(RasterCanvas& canvas, double scale = 1);
    void drawnOver(const PixelRect& pixels);
    void drawnOver(); // all of it
    // After the frame of the last update is on screen (or in the file): a latency sample for
    // each live input whose values it is the first to show.
    void presented(LiveClock::time_point when);

    // Shows these values on face i, posed (a recording played back), until the next update().
    void show(std::size_t i, const ParameterValues& values);

    std::size_t faces() const;
    const Face& face(std::size_t i) const;
    const SceneFace& placement(std::size_t i) const;
    const ParameterValues& values(std::size_t i) const;
    std::vector<InputView> inputs() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A scene of one face, fitted and centred in width × height: what `chartoon play FACE …`
// builds (`face` gives the size, `file` the path the scene names).
Scene singleFaceScene(const Face& face, const std::filesystem::path& file, int width, int height);

} // namespace chartoon::player
