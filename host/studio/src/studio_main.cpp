// chartoon-studio [FACE] [ANIMATION…]: the Face Editor with the face (with none, the default
// repertoire face) and the Animation Editor with the animations, each in its tab.
#include "main_frame.hpp"
#include "score_panel.hpp"

#include <chartoon/core/part_library.hpp>
#include <chartoon/plugin_loader.hpp>

#include <wx/app.h>
#include <wx/image.h>
#include <wx/msgdlg.h>

namespace {

class StudioApp : public wxApp {
public:
    bool OnInit() override {
        SetAppName("chartoon-studio");
        wxInitAllImageHandlers();
        chartoon::loadPlugins(registry_, chartoon::defaultPluginDirectories());
        state_ = std::make_unique<chartoon::studio::StudioState>(registry_);
        std::filesystem::path file = argc > 1 ? std::filesystem::path(argv[1].utf8_string())
                                              : chartoon::core::PartLibrary::bundledRepertoire() / "faces/default.ctface";
        auto* frame = new chartoon::studio::MainFrame(*state_, file);
        frame->Show();
        for (int i = 2; i < argc; ++i) {
            frame->showScore();
            frame->score()->openAnimation(argv[i].utf8_string());
        }
        if (!registry_.rejectedPlugins().empty()) {
            std::string why = "Some plugins were refused:";
            for (const auto& r : registry_.rejectedPlugins()) why += "\n" + r.file + ": " + r.reason;
            frame->showError(why);
        }
        return true;
    }

    // Whatever still escapes an event handler is shown, and the studio goes on: the document
    // is as the failed command left it, which commits keep unchanged.
    bool OnExceptionInMainLoop() override {
        std::string what = "unknown exception";
        try {
            throw;
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
        wxMessageBox(wxString::FromUTF8("Something went wrong: " + what + "\n\nYour work is kept; please save it."), "CharToon Studio",
                     wxOK | wxICON_ERROR);
        return true;
    }

private:
    chartoon::Registry registry_;
    std::unique_ptr<chartoon::studio::StudioState> state_;
};

} // namespace

wxIMPLEMENT_APP(StudioApp);
