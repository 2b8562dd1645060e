#include <chartoon/error.hpp>
#include <chartoon/player/value_source.hpp>
#include <chartoon/registry.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon::player {

void MovieSource::valuesAt(double t, ParameterValues& out) const {
    if (movie_.frames() == 0) {
        out.resetToNeutral();
        return;
    }
    movie_.valuesAt(movie_.frameAt(t), out);
}

std::unique_ptr<ValueSource> makeValueSource(ImportedData data, const Profile& profile, const std::string& name,
                                             std::vector<std::string>* warnings) {
    if (warnings) {
        // One line, however many: a tracker's 61 channels on a face that has none of them
        // is one fact (mapping a source onto a face's parameters is a .ctmap's work).
        const auto names = data.channelNames();
        std::vector<std::string> unknown;
        for (const auto& c : names)
            if (!profile.find(c)) unknown.push_back(c);
        if (!unknown.empty() && unknown.size() == names.size()) {
            warnings->push_back(name + ": none of its " + std::to_string(names.size()) + " channels is a parameter of the face, which stays at its neutral");
        } else if (!unknown.empty()) {
            std::string list;
            for (std::size_t i = 0; i < unknown.size() && i < 6; ++i) list += (i ? ", " : "") + unknown[i];
            if (unknown.size() > 6) list += ", … (" + std::to_string(unknown.size()) + " in all)";
            warnings->push_back(name + (unknown.size() == 1 ? ": channel " + list + " is not a parameter of the face; ignored"
                                                             : ": channels " + list + " are not parameters of the face; ignored"));
        }
    }
    if (data.frames) return std::make_unique<MovieSource>(std::move(*data.frames));
    return std::make_unique<AnimationSource>(std::move(data.animation), data.rate);
}

std::unique_ptr<ValueSource> openValueSource(const Registry& registry, const std::filesystem::path& file,
                                             const Profile& profile, std::vector<std::string>* warnings) {
    Diagnostics diagnostics;
    ImportedData data = registry.importFile(file, &diagnostics);
    if (warnings)
        for (const auto& w : diagnostics.warnings()) warnings->push_back(w.what());
    return makeValueSource(std::move(data), profile, file.string(), warnings);
}

} // namespace chartoon::player
