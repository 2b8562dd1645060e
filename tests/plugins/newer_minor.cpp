// A plugin that needs a newer minor ABI than the host has.
#include <chartoon/plugin.hpp>

#include <stdexcept>

namespace {
void registerPlugin(chartoon::Registry&) { throw std::logic_error("must never be called"); }
const chartoon::PluginManifest manifest{CHARTOON_ABI_MAJOR, CHARTOON_ABI_MINOR + 1, sizeof(chartoon::PluginManifest), "test.newer-minor", "1", registerPlugin};
const chartoon::PluginManifest* entry() { return &manifest; }
} // namespace
BOOST_DLL_ALIAS(entry, chartoon_plugin_manifest)
