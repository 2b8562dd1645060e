#include <chartoon/component.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>

#include <cmath>

namespace chartoon {

Bounds PosedComponent::bounds() const {
    Bounds b;
    for (const auto& d : drawables) {
        if (d.kind == Drawable::Kind::Image && d.image) {
            // The image's corners under its transform.
            double w = d.image->width(), h = d.image->height();
            for (Point corner : {Point{0, 0}, Point{w, 0}, Point{0, h}, Point{w, h}})
                b.include(d.imageToDrawing.apply(corner));
        }
        b.include(d.fill.bounds());
        b.include(d.stroke.bounds());
    }
    return b;
}

const PosedComponent* Pose::find(std::string_view id) const {
    for (const auto& c : components)
        if (c.component && c.component->id == id) return &c;
    return nullptr;
}

namespace {

double driven(const Drive& d, std::span<const double> t, double rest) {
    if (d.parameterIndex < 0) return rest;
    return mapPiecewise(t[static_cast<std::size_t>(d.parameterIndex)], d.atMin, rest, d.atMax);
}

double snapped(double displacement, double step) {
    return step > 0 ? std::round(displacement / step) * step : displacement;
}

} // namespace

Pose pose(const Face& face, const ParameterValues& values) { return pose(face, values, true, true); }

Pose pose(const Face& face, const ParameterValues& values, bool background, bool foreground) {
    if (!face.bound()) throw Error("the face must be bound (checked) before it is posed", face.sourceFile);
    if (&values.profile() != &face.profile && values.size() != face.profile.size())
        throw Error("the parameter values do not belong to this face's profile", face.sourceFile);

    const auto& comps = face.components();
    std::vector<double> normalized(face.profile.size());
    for (std::size_t i = 0; i < normalized.size(); ++i) normalized[i] = face.profile[i].normalized(values.at(i));

    // Masters first, in every component, since slaves may follow a master elsewhere.
    std::vector<std::vector<Point>> posed(comps.size());
    for (std::size_t ci = 0; ci < comps.size(); ++ci) {
        const auto& pts = comps[ci]->points;
        auto& out = posed[ci];
        out.resize(pts.size());
        for (std::size_t pi = 0; pi < pts.size(); ++pi) {
            const ControlPoint& p = pts[pi];
            out[pi] = p.rest;
            if (p.kind == PointKind::Master) {
                out[pi].x += snapped(driven(p.x, normalized, p.rest.x) - p.rest.x, p.step);
                out[pi].y += snapped(driven(p.y, normalized, p.rest.y) - p.rest.y, p.step);
            }
        }
    }
    for (std::size_t ci = 0; ci < comps.size(); ++ci) {
        const auto& pts = comps[ci]->points;
        for (std::size_t pi = 0; pi < pts.size(); ++pi) {
            const ControlPoint& p = pts[pi];
            if (p.kind != PointKind::Slave || p.masterComponent < 0) continue;
            const ControlPoint& m = comps[static_cast<std::size_t>(p.masterComponent)]->points[static_cast<std::size_t>(p.masterPoint)];
            Point moved = posed[static_cast<std::size_t>(p.masterComponent)][static_cast<std::size_t>(p.masterPoint)];
            posed[ci][pi] = p.rest + (moved - m.rest);
        }
    }

    PoseContext ctx{face, values, normalized};
    Pose result;
    result.components.reserve(comps.size());
    for (int index : face.drawingOrder()) {
        const Component& c = *comps[static_cast<std::size_t>(index)];
        if (c.layer.background() ? !background : !foreground) continue;
        PosedComponent& pc = result.components.emplace_back();
        pc.component = &c;
        pc.componentIndex = index;
        pc.layer = c.layer;
        const Behaviours& b = c.behaviours;
        if (b.visibility.parameterIndex >= 0) {
            const Parameter& par = face.profile[static_cast<std::size_t>(b.visibility.parameterIndex)];
            double v = par.quantize(values.at(static_cast<std::size_t>(b.visibility.parameterIndex)));
            pc.visible = v >= b.visibility.from && v <= b.visibility.to;
        }
        double tx = driven(b.translateX, normalized, 0), ty = driven(b.translateY, normalized, 0);
        double sx = driven(b.scaleX, normalized, 1), sy = driven(b.scaleY, normalized, 1);
        pc.transform = Affine::translation(tx, ty) * Affine::scalingAbout(b.scaleAnchor, sx, sy);

        const auto& pts = posed[static_cast<std::size_t>(index)];
        c.pose(ctx, pts, pc);
        pc.points.resize(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) pc.points[i] = pc.transform.apply(pts[i]);
        if (!pc.transform.isIdentity()) {
            for (auto& d : pc.drawables) {
                d.fill.transform(pc.transform);
                d.stroke.transform(pc.transform);
                d.imageToDrawing = pc.transform * d.imageToDrawing;
            }
        }
    }
    return result;
}

} // namespace chartoon
