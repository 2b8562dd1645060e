// chartoon.formats-native — CharToon's own files of values over time, as importers and
// exporters like any other format's: .ctanim (knots per channel) and .ctmovie (frames at a rate).
#include "native_exporters.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/error.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/plugin.hpp>

#include <cctype>
#include <string>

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
        AnimationFile f = loadAnimationFile(file, warnings);
        d.animation = std::move(f.animation);
        d.labels = std::move(f.labels); // the sound is the host's to find (animation_file.hpp)
        return d;
    };
    return t;
}

ImporterType movieImporter() {
    ImporterType t;
    t.id = "chartoon.ctmovie";
    t.displayName = "CharToon movie script";
    t.extensions = {".ctmovie"};
    // Text: "#" lines, then a header of frame and time columns (tabs, or commas from a
    // spreadsheet). Known by that when renamed; never by XML.
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        std::size_t at = 0;
        if (head.substr(0, 3) == "\xEF\xBB\xBF") at = 3;
        while (at < head.size()) {
            const auto eol = head.find('\n', at);
            std::string_view line = head.substr(at, eol == std::string_view::npos ? std::string_view::npos : eol - at);
            at = eol == std::string_view::npos ? head.size() : eol + 1;
            while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
            if (line.empty() || line.front() == '#') continue;
            std::string low(line.substr(0, 12));
            for (auto& ch : low) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            return low.starts_with("frame\ttime") || low.starts_with("frame,time") || low.starts_with("\"frame\"");
        }
        return false;
    };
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
    r.addExporter(formats::movieScriptExporter());
    r.addExporter(formats::animationExporter());
}

} // namespace

CHARTOON_PLUGIN("chartoon.formats-native", "0.1.0", registerPlugin)
