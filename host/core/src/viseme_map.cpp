#include <chartoon/core/viseme_map.hpp>

#include <chartoon/error.hpp>
#include <chartoon/mapping/mapper.hpp>

#include <algorithm>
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
    out.exactIds = true;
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
    // An entry that gives every shape the same value (a constant, a typing mistake in a
    // channel's name) moves nothing as the mouth speaks: said, and refused when none moves.
    const auto& first = out.shapes.at(visemeNames().front()).targets;
    std::string still;
    std::size_t moving = 0;
    for (std::size_t i = 0; i < first.size(); ++i) {
        const bool same = std::all_of(out.shapes.begin(), out.shapes.end(), [&](const auto& s) { return s.second.targets[i].value == first[i].value; });
        if (!same) ++moving;
        else still += (still.empty() ? "" : ", ") + first[i].parameter;
    }
    if (moving == 0)
        throw Error("every mouth shape gives the face the same pose (" + still + "): its expressions do not read the shapes' channels, viseme.A … viseme.X",
                    map.file.empty() ? map.name : map.file);
    if (!still.empty() && warnings)
        warnings->warn(Error("the same in every mouth shape, so they do not move as it speaks: " + still, map.file.empty() ? map.name : map.file));
    return out;
}

} // namespace chartoon::core
