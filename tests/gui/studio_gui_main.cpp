// The studio's GUI tests' runner: wx on the virtual display, the plugins loaded once.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "studio_gui_support.hpp"

#include <chartoon/plugin_loader.hpp>

#include <wx/image.h>

#include <cstdio>

using namespace chartoon;

int main(int argc, char** argv) {
    wxApp::SetInstance(new wxApp());
    int wxArgc = 1;
    char* wxArgv[] = {argv[0], nullptr};
    if (!wxEntryStart(wxArgc, wxArgv)) {
        std::fprintf(stderr, "studio-tests: no display (run under xvfb-run)\n");
        return 1;
    }
    wxInitAllImageHandlers();
    Registry r;
    loadPlugins(r, defaultPluginDirectories());
    studio::gui::registry = &r;
    const int result = Catch::Session().run(argc, argv);
    studio::gui::registry = nullptr;
    wxEntryCleanup();
    return result;
}
