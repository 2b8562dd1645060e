// What loading a plugin and linking one in have in common: the manifest's checks and
// registration that either succeeds whole or leaves the registry as it was.
#pragma once

#include <chartoon/plugin.hpp>

#include <memory>
#include <string>

namespace chartoon {

// Records the plugin as loaded (returns true) or rejected with its reason; never throws for a
// bad plugin. `file` names where it came from; `library` keeps its code alive (null when it
// is linked in).
bool registerManifest(Registry& registry, const PluginManifest* manifest, const std::string& file,
                      std::shared_ptr<const void> library);

} // namespace chartoon
