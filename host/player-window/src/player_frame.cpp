#include "player_frame.hpp"

#include <chartoon/wx/raster_to_wx.hpp>
#include <chartoon/xml.hpp>

#include <cairo.h>

#include <wx/menu.h>
#include <wx/sizer.h>
#include <wx/statusbr.h>

#include <cmath>

namespace chartoon::playerui {

namespace {
enum Ids {
    PlayPause = wxID_HIGHEST + 1, Loop, Back, Forward, ToStart, Overlay, FullScreen, HalfRate, NormalRate, DoubleRate
};
constexpr int sliderSteps = 1000;

// The scene's name, else its file's; a face played alone is named for the face.
std::string titleOf(const player::Scene& scene) {
    if (!scene.name.empty()) return scene.name;
    if (!scene.file.empty()) return std::filesystem::path(scene.file).stem().string();
    return "scene";
}
} // namespace

PlayerFrame::PlayerFrame(const Registry& registry, player::Scene scene, player::ScenePlayerOptions options, const std::filesystem::path& audio,
                         bool loop)
    : wxFrame(nullptr, wxID_ANY, wxString::FromUTF8("CharToon Player — " + titleOf(scene)),
              wxDefaultPosition, wxSize(std::min(scene.width, 1600) + 16, std::min(scene.height, 1000) + 110)),
      timer_(this), fps_(scene.fps) {
    player_ = std::make_unique<player::ScenePlayer>(registry, std::move(scene), std::move(options));
    std::unique_ptr<player::AudioPlayer> sound;
    if (!audio.empty()) {
        sound = player::AudioPlayer::open(audio, &soundProblem_);
        if (!sound) soundProblem_ += " (" + audio.string() + " plays silently)";
    }
    // A pass lasts until the last frame has been shown its time, so a loop shows every frame.
    clock_ = std::make_unique<player::PlaybackClock>(player_->loopLength(), std::move(sound));
    clock_->setLoop(loop || player_->hasLiveInputs());

    auto* sizer = new wxBoxSizer(wxVERTICAL);
    view_ = new SceneView(this);
    sizer->Add(view_, 1, wxEXPAND);
    if (clock_->duration() > 0) {
        slider_ = new wxSlider(this, wxID_ANY, 0, 0, sliderSteps);
        sizer->Add(slider_, 0, wxEXPAND | wxALL, 4);
        slider_->Bind(wxEVT_SCROLL_THUMBTRACK, [this](wxScrollEvent&) {
            sliding_ = true;
            seekTo(clock_->duration() * slider_->GetValue() / sliderSteps);
        });
        slider_->Bind(wxEVT_SCROLL_CHANGED, [this](wxScrollEvent&) {
            sliding_ = false;
            seekTo(clock_->duration() * slider_->GetValue() / sliderSteps);
        });
    }
    SetSizer(sizer);
    CreateStatusBar(2);
    buildMenus();
    Bind(wxEVT_CHAR_HOOK, [this](wxKeyEvent& e) {
        if (!key(e.GetKeyCode(), e.GetModifiers())) e.Skip();
    });
    view_->Bind(wxEVT_SIZE, [this](wxSizeEvent& e) {
        draw(clock_->time());
        e.Skip();
    });
    Bind(wxEVT_TIMER, [this](wxTimerEvent&) { step(); });
    Bind(wxEVT_CLOSE_WINDOW, [this](wxCloseEvent& e) {
        timer_.Stop();
        player_->stop();
        e.Skip();
    });

    player_->start();
    started_ = player::LiveClock::now();
    clock_->play();
    // Often enough to catch each tick and each packet soon; a frame is only drawn when due.
    timer_.Start(2);
    if (!soundProblem_.empty()) SetStatusText(wxString::FromUTF8(soundProblem_), 1);
}

PlayerFrame::~PlayerFrame() {
    timer_.Stop();
    if (player_) player_->stop();
}

void PlayerFrame::buildMenus() {
    // GTK takes no accelerator without a modifier: the plain keys are the frame's own (key()).
    auto* playback = new wxMenu;
    playback->Append(PlayPause, "&Play / Pause    Space");
    playback->AppendCheckItem(Loop, "&Loop    L")->Check(clock_->loop());
    playback->AppendSeparator();
    playback->Append(Back, wxString::FromUTF8("Back 1 s    ←"));
    playback->Append(Forward, wxString::FromUTF8("Forward 1 s    →"));
    playback->Append(ToStart, "To the &start    Home");
    playback->AppendSeparator();
    playback->AppendRadioItem(HalfRate, wxString::FromUTF8("½× speed    1"));
    playback->AppendRadioItem(NormalRate, wxString::FromUTF8("1× speed    2"))->Check();
    playback->AppendRadioItem(DoubleRate, wxString::FromUTF8("2× speed    3"));
    playback->AppendSeparator();
    playback->Append(wxID_EXIT, "&Quit\tCtrl+Q");
    auto* view = new wxMenu;
    view->AppendCheckItem(Overlay, "&Overlay (fps, drops, latency)    O");
    view->Append(FullScreen, "&Full screen\tF11");
    auto* bar = new wxMenuBar;
    bar->Append(playback, "&Playback");
    bar->Append(view, "&View");
    SetMenuBar(bar);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { togglePlay(); }, PlayPause);
    Bind(wxEVT_MENU, [this](wxCommandEvent& e) { setLoop(e.IsChecked()); }, Loop);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { seekBy(-1); }, Back);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { seekBy(1); }, Forward);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { seekTo(0); }, ToStart);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { setRate(0.5); }, HalfRate);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { setRate(1); }, NormalRate);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { setRate(2); }, DoubleRate);
    Bind(wxEVT_MENU, [this](wxCommandEvent& e) { setOverlay(e.IsChecked()); }, Overlay);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { toggleFullScreen(); }, FullScreen);
    Bind(wxEVT_MENU, [this](wxCommandEvent&) { Close(); }, wxID_EXIT);
}

