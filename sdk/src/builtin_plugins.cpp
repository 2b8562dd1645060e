#include <chartoon/builtin_plugins.hpp>

#include "plugin_registration.hpp"

#include <vector>

namespace chartoon {
namespace {

// Filled while the program starts, by each linked-in plugin's static initialiser: a function's
// static, so that it exists before the first of them runs.
std::vector<const PluginManifest*>& builtins() {
    static std::vector<const PluginManifest*> list;
    return list;
}

} // namespace

bool addBuiltinPlugin(const PluginManifest* manifest) {
    builtins().push_back(manifest);
    return true;
}

std::size_t loadBuiltinPlugins(Registry& registry) {
    std::size_t loaded = 0;
    for (const PluginManifest* m : builtins())
        if (registerManifest(registry, m, "built in", nullptr)) ++loaded;
    return loaded;
}

} // namespace chartoon
