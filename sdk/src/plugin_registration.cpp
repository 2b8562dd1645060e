#include "plugin_registration.hpp"

#include <chartoon/error.hpp>

#include <cstddef>

namespace chartoon {
namespace {

constexpr std::size_t minimumManifestSize = offsetof(PluginManifest, registerPlugin) + sizeof(void*);

std::string text(const char* s) { return s ? std::string(s) : std::string(); }

} // namespace

bool registerManifest(Registry& registry, const PluginManifest* m, const std::string& name, std::shared_ptr<const void> library) {
    auto reject = [&](const std::string& reason) {
        registry.recordRejected({name, reason});
        return false;
    };
    if (!m) return reject("it returned no manifest");
    if (m->abiMajor != CHARTOON_ABI_MAJOR)
        return reject("built for CharToon ABI " + std::to_string(m->abiMajor) + "." + std::to_string(m->abiMinor) +
                      ", this host has ABI " + std::to_string(CHARTOON_ABI_MAJOR) + "." + std::to_string(CHARTOON_ABI_MINOR));
    if (m->abiMinor > CHARTOON_ABI_MINOR)
        return reject("built for the newer CharToon ABI " + std::to_string(m->abiMajor) + "." + std::to_string(m->abiMinor) +
                      "; this host has " + std::to_string(CHARTOON_ABI_MAJOR) + "." + std::to_string(CHARTOON_ABI_MINOR));
    if (m->manifestSize > sizeof(PluginManifest))
        return reject("its manifest (" + std::to_string(m->manifestSize) + " bytes) is larger than this host knows (" +
                      std::to_string(sizeof(PluginManifest)) + " bytes)");
    if (m->manifestSize < minimumManifestSize)
        return reject("its manifest (" + std::to_string(m->manifestSize) + " bytes) is too small");
    const std::string id = text(m->id), version = text(m->version);
    if (id.empty()) return reject("its manifest has no plugin id");
    if (!m->registerPlugin) return reject("plugin '" + id + "' has no register function");
    for (const auto& other : registry.loadedPlugins())
        if (other.id == id) return reject("plugin '" + id + "' is already loaded from " + other.file);

    // Registration goes into a scratch registry first, so a plugin that throws half-way or
    // clashes with another leaves nothing behind.
    Registry staged;
    try {
        m->registerPlugin(staged);
    } catch (const std::exception& e) {
        return reject("plugin '" + id + "' failed while registering: " + e.what());
    } catch (...) {
        return reject("plugin '" + id + "' failed while registering");
    }
    LoadedPlugin info{id, version, name, {}, {}, {}, {}, {}};
    for (const auto* t : staged.componentTypes()) info.types.push_back(t->id);
    for (const auto* o : staged.operatorTypes()) info.operators.push_back(o->id);
    for (const auto* i : staged.importerTypes()) info.importers.push_back(i->id);
    for (const auto* x : staged.exporterTypes()) info.exporters.push_back(x->id);
    for (const auto* l : staged.liveSourceTypes()) info.liveSources.push_back(l->id);
    try {
        registry.merge(std::move(staged), id, std::move(library));
    } catch (const Error& e) {
        return reject("plugin '" + id + "': " + e.message());
    }
    registry.recordLoaded(std::move(info));
    return true;
}

} // namespace chartoon
