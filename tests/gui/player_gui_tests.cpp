// The player window on a virtual display: it opens, plays (frames advance on the clock), shows
// and hides its overlay from the keyboard, pauses and seeks, and shows a live packet the
// moment it arrives.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "player_frame.hpp"
#include "stats_overlay.hpp"
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/player/play_request.hpp>
#include <chartoon/wx/raster_to_wx.hpp>

#include <wx/app.h>
#include <wx/image.h>
#include <wx/uiaction.h>

#include <cairo.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

using namespace chartoon;
using namespace chartoon::playerui;
namespace fs = std::filesystem;

namespace {

Registry* registry = nullptr;
const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";

void settle(int ms = 60) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    do {
        wxYield();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    } while (std::chrono::steady_clock::now() < end);
}

struct Window {
    PlayerFrame* frame;
    explicit Window(const player::PlayRequest& r) {
        auto scene = player::sceneFor(r, *registry);
        auto options = player::playerOptionsFor(r, scene);
        frame = new PlayerFrame(*registry, std::move(scene), std::move(options), {}, r.loop);
        frame->SetSize(1000, 700);
        frame->Show();
        frame->Raise();
        settle(300);
    }
    ~Window() {
        frame->Close(true);
        settle(100);
    }
};

long differingPixels(const wxImage& a, const wxImage& b) {
    if (a.GetWidth() != b.GetWidth() || a.GetHeight() != b.GetHeight()) return -1;
    long n = 0;
    const unsigned char *p = a.GetData(), *q = b.GetData();
    for (long i = 0; i < static_cast<long>(a.GetWidth()) * a.GetHeight(); ++i)
        n += p[3 * i] != q[3 * i] || p[3 * i + 1] != q[3 * i + 1] || p[3 * i + 2] != q[3 * i + 2];
    return n;
}

// Keys reach the window a little later: waits (up to 2 s) until `done` says they did.
template <class F>
bool keyUntil(int code, F done) {
    wxUIActionSimulator sim;
    sim.Char(code);
    for (int i = 0; i < 100 && !done(); ++i) settle(20);
    return done();
}

} // namespace

TEST_CASE("the player window plays a face's animation on the clock, frames advancing") {
    player::PlayRequest r;
    r.target = (repertoire / "faces/default.ctface").string();
    r.source = (repertoire / "animations/default.ctanim").string();
    Window w(r);
    REQUIRE(w.frame->clock().playing());
    const double t0 = w.frame->clock().time();
    const wxImage first = w.frame->view().shown().Copy();
    const std::size_t shown0 = w.frame->framesShown(), dropped0 = w.frame->framesDropped();
    const auto wall0 = std::chrono::steady_clock::now();
    settle(1000);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    // About 60 frames a second, each tick shown or dropped; a loaded machine may drop some.
    CHECK(w.frame->framesShown() - shown0 > 20);
    CHECK(static_cast<double>(w.frame->framesShown() + w.frame->framesDropped() - shown0 - dropped0) == Approx(60 * wall).margin(6 + 0.1 * 60 * wall));
    // The play time is the wall clock's.
    CHECK(w.frame->clock().time() - t0 == Approx(wall).margin(0.1));
    CHECK(differingPixels(first, w.frame->view().shown()) > 0); // the face moved
    w.frame->view().shown().SaveFile(wxString::FromUTF8((test::outputDir() / "player-window.png").string()), wxBITMAP_TYPE_PNG);
}