bool PlayerFrame::key(int code, int modifiers) {
    if (modifiers != wxMOD_NONE && modifiers != wxMOD_SHIFT) return false;
    switch (code) {
    case WXK_SPACE: togglePlay(); return true;
    case WXK_LEFT: seekBy(-1); return true;
    case WXK_RIGHT: seekBy(1); return true;
    case WXK_HOME: seekTo(0); return true;
    case 'L': case 'l': setLoop(!clock_->loop()); return true;
    case 'O': case 'o': setOverlay(!overlay_); return true;
    case 'F': case 'f': toggleFullScreen(); return true;
    case '1': setRate(0.5); return true;
    case '2': setRate(1); return true;
    case '3': setRate(2); return true;
    case WXK_ESCAPE:
        if (!IsFullScreen()) return false;
        setFullScreen(false);
        return true;
    default: return false;
    }
}

void PlayerFrame::togglePlay() {
    if (clock_->playing()) clock_->pause();
    else clock_->play();
    draw(clock_->time());
}

void PlayerFrame::seekTo(double t) {
    clock_->seek(t);
    draw(clock_->time());
}

void PlayerFrame::seekBy(double seconds) { seekTo(clock_->time() + seconds); }

void PlayerFrame::setLoop(bool loop) {
    clock_->setLoop(loop);
    if (auto* item = GetMenuBar() ? GetMenuBar()->FindItem(Loop) : nullptr) item->Check(loop);
    updateStatus(clock_->time()); // paused, no frame will say it
}

void PlayerFrame::setRate(double rate) {
    clock_->setRate(rate);
    const int id = rate < 1 ? HalfRate : rate > 1 ? DoubleRate : NormalRate;
    if (auto* item = GetMenuBar() ? GetMenuBar()->FindItem(id) : nullptr) item->Check();
    updateStatus(clock_->time());
}

void PlayerFrame::setOverlay(bool on) {
    overlay_ = on;
    if (auto* item = GetMenuBar() ? GetMenuBar()->FindItem(Overlay) : nullptr) item->Check(on);
    draw(clock_->time());
}

void PlayerFrame::toggleFullScreen() { setFullScreen(!IsFullScreen()); }

