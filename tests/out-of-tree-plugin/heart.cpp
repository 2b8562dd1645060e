// example.heart — a heart shape from two points: the top notch and the bottom tip.
#include <chartoon/plugin.hpp>
#include <chartoon/pose.hpp>

namespace {

class Heart final : public chartoon::ComponentBase<Heart> {
public:
    Heart() {
        style.filled = true;
        style.fill = {220, 40, 60, 255};
    }
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override {}
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point> p, chartoon::PosedComponent& out) const override {
        if (p.size() != 2) return;
        chartoon::Point top = p[0], tip = p[1];
        double h = tip.y - top.y, w = h * 0.6;
        chartoon::Drawable& d = out.drawables.emplace_back();
        d.fill.moveTo(tip);
        d.fill.cubicTo({tip.x - w * 0.4, tip.y - h * 0.4}, {top.x - w * 1.4, top.y + h * 0.1}, {top.x - w * 0.5, top.y - h * 0.2});
        d.fill.cubicTo({top.x - w * 0.2, top.y - h * 0.35}, {top.x, top.y - h * 0.1}, top);
        d.fill.cubicTo({top.x, top.y - h * 0.1}, {top.x + w * 0.2, top.y - h * 0.35}, {top.x + w * 0.5, top.y - h * 0.2});
        d.fill.cubicTo({top.x + w * 1.4, top.y + h * 0.1}, {tip.x + w * 0.4, tip.y - h * 0.4}, tip);
        d.fill.close();
        d.stroke = d.fill;
        d.style = style;
    }
};

void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "example.heart";
    t.version = 1;
    t.displayName = "Heart";
    t.category = "Examples";
    t.create = [] { return new Heart(); };
    r.addComponentType(std::move(t));
}

} // namespace

CHARTOON_PLUGIN("example.heart", "1.0", registerPlugin)
