#include <chartoon/core/test_mode.hpp>
#include <chartoon/error.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon::core {

double inverseMap(double wanted, double atMin, double rest, double atMax) {
    double best = 0, bestError = std::abs(wanted - rest);
    auto consider = [&](double t) {
        double e = std::abs(mapPiecewise(t, atMin, rest, atMax) - wanted);
        if (e < bestError - 1e-12) {
            best = t;
            bestError = e;
        }
    };
    if (atMax != rest) consider(std::clamp((wanted - rest) / (atMax - rest), 0.0, 1.0));
    if (atMin != rest) consider(-std::clamp((wanted - rest) / (atMin - rest), 0.0, 1.0));
    return best;
}

namespace {

// The t whose point on the two-segment path (rest → at-min corner for t < 0, rest → at-max
// corner for t > 0) is nearest to the target: one parameter driving both coordinates.
double inverseMap2D(Point target, Point rest, Point atMin, Point atMax) {
    double best = 0, bestError = distance(target, rest);
    for (auto [end, sign] : {std::pair{atMax, 1.0}, std::pair{atMin, -1.0}}) {
        Point d = end - rest;
        double len2 = dot(d, d);
        if (len2 == 0) continue;
        double t = std::clamp(dot(target - rest, d) / len2, 0.0, 1.0);
        double e = distance(target, rest + d * t);
        if (e < bestError - 1e-12) {
            best = sign * t;
            bestError = e;
        }
    }
    return best;
}

} // namespace

TestModeResult dragControlPoint(const Face& face, const ParameterValues& current, const std::string& componentId,
                                std::size_t pointIndex, Point target) {
    const int node = face.nodeIndex(componentId);
    if (node < 0) throw Error("the face has no component '" + componentId + "'");
    const Component* c = face.nodes()[static_cast<std::size_t>(node)].component;
    if (pointIndex >= c->points.size()) throw Error("component '" + componentId + "' has no point " + std::to_string(pointIndex));

    // Into the component's own frame, through the transforms it is posed with now.
    Pose now = pose(face, current);
    Affine toDrawing;
    for (const auto& pc : now.components)
        if (pc.node == node) toDrawing = pc.transform;
    Point local = toDrawing.invertible() ? toDrawing.inverse().apply(target) : target;

    const ControlPoint* p = &c->points[pointIndex];
    if (p->kind == PointKind::Slave) {
        // A slave moves by its master's displacement: drag the master by as much.
        const Component* mc = face.nodes()[static_cast<std::size_t>(p->masterNode)].component;
        const ControlPoint* m = &mc->points[static_cast<std::size_t>(p->masterPoint)];
        local = m->rest + (local - p->rest);
        p = m;
    }
    if (p->kind != PointKind::Master || !p->driven())
        throw Error("point " + std::to_string(pointIndex) + " of '" + componentId + "' is not moved by any parameter");

    TestModeResult r{current, {}, {}};
    auto set = [&](int index, double t) {
        const Parameter& par = face.profile[static_cast<std::size_t>(index)];
        r.values.setAt(static_cast<std::size_t>(index), par.fromNormalized(t));
        r.changed.push_back(par.id);
    };
    if (p->x.active() && p->y.active() && p->x.parameterIndex == p->y.parameterIndex) {
        set(p->x.parameterIndex, inverseMap2D(local, p->rest, {p->x.atMin, p->y.atMin}, {p->x.atMax, p->y.atMax}));
    } else {
        if (p->x.active()) set(p->x.parameterIndex, inverseMap(local.x, p->x.atMin, p->rest.x, p->x.atMax));
        if (p->y.active()) set(p->y.parameterIndex, inverseMap(local.y, p->y.atMin, p->rest.y, p->y.atMax));
    }
    r.pose = pose(face, r.values);
    return r;
}

} // namespace chartoon::core
