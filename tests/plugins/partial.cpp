// A plugin that registers one type and then fails: none of it may stay registered.
#include <chartoon/plugin.hpp>

#include <stdexcept>

namespace {
struct Nothing final : chartoon::ComponentBase<Nothing> {
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override {}
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point>, chartoon::PosedComponent&) const override {}
};
void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "test.half-registered";
    t.create = [] { return new Nothing(); };
    r.addComponentType(std::move(t));
    throw 42; // not even a std::exception
}
} // namespace
CHARTOON_PLUGIN("test.partial", "1", registerPlugin)
