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
    const double f = std::round(std::max(0.0, t) * movie_.fps);
    movie_.valuesAt(std::min(static_cast<std::size_t>(f), movie_.frames() - 1), out);
}

std::unique_ptr<ValueSource> makeValueSource(ImportedData data, const Profile& profile, const std::string& name,
                                             std::vector<std::string>* warnings) {
    if (warnings)
        for (const auto& c : data.channelNames())
            if (!profile.find(c)) warnings->push_back(name + ": channel '" + c + "' is not a parameter of the face; ignored");
    if (data.frames) return std::make_unique<MovieSource>(std::move(*data.frames));
    return std::make_unique<AnimationSource>(std::move(data.animation));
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
