// A manifest larger than the host knows (as from a newer SDK that grew it).
#include <chartoon/plugin.hpp>

#include <stdexcept>

namespace {
void registerPlugin(chartoon::Registry&) { throw std::logic_error("must never be called"); }
struct Bigger {
    chartoon::PluginManifest base;
    const char* extra;
};
const Bigger manifest{{CHARTOON_ABI_MAJOR, CHARTOON_ABI_MINOR, sizeof(Bigger), "test.big-manifest", "1", registerPlugin}, "more"};
const chartoon::PluginManifest* entry() { return &manifest.base; }
} // namespace
BOOST_DLL_ALIAS(entry, chartoon_plugin_manifest)