void PlayerFrame::setFullScreen(bool on) {
    if (on == IsFullScreen()) return;
    ShowFullScreen(on);
    // Laid out and drawn again once GTK has changed the window. (Without a window manager
    // GTK often leaves the window at the screen's size on the way back: docs/player.md.)
    CallAfter([this] {
        Layout();
        Refresh();
        draw(clock_->time());
    });
}

void PlayerFrame::step() {
    const auto now = player::LiveClock::now();
    // The tick of the wall clock this is in; a tick passed over is a frame dropped.
    const long tick = static_cast<long>(std::floor(std::chrono::duration<double>(now - started_).count() * fps_));
    const auto packets = player_->signal().count();
    const bool newTick = tick > lastTick_, newPacket = packets != seenPackets_;
    if (!newTick && !newPacket) return;
    if (newTick && lastTick_ >= 0 && tick > lastTick_ + 1) dropped_ += static_cast<std::size_t>(tick - lastTick_ - 1);
    if (newTick) lastTick_ = tick;
    seenPackets_ = packets;
    // Paused, a scene without live inputs does not change: nothing to draw.
    if (!clock_->playing() && !player_->hasLiveInputs() && !newPacket) return;
    onTick_ = newTick;
    draw(clock_->time());
    onTick_ = false;
}

void PlayerFrame::draw(double t) {
    const wxSize s = view_->GetClientSize();
    if (s.x <= 0 || s.y <= 0) return;
    const auto& scene = player_->scene();
    const auto box = wx::letterbox(scene.width, scene.height, s.x, s.y);
    if (canvas_.width() != box.width || canvas_.height() != box.height) canvas_ = RasterCanvas(box.width, box.height);
    player_->update(t);
    if (web_) web_->frame(t, player_->values(0));
    player_->paintChanges(canvas_, box.scale);
    const auto now = player::LiveClock::now();
    recent_.push_back(now);
    if (onTick_) ticked_.push_back(now);
    for (auto* q : {&recent_, &ticked_})
        while (!q->empty() && now - q->front() > std::chrono::seconds(1)) q->pop_front();
    // Frames over the time they span, not frames in a second: the timer's jitter would put 61
    // ticks of a 60 fps clock in some seconds.
    auto perSecond = [](const std::deque<player::LiveClock::time_point>& q) {
        const double span = q.size() > 1 ? std::chrono::duration<double>(q.back() - q.front()).count() : 0;
        return span > 0 ? static_cast<double>(q.size() - 1) / span : 0.0;
    };
    if (overlay_) {
        FrameRate r{perSecond(ticked_), dropped_, t, clock_->playing(), perSecond(recent_)};
        cairo_t* cr = cairo_create(canvas_.surface());
        auto lines = overlayLines(*player_, r);
        if (web_) {
            const auto ws = web_->stats();
            std::string line = "web pages: " + std::to_string(ws.clients) + " on " + web_->url();
            if (ws.dropped > 0) line += ", " + std::to_string(ws.dropped) + " frames dropped for pages behind";
            lines.push_back(line);
        }
        player_->drawnOver(drawOverlay(cr, lines, canvas_.width()));
        cairo_destroy(cr);
        cairo_surface_flush(canvas_.surface());
    }
    view_->show(canvas_);
    view_->Update();
    player_->presented(player::LiveClock::now());
    ++shown_;
    updateStatus(t);
}

void PlayerFrame::updateStatus(double t) {
    char buf[96];
    const double rate = clock_->rate();
    const std::string speed = rate == 1 ? "" : rate == 0.5 ? "  ½×" : "  " + formatNumber(rate) + "×";
    if (clock_->duration() > 0)
        std::snprintf(buf, sizeof buf, "%s  %.2f / %.2f s%s%s", clock_->playing() ? "▶" : "‖", t, clock_->duration(), clock_->loop() ? "  loop" : "", speed.c_str());
    else std::snprintf(buf, sizeof buf, "%s  %.2f s  live%s", clock_->playing() ? "▶" : "‖", t, speed.c_str());
    SetStatusText(wxString::FromUTF8(buf), 0);
    if (slider_ && !sliding_ && clock_->duration() > 0) slider_->SetValue(static_cast<int>(std::lround(t / clock_->duration() * sliderSteps)));
}

} // namespace chartoon::playerui
