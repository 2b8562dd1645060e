// A plugin linked into the test program rather than loaded (CHARTOON_STATIC_PLUGINS, as the
// browser build links the first-party ones): one component type that draws nothing.
#include <chartoon/plugin.hpp>
#include <chartoon/xml.hpp>

namespace {
struct Dot final : chartoon::ComponentBase<Dot> {
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override {}
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point>, chartoon::PosedComponent&) const override {}
};
void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "test.builtin-dot";
    t.displayName = "Dot";
    t.create = [] { return new Dot(); };
    r.addComponentType(std::move(t));
}
} // namespace
CHARTOON_PLUGIN("test.builtin", "1.0", registerPlugin)
