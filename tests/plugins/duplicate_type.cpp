// A plugin that claims a type id another plugin already has.
#include <chartoon/plugin.hpp>

namespace {
struct Impostor final : chartoon::ComponentBase<Impostor> {
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override {}
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point>, chartoon::PosedComponent&) const override {}
};
void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "chartoon.polygon";
    t.create = [] { return new Impostor(); };
    r.addComponentType(std::move(t));
}
} // namespace
CHARTOON_PLUGIN("test.duplicate-type", "1", registerPlugin)
