// The player window: the scene played in real time — on the sound's clock when there is one —
// with Play/Pause, Seek, Loop, a rate, full screen and the overlay, and live inputs shown the
// moment their packets arrive.
#pragma once

#include "scene_view.hpp"
#include "stats_overlay.hpp"

#include <chartoon/player/playback_clock.hpp>
#include <chartoon/player/scene_player.hpp>
#include <chartoon/websocket/frame_server.hpp>

#include <wx/frame.h>
#include <wx/slider.h>
#include <wx/timer.h>

#include <deque>
#include <memory>

namespace chartoon::playerui {

class PlayerFrame : public wxFrame {
public:
    // Starts the live inputs (throws chartoon::Error when one cannot listen) and plays.
    PlayerFrame(const Registry& registry, player::Scene scene, player::ScenePlayerOptions options, const std::filesystem::path& audio,
                bool loop);
    ~PlayerFrame() override;

    // What the controls do, for the menus, the keys and tests.
    void togglePlay();
    void seekTo(double t);
    void seekBy(double seconds);
    void setLoop(bool loop);
    void setRate(double rate);
    void setOverlay(bool on);
    void toggleFullScreen();
    void setFullScreen(bool on);
    // From now on, each frame shown is also sent to web pages (--serve-ws).
    void serveTo(std::unique_ptr<websocket::FrameServer> server) { web_ = std::move(server); }
    websocket::FrameServer* webServer() { return web_.get(); }
    bool overlayShown() const { return overlay_; }
    // The plain keys: Space, ←, →, Home, L, O, F, 1–3, Esc; whether it was one.
    bool key(int code, int modifiers);
    // Draws a frame when one is due (the timer's work; tests may call it).
    void step();

    player::ScenePlayer& player() { return *player_; }
    player::PlaybackClock& clock() { return *clock_; }
    SceneView& view() { return *view_; }
    std::size_t framesShown() const { return shown_; }
    std::size_t framesDropped() const { return dropped_; }
    const std::string& soundProblem() const { return soundProblem_; }

private:
    void buildMenus();
    void draw(double t);
    void updateStatus(double t);

    std::unique_ptr<player::ScenePlayer> player_;
    std::unique_ptr<player::PlaybackClock> clock_;
    SceneView* view_ = nullptr;
    wxSlider* slider_ = nullptr;
    wxTimer timer_;
    RasterCanvas canvas_{1, 1};
    bool overlay_ = false;
    double fps_;
    std::string soundProblem_;
    std::uint64_t seenPackets_ = 0;
    long lastTick_ = -1;
    player::LiveClock::time_point started_;
    std::size_t shown_ = 0, dropped_ = 0;
    std::deque<player::LiveClock::time_point> recent_, ticked_; // when the last frames were drawn (all, and on ticks), for fps
    bool onTick_ = false; // the frame being drawn is a tick's
    bool sliding_ = false;
    std::unique_ptr<websocket::FrameServer> web_;
};

} // namespace chartoon::playerui
