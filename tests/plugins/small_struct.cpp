// Registers a component type whose struct claims to be smaller than any layout this host
// reads (as a plugin built against an unknown SDK would): refused with its sizes.
#include <chartoon/plugin.hpp>

namespace {
struct Nothing final : chartoon::ComponentBase<Nothing> {
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override {}
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point>, chartoon::PosedComponent&) const override {}
};
void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.structSize = 8;
    t.id = "test.small-struct";
    t.create = [] { return new Nothing(); };
    r.addComponentType(std::move(t));
}
} // namespace
CHARTOON_PLUGIN("test.small-struct", "1.0", registerPlugin)
