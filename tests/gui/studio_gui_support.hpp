// What the studio's GUI tests share: the studio in a real window on the virtual display, and
// simulated mouse gestures with time for the window system to deliver them.
#pragma once

#include "main_frame.hpp"
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/xml.hpp>

#include <wx/app.h>
#include <wx/uiaction.h>
#include <wx/utils.h>

#include <chrono>
#include <functional>
#include <thread>

namespace chartoon::studio::gui {

namespace fs = std::filesystem;

inline Registry* registry = nullptr;

// Lets the window system and wx deliver what is pending.
inline void settle(int ms = 60) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    do {
        wxYield();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while (std::chrono::steady_clock::now() < end);
}

struct Studio {
    StudioState state;
    MainFrame* frame;
    explicit Studio(const fs::path& file, std::function<int(const std::string&, const std::string&, long)> ask = {},
                    Registry* plugins = nullptr)
        : state(plugins ? *plugins : *registry) {
        state.ask = std::move(ask);
        frame = new MainFrame(state, file);
        frame->SetSize(1280, 800);
        frame->Show();
        frame->Raise();
        settle(400);
    }
    ~Studio() {
        state.document().history().clear(); // nothing to ask about on close
        frame->Destroy();
        settle(100);
    }
    // Screen position of a drawing point on the canvas.
    wxPoint screen(Point p) { return frame->canvas()->ClientToScreen(frame->canvas()->toWindow(p)); }
};

inline void click(wxUIActionSimulator& sim, wxPoint at) {
    sim.MouseMove(at);
    settle(30);
    sim.MouseClick();
    settle(60);
}

inline void dragTo(wxUIActionSimulator& sim, wxPoint from, wxPoint to) {
    sim.MouseMove(from);
    settle(40);
    sim.MouseDown();
    settle(40);
    for (int i = 1; i <= 8; ++i) {
        sim.MouseMove(from + (to - from) * i / 8);
        settle(20);
    }
    sim.MouseUp();
    settle(80);
}

inline std::string saved(const Face& f) { return writeXmlText(faceToXml(f, CHARTOON_SOURCE_DIR)); }

inline fs::path blankFace() {
    auto file = test::outputDir() / "gui-blank.ctface";
    test::writeFile(file, "<chartoon-face format=\"1\" width=\"400\" height=\"500\" background=\"#ffffff\"><parameters/><components/></chartoon-face>\n");
    return file;
}

} // namespace chartoon::studio::gui
