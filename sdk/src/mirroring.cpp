#include <chartoon/mirroring.hpp>

namespace chartoon {
namespace {

void reflect(Drive& d, double rest) {
    d.atMin = 2 * rest - d.atMin;
    d.atMax = 2 * rest - d.atMax;
}

void keep(Component& c, bool mirrorX, bool mirrorY, const std::function<bool(const std::string&)>& isScreen) {
    auto screen = [&](const Drive& d) { return d.active() && isScreen(d.parameter); };
    for (auto& p : c.points) {
        if (mirrorX && screen(p.x)) reflect(p.x, p.rest.x);
        if (mirrorY && screen(p.y)) reflect(p.y, p.rest.y);
    }
    Behaviours& b = c.behaviours;
    if (mirrorX && screen(b.translateX)) reflect(b.translateX, 0);
    if (mirrorY && screen(b.translateY)) reflect(b.translateY, 0);
    // The parts of a composite keep their own frame, which the flip turned round with the
    // composite's placement: their screen drives are turned back too.
    if (auto* kids = c.mutableChildren())
        for (auto& k : *kids) keep(*k, mirrorX, mirrorY, isScreen);
}

} // namespace

void keepScreenDirections(Component& c, const Affine& m, const std::function<bool(const std::string&)>& isScreen) {
    // Only maps without rotation reach here (transformRest refuses others for driven points).
    const bool mirrorX = m.a < 0, mirrorY = m.d < 0;
    if (mirrorX || mirrorY) keep(c, mirrorX, mirrorY, isScreen);
}

} // namespace chartoon
