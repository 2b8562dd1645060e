// chartoon.formats-native — CharToon's own files of values over time, as importers like any
// other format's: .ctanim (knots per channel) and .ctmovie (frames at a rate).
#include <chartoon/animation.hpp>
#include <chartoon/error.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/plugin.hpp>

namespace {

using namespace chartoon;

ImporterType animationImporter() {
    ImporterType t;
    t.id = "chartoon.ctanim";
    t.displayName = "CharToon animation";
    t.extensions = {".ctanim"};
    // Its root element, wherever the file is named: an XML declaration or comments may come first.
    t.sniff = [](const std::filesystem::path&, std::string_view head) { return head.find("<chartoon-animation") != std::string_view::npos; };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        ImportedData d;
        d.animation = loadAnimation(file, warnings);
        return d;
    };
    return t;
}

ImporterType movieImporter() {
    ImporterType t;
    t.id = "chartoon.ctmovie";
    t.displayName = "CharToon movie script";
    t.extensions = {".ctmovie"};
    // Tab-separated text has no mark of its own: known by its extension.
    t.read = [](const std::filesystem::path& file, Diagnostics*) {
        ImportedData d;
        d.frames = loadMovieScript(file);
        return d;
    };
    return t;
}

void registerPlugin(Registry& r) {
    r.addImporter(animationImporter());
    r.addImporter(movieImporter());
}

} // namespace

CHARTOON_PLUGIN("chartoon.formats-native", "0.1.0", registerPlugin)
