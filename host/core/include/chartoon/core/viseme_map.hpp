// How a face that is not built like the repertoire's mouths speaks: a map of the nine mouth
// shapes' channels (viseme.A … viseme.X) onto its own parameters, read as nine poses for
// lip-sync's blending (docs/lipsync.md, "A mouth of its own").
#pragma once

#include <chartoon/core/lipsync.hpp>
#include <chartoon/mapping/map_file.hpp>

namespace chartoon::core {

// Each shape's pose: the map's value of every parameter it binds on this face while that
// shape's channel is 1 and the others 0. Parameters the face lacks and expressions reading
// other channels are left out with a warning; a map that drives none of the face's parameters
// from the shapes throws Error naming the map.
VisemeSet visemesFromMap(const mapping::MapFile& map, const Profile& profile, Diagnostics* warnings = nullptr);

} // namespace chartoon::core
