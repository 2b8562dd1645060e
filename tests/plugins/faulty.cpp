// A component type that loads and checks fine but whose every call from an editor or the
// renderer throws a foreign exception: the host must turn each into a chartoon::Error that
// names the type and the plugin.
#include <chartoon/plugin.hpp>
#include <chartoon/pose.hpp>

#include <stdexcept>

namespace {
struct Faulty final : chartoon::ComponentBase<Faulty> {
    bool brokenCopy = false;
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override { throw std::runtime_error("boom in save"); }
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point>, chartoon::PosedComponent&) const override {
        throw std::logic_error("boom in pose");
    }
    bool setProperty(std::string_view key, std::string_view value) override {
        if (key == "break-copy") {
            brokenCopy = true;
            return true;
        }
        if (key == "fill") throw std::out_of_range("boom in setProperty");
        return Component::setProperty(key, value);
    }
    std::vector<chartoon::ComponentAction> actions() const override { return {{"explode", "Explode"}}; }
    bool runAction(std::string_view) override { throw 42; } // not even a std::exception

protected:
    chartoon::Component* cloneRaw() const override {
        if (brokenCopy) throw std::bad_cast();
        return new Faulty(*this);
    }
};
void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "test.faulty";
    t.displayName = "Faulty";
    t.category = "Test";
    t.create = [] { return new Faulty(); };
    r.addComponentType(std::move(t));
}
} // namespace
CHARTOON_PLUGIN("test.faulty", "1.0", registerPlugin)