TEST_CASE("the overlay is toggled with O; Space pauses, Home goes to the start") {
    player::PlayRequest r;
    r.target = (repertoire / "faces/default.ctface").string();
    r.source = (repertoire / "animations/default.ctanim").string();
    Window w(r);
    w.frame->view().SetFocus();
    settle(100);
    CHECK_FALSE(w.frame->overlayShown());
    CHECK(keyUntil('o', [&] { return w.frame->overlayShown(); }));
    REQUIRE(keyUntil(' ', [&] { return !w.frame->clock().playing(); }));
    settle(100);
    const wxImage with = w.frame->view().shown().Copy();
    // The overlay is the dark box of text in the top left corner.
    const unsigned char* px = with.GetData() + 3 * (12 * with.GetWidth() + 12);
    CHECK(px[0] + px[1] + px[2] < 3 * 90);
    const auto lines = overlayLines(w.frame->player(), {60, 0, 0, false});
    CHECK_THAT(lines.front(), Catch::Contains("fps") && Catch::Contains("dropped") && Catch::Contains("paused"));
    // Frames drawn at once for packets are told apart from the rate's.
    CHECK(overlayLines(w.frame->player(), {60, 0, 0, true, 60}).front() == "60.0 fps   0 dropped   playing 0.00 s");
    CHECK(overlayLines(w.frame->player(), {60, 0, 0, true, 110}).front() ==
          "60.0 fps   0 dropped   playing 0.00 s   (110 drawn a second in all, for packets too)");
    // In a narrow window a long line is broken between words, not cut off.
    {
        cairo_surface_t* narrow = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 300, 200);
        cairo_t* cr = cairo_create(narrow);
        const std::vector<std::string> longLine = {
            "live (ascii udp://127.0.0.1:7000): 3 packets, 2 dropped (2 malformed, 0 truncated, 0 oversized, 0 flooding), latency 0.5 ms (p99 0.9 ms)"};
        const PixelRect whole = drawOverlay(cr, longLine), fitted = drawOverlay(cr, longLine, 300);
        CHECK(whole.x1 > 300);
        CHECK(fitted.x1 <= 301); // the box and its antialiased edge
        CHECK(fitted.y1 - fitted.y0 >= 3 * 17);
        cairo_destroy(cr);
        cairo_surface_destroy(narrow);
    }
    // The rate is in the status bar.
    CHECK(keyUntil('3', [&] { return w.frame->GetStatusBar()->GetStatusText(0).utf8_string().find("2×") != std::string::npos; }));
    CHECK(keyUntil('1', [&] { return w.frame->GetStatusBar()->GetStatusText(0).utf8_string().find("½×") != std::string::npos; }));
    CHECK(keyUntil('2', [&] { return w.frame->GetStatusBar()->GetStatusText(0).utf8_string().find("×") == std::string::npos; }));
    CHECK(keyUntil('o', [&] { return !w.frame->overlayShown(); }));
    CHECK(differingPixels(with, w.frame->view().shown()) > 100);
    // Paused, nothing advances.
    const double paused = w.frame->clock().time();
    const std::size_t shown = w.frame->framesShown();
    settle(300);
    CHECK(w.frame->clock().time() == paused);
    CHECK(w.frame->framesShown() == shown);
    w.frame->seekTo(3);
    CHECK(keyUntil(WXK_HOME, [&] { return w.frame->clock().time() == 0; }));
    CHECK(keyUntil(' ', [&] { return w.frame->clock().playing(); }));
}

namespace {

// What the window shows against the same moment drawn whole, at the size it shows it.
long differsFromWhole(Window& w) {
    const wxImage shown = w.frame->view().shown().Copy();
    const wxSize client = w.frame->view().GetClientSize();
    const auto& scene = w.frame->player().scene();
    const auto box = wx::letterbox(scene.width, scene.height, client.x, client.y);
    RasterCanvas whole(box.width, box.height);
    w.frame->player().paint(whole, box.scale); // the last update, every pixel drawn
    wxImage expected;
    wx::toImage(whole, expected);
    return differingPixels(shown, expected);
}

} // namespace

