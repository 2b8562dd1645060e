#include <chartoon/error.hpp>
#include <chartoon/player/value_source.hpp>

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

std::unique_ptr<ValueSource> openValueSource(const std::filesystem::path& file, const Profile& profile,
                                             std::vector<std::string>* warnings) {
    const std::string ext = file.extension().string();
    if (ext == ".ctmovie") {
        MovieReadOptions o;
        o.profile = &profile;
        MovieReadReport report;
        MovieScript m = loadMovieScript(file, o, &report);
        if (warnings)
            for (const auto& c : report.unknownColumns)
                warnings->push_back(file.string() + ": column '" + c + "' is not a parameter of the face; ignored");
        return std::make_unique<MovieSource>(std::move(m));
    }
    if (ext == ".ctanim") {
        Animation a = loadAnimation(file);
        if (warnings)
            for (const auto& c : a.channels)
                if (!profile.find(c.parameter))
                    warnings->push_back(file.string() + ": channel '" + c.parameter + "' is not a parameter of the face; ignored");
        return std::make_unique<AnimationSource>(std::move(a));
    }
    throw Error("not an animation or movie script (expected .ctanim or .ctmovie)", file.string());
}

} // namespace chartoon::player
