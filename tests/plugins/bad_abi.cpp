// A plugin built for another ABI major: must be refused before anything in it runs.
#include <chartoon/plugin.hpp>

#include <stdexcept>

namespace {
void registerPlugin(chartoon::Registry&) { throw std::logic_error("must never be called"); }
const chartoon::PluginManifest manifest{CHARTOON_ABI_MAJOR + 1, 0, sizeof(chartoon::PluginManifest), "test.bad-abi", "1", registerPlugin};
const chartoon::PluginManifest* entry() { return &manifest; }
} // namespace
BOOST_DLL_ALIAS(entry, chartoon_plugin_manifest)
