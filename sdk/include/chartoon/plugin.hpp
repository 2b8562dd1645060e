// What a plugin exports: one Boost.DLL alias returning a manifest, checked by the host
// before anything else in the plugin runs (docs/architecture.md, "Plugins and the registry").
//
//     static void registerTypes(chartoon::Registry& r) { r.addComponentType(...); }
//     CHARTOON_PLUGIN("org.example.stars", "1.0.0", registerTypes)
#pragma once

#include <chartoon/registry.hpp>

#if !defined(CHARTOON_STATIC_PLUGINS)
#include <boost/dll/alias.hpp>
#endif

#include <cstdint>

#define CHARTOON_ABI_MAJOR 2
#define CHARTOON_ABI_MINOR 2

namespace chartoon {

// Fields are only ever appended; manifestSize tells the host how much of this struct a
// plugin was built with.
struct PluginManifest {
    std::uint32_t abiMajor;
    std::uint32_t abiMinor;
    std::uint32_t manifestSize;
    const char* id;
    const char* version;
    void (*registerPlugin)(Registry& registry);
};

using PluginEntry = const PluginManifest*();

// Where nothing can be loaded at run time (the browser build), plugins are compiled with
// CHARTOON_STATIC_PLUGINS and linked in, and each hands its manifest over here as the program
// starts; loadBuiltinPlugins() registers them with loadPlugin()'s checks
// (chartoon/builtin_plugins.hpp).
CHARTOON_API bool addBuiltinPlugin(const PluginManifest* manifest);

} // namespace chartoon

// The name of the exported alias, as the host looks it up.
#define CHARTOON_PLUGIN_ENTRY "chartoon_plugin_manifest"

#if defined(CHARTOON_STATIC_PLUGINS)
#define CHARTOON_PLUGIN(ID, VERSION, REGISTER)                                                  \
    namespace {                                                                                 \
    const ::chartoon::PluginManifest chartoonPluginManifest{                                    \
        CHARTOON_ABI_MAJOR, CHARTOON_ABI_MINOR,                                                 \
        static_cast<std::uint32_t>(sizeof(::chartoon::PluginManifest)), ID, VERSION, REGISTER}; \
    [[maybe_unused]] const bool chartoonPluginAdded = ::chartoon::addBuiltinPlugin(&chartoonPluginManifest); \
    }
#else
#define CHARTOON_PLUGIN(ID, VERSION, REGISTER)                                                  \
    namespace {                                                                                 \
    const ::chartoon::PluginManifest chartoonPluginManifest{                                    \
        CHARTOON_ABI_MAJOR, CHARTOON_ABI_MINOR,                                                 \
        static_cast<std::uint32_t>(sizeof(::chartoon::PluginManifest)), ID, VERSION, REGISTER}; \
    const ::chartoon::PluginManifest* chartoonPluginEntry() { return &chartoonPluginManifest; } \
    }                                                                                           \
    BOOST_DLL_ALIAS(chartoonPluginEntry, chartoon_plugin_manifest)
#endif
