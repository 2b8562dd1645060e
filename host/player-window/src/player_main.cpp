// chartoon-player TARGET [FILE] [options]: the Face Player's window; the same arguments as
// `chartoon play` (docs/player.md).
#include "player_frame.hpp"

#include <chartoon/error.hpp>
#include <chartoon/player/play_options.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/registry.hpp>

#include <wx/app.h>
#include <wx/image.h>
#include <wx/msgdlg.h>

#include <cstdlib>
#include <iostream>

namespace {

// The command line, read before wx starts: --help and usage mistakes are answered without a
// display, with the exit codes `chartoon` uses (0, and 2 for a mistake).
chartoon::player::PlayRequest request;

class PlayerApp : public wxApp {
public:
    bool OnInit() override {
        SetAppName("chartoon-player");
        wxInitAllImageHandlers();
        try {
            chartoon::loadPlugins(registry_, chartoon::defaultPluginDirectories());
            chartoon::Diagnostics warnings;
            auto scene = chartoon::player::sceneFor(request, registry_, &warnings);
            for (const auto& w : warnings.warnings()) std::cerr << "chartoon-player: warning: " << w.what() << "\n";
            auto options = chartoon::player::playerOptionsFor(request, scene);
            const auto audio = chartoon::player::audioFor(request, scene);
            auto* frame = new chartoon::playerui::PlayerFrame(registry_, std::move(scene), std::move(options), audio, request.loop);
            frame->setOverlay(request.overlay);
            if (!request.serveWs.empty()) {
                chartoon::Diagnostics serveWarnings;
                try {
                    chartoon::websocket::BroadcastOptions wo;
                    wo.origins = request.wsOrigins;
                    frame->serveTo(std::make_unique<chartoon::websocket::FrameServer>(registry_, frame->player().face(0).profile, request.serveWs,
                                                                                      &serveWarnings, wo));
                } catch (const chartoon::Error& e) {
                    frame->Destroy();
                    throw chartoon::Error("--serve-ws: " + e.message());
                }
                for (const auto& w : serveWarnings.warnings()) std::cerr << "chartoon-player: warning: " << w.what() << "\n";
                std::cerr << "serving " << frame->player().placement(0).id << "'s frames to web pages on " << frame->webServer()->url() << "\n";
            }
            frame->Show();
            if (request.fullScreen) frame->setFullScreen(true);
            for (const auto& v : frame->player().inputs())
                std::cerr << "listening for " << v.input->type().protocol << " on " << v.input->bound().text() << "\n";
            if (!frame->soundProblem().empty()) std::cerr << "chartoon-player: warning: " << frame->soundProblem() << "\n";
        } catch (const std::exception& e) {
            std::cerr << "chartoon-player: " << e.what() << "\n";
            exitCode = 1;
            return false;
        }
        started = true;
        return true;
    }

    static inline int exitCode = 0;
    static inline bool started = false;

private:
    chartoon::Registry registry_;
};

} // namespace

wxIMPLEMENT_APP_NO_MAIN(PlayerApp);

int main(int argc, char** argv) {
    CLI::App cli{"chartoon-player — the CharToon Face Player: the same arguments as `chartoon play` without --headless"};
    cli.name("chartoon-player");
    chartoon::player::addPlayOptions(cli, request);
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e) == 0 ? 0 : 2;
    }
    try {
        chartoon::player::checkOptions(request); // options that do not go together
    } catch (const chartoon::Error& e) {
        std::cerr << "chartoon-player: " << e.what() << "\n";
        return 2;
    }
    if (!chartoon::player::displayGiven()) {
        std::cerr << "chartoon-player: no display to open the window on (DISPLAY is not set); `chartoon play --headless` plays without a window\n";
        return 1;
    }
    const int r = wxEntry(argc, argv);
    if (PlayerApp::exitCode) return PlayerApp::exitCode;
    if (!PlayerApp::started) {
        // wx could not start (it said why): most often a display that cannot be opened.
        const char* display = std::getenv("DISPLAY");
        std::cerr << "chartoon-player: the window could not be opened on display '" << (display ? display : "") << "'; `chartoon play --headless` plays without a window\n";
        return 1;
    }
    return r;
}
