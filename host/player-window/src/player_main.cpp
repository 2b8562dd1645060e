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

#include <iostream>

namespace {

class PlayerApp : public wxApp {
public:
    bool OnInit() override {
        SetAppName("chartoon-player");
        wxInitAllImageHandlers();
        CLI::App cli{"chartoon-player — the CharToon Face Player"};
        chartoon::player::PlayRequest request;
        chartoon::player::addPlayOptions(cli, request);
        std::vector<std::string> args;
        for (int i = argc - 1; i >= 1; --i) args.push_back(argv[i].utf8_string());
        try {
            cli.parse(args);
        } catch (const CLI::ParseError& e) {
            exitCode_ = cli.exit(e) == 0 ? 0 : 2;
            return false;
        }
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
                    frame->serveTo(std::make_unique<chartoon::websocket::FrameServer>(registry_, frame->player().face(0).profile, request.serveWs, &serveWarnings));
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
            exitCode_ = 1;
            return false;
        }
        return true;
    }
    int OnExit() override { return exitCode_; }
    int OnRun() override {
        const int r = wxApp::OnRun();
        return exitCode_ ? exitCode_ : r;
    }

private:
    chartoon::Registry registry_;
    int exitCode_ = 0;
};

} // namespace

wxIMPLEMENT_APP(PlayerApp);
