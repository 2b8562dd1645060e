// Linked-in plugins that are wrong: one built for another ABI, one whose registration throws
// half-way. Each must be refused with its reason and leave nothing registered.
#include <chartoon/plugin.hpp>

#include <stdexcept>

namespace {
void registerNothing(chartoon::Registry&) {}
void registerThenThrow(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "test.builtin-half";
    t.create = [] { return static_cast<chartoon::Component*>(nullptr); };
    r.addComponentType(std::move(t));
    throw std::runtime_error("out of ideas");
}
const chartoon::PluginManifest otherAbi{99, 0, sizeof(chartoon::PluginManifest), "test.builtin-old", "1.0", registerNothing};
const chartoon::PluginManifest throwing{CHARTOON_ABI_MAJOR, CHARTOON_ABI_MINOR, sizeof(chartoon::PluginManifest), "test.builtin-throws", "1.0",
                                        registerThenThrow};
[[maybe_unused]] const bool added = chartoon::addBuiltinPlugin(&otherAbi) && chartoon::addBuiltinPlugin(&throwing);
} // namespace