TEST_CASE("drawing only what changed, the window shows what a whole redraw shows: playing, after the overlay, resized") {
    // The scene of three faces, each driven by the Live Link take in the performer's place.
    player::PlayRequest r;
    r.target = (repertoire / "scenes/three-faces-one-performer.ctscene").string();
    r.inputs = {"performer=" + (fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv").string()};
    r.loop = true;
    Window w(r);
    w.frame->view().SetFocus();
    settle(100);
    // Playing with the overlay over the frames, then without it, then paused.
    CHECK(keyUntil('o', [&] { return w.frame->overlayShown(); }));
    settle(700);
    CHECK(keyUntil('o', [&] { return !w.frame->overlayShown(); }));
    settle(500);
    REQUIRE(keyUntil(' ', [&] { return !w.frame->clock().playing(); }));
    settle(100);
    CHECK(differsFromWhole(w) == 0);
    // Smaller: another scale, every face's background drawn again at it.
    const int before = w.frame->view().shown().GetWidth();
    w.frame->SetSize(760, 480);
    settle(300);
    CHECK(w.frame->view().shown().GetWidth() < before);
    CHECK(differsFromWhole(w) == 0);
    // Playing at that size, paused again.
    REQUIRE(keyUntil(' ', [&] { return w.frame->clock().playing(); }));
    settle(600);
    REQUIRE(keyUntil(' ', [&] { return !w.frame->clock().playing(); }));
    settle(100);
    CHECK(differsFromWhole(w) == 0);
    w.frame->view().shown().SaveFile(wxString::FromUTF8((test::outputDir() / "player-window-three-faces.png").string()), wxBITMAP_TYPE_PNG);
}

TEST_CASE("a live packet shows in the window at once") {
    player::PlayRequest r;
    r.target = (repertoire / "faces/default.ctface").string();
    r.live = "ascii";
    r.listen = "udp://127.0.0.1:0";
    r.overlay = true;
    Window w(r);
    w.frame->setOverlay(true);
    const auto views = w.frame->player().inputs();
    REQUIRE(views.size() == 1);
    const int port = views[0].input->bound().port;
    settle(200);
    const wxImage before = w.frame->view().shown().Copy();
    CHECK(w.frame->player().values(0).get("mouth.open") == 0);
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    const std::string packet = "mouth.open eye.left.open\n1 0\n";
    ::sendto(fd, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::close(fd);
    settle(200);
    CHECK(w.frame->player().values(0).get("mouth.open") == 1);
    CHECK(views[0].input->stats().frames == 1);
    CHECK(differingPixels(before, w.frame->view().shown()) > 200);
    CHECK_THAT(overlayLines(w.frame->player(), {}).at(1), Catch::Contains("1 packet, 0 dropped") && Catch::Contains("latency"));
    // A face played alone is named in the title for the face.
    CHECK(w.frame->GetTitle().utf8_string() == "CharToon Player — Default");
    // Two bad packets: the overlay says why, with the latest reason.
    const int bad = ::socket(AF_INET, SOCK_DGRAM, 0);
    for (const std::string p : {"1 2 3\n", "a=zz\n"}) {
        ::sendto(bad, p.data(), p.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
        settle(50);
    }
    ::close(bad);
    for (int i = 0; i < 40 && views[0].input->stats().malformed < 2; ++i) settle(50);
    REQUIRE(views[0].input->stats().malformed == 2);
    const auto lines = overlayLines(w.frame->player(), {});
    REQUIRE(lines.size() == 3);
    CHECK_THAT(lines[1], Catch::Contains("3 packets, 2 dropped (2 malformed"));
    CHECK(lines[2] == "  malformed packet dropped: 'zz' is not a number (in a=…)");
    w.frame->view().shown().SaveFile(wxString::FromUTF8((test::outputDir() / "player-window-live.png").string()), wxBITMAP_TYPE_PNG);
}

int main(int argc, char** argv) {
    wxApp::SetInstance(new wxApp());
    int wxArgc = 1;
    char* wxArgv[] = {argv[0], nullptr};
    if (!wxEntryStart(wxArgc, wxArgv)) {
        std::fprintf(stderr, "player-gui-tests: no display (run under xvfb-run)\n");
        return 1;
    }
    wxInitAllImageHandlers();
    Registry reg;
    loadPlugins(reg, defaultPluginDirectories());
    registry = &reg;
    const int result = Catch::Session().run(argc, argv);
    wxEntryCleanup();
    return result;
}
