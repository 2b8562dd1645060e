// A working third-party component type: a five-pointed star from a centre and a tip point.
#include <chartoon/plugin.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/xml.hpp>

#include <cmath>

namespace {
struct Star final : chartoon::ComponentBase<Star> {
    Star() { style.filled = true; }
    void load(const chartoon::XmlElement&, const chartoon::LoadContext&, int) override {}
    void save(chartoon::XmlElement&, const chartoon::SaveContext&) const override {}
    void pose(const chartoon::PoseContext&, std::span<const chartoon::Point> pts, chartoon::PosedComponent& out) const override {
        if (pts.size() != 2) return;
        chartoon::Point c = pts[0], u = pts[1] - pts[0];
        double r = chartoon::length(u), a0 = std::atan2(u.y, u.x);
        chartoon::Drawable& d = out.drawables.emplace_back();
        for (int i = 0; i < 10; ++i) {
            double a = a0 + i * std::acos(-1.0) / 5, rr = i % 2 ? r * 0.4 : r;
            chartoon::Point p{c.x + rr * std::cos(a), c.y + rr * std::sin(a)};
            if (i == 0) d.fill.moveTo(p); else d.fill.lineTo(p);
        }
        d.fill.close();
        d.stroke = d.fill;
        d.style = style;
    }
};
void registerPlugin(chartoon::Registry& r) {
    chartoon::ComponentType t;
    t.id = "test.star";
    t.displayName = "Star";
    t.category = "Test";
    t.create = [] { return new Star(); };
    r.addComponentType(std::move(t));
}
} // namespace
CHARTOON_PLUGIN("test.star", "2.0", registerPlugin)
