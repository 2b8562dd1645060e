// Finding and loading plugins: the search path, the ABI check, and registration that
// either succeeds whole or leaves the registry as it was.
#pragma once

#include <chartoon/export.hpp>

#include <filesystem>
#include <vector>

namespace chartoon {

class Registry;

// Beside the SDK library (lib/chartoon/plugins, in the build tree and when installed),
// then each folder of CHARTOON_PLUGIN_PATH (colon-separated). Folders that do not exist are
// left out.
CHARTOON_API std::vector<std::filesystem::path> defaultPluginDirectories();

// Loads every *.so in each folder, in name order. Each plugin is loaded or recorded as
// rejected with its reason (registry.loadedPlugins() / rejectedPlugins()); never throws for
// a bad plugin.
CHARTOON_API void loadPlugins(Registry& registry, const std::vector<std::filesystem::path>& directories);
// Returns whether the plugin was loaded.
CHARTOON_API bool loadPlugin(Registry& registry, const std::filesystem::path& file);

} // namespace chartoon
