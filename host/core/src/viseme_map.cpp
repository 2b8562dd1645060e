#include <chartoon/core/viseme_map.hpp>

#include <chartoon/error.hpp>
#include <chartoon/mapping/mapper.hpp>

#include <optional>

namespace chartoon::core {

VisemeSet visemesFromMap(const mapping::MapFile& map, const Profile& profile, Diagnostics* warnings) {
    std::vector<std::string> channels;
    for (const auto& n : visemeNames()) channels.push_back("viseme." + n);
    std::optional<mapping::Mapper> mapper;
    try {
        mapper.emplace(map, channels, profile, warnings);
    } catch (const Error& e) {
        // The mapper's reason names the map already; what to do about it is the lip-sync's to say.
        throw Error(std::string(e.what()) + ": a lip-sync's map drives the face's parameters from the mouth shapes' channels, viseme.A … viseme.X");
    }
    // Shapes are held, not calibrated: a rest would be learnt from whichever shape came first.
    mapper->zeroUncalibratedRests();
    VisemeSet out;
    for (std::size_t s = 0; s < channels.size(); ++s) {
        auto in = mapper->inputs();
        for (std::size_t i = 0; i < in.size(); ++i) in[i] = i == s ? 1.0 : 0.0;
        ParameterValues values(profile);
        mapper->map(values);
        Expression pose;
        pose.name = "viseme " + visemeNames()[s] + " (" + map.name + ")";
        pose.feature = "mouth";
        pose.blend = ExpressionBlend::Overwrite;
        for (std::size_t p : mapper->parameters())
            pose.targets.push_back({profile.parameters()[p].id, profile.parameters()[p].clamp(values.at(p))});
        out.shapes.emplace(visemeNames()[s], std::move(pose));
    }
    return out;
}

} // namespace chartoon::core
