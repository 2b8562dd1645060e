#include "skeleton_binding.hpp"

#include <limits>

namespace chartoon::components {

int edgeCount(std::size_t points, bool closed) {
    if (points < 2) return 0;
    return static_cast<int>(closed ? points : points - 1);
}

EdgeFrame edgeFrame(Point a, Point b) {
    Point d = b - a;
    double len = length(d);
    Point t = len > 0 ? d / len : Point{1, 0};
    return {t, Point{-t.y, t.x}};
}

std::vector<PointBinding> bindBody(SkeletonKind kind, std::span<const Point> skel, bool skelClosed,
                                   std::span<const ControlPoint> body) {
    std::vector<PointBinding> out(body.size());
    const std::size_t n = skel.size();
    for (std::size_t i = 0; i < body.size(); ++i) {
        if (body[i].kind != PointKind::Fixed || n == 0) continue;
        const Point q = body[i].rest;
        PointBinding& b = out[i];
        if (kind == SkeletonKind::Point || n == 1) {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t s = 0; s < n; ++s) {
                double d = distance(q, skel[s]);
                if (d < best) {
                    best = d;
                    b.target = static_cast<int>(s);
                }
            }
            b.kind = PointBinding::Kind::Point;
            b.offset = q - skel[static_cast<std::size_t>(b.target)];
            continue;
        }
        double best = std::numeric_limits<double>::infinity();
        const int edges = edgeCount(n, skelClosed);
        for (int e = 0; e < edges; ++e) {
            double t = 0;
            double d = distanceToSegment(q, skel[static_cast<std::size_t>(e)], skel[(static_cast<std::size_t>(e) + 1) % n], &t);
            if (d < best) {
                best = d;
                b.target = e;
                b.r = t;
            }
        }
        Point a = skel[static_cast<std::size_t>(b.target)], c = skel[(static_cast<std::size_t>(b.target) + 1) % n];
        EdgeFrame f = edgeFrame(a, c);
        Point v = q - lerp(a, c, b.r);
        b.kind = PointBinding::Kind::Edge;
        b.a = dot(v, f.tangent);
        b.b = dot(v, f.normal);
    }
    return out;
}

std::vector<Point> poseBody(std::span<const Point> skel, bool, std::span<const ControlPoint> body,
                            std::span<const PointBinding> binding) {
    std::vector<Point> out(body.size());
    const std::size_t n = skel.size();
    for (std::size_t i = 0; i < body.size(); ++i) {
        out[i] = body[i].rest;
        if (i >= binding.size()) continue;
        const PointBinding& b = binding[i];
        if (b.target < 0 || static_cast<std::size_t>(b.target) >= n) continue;
        const auto t = static_cast<std::size_t>(b.target);
        if (b.kind == PointBinding::Kind::Point) {
            out[i] = skel[t] + b.offset;
        } else if (b.kind == PointBinding::Kind::Edge) {
            Point a = skel[t], c = skel[(t + 1) % n];
            EdgeFrame f = edgeFrame(a, c);
            out[i] = lerp(a, c, b.r) + f.tangent * b.a + f.normal * b.b;
        }
    }
    return out;
}

} // namespace chartoon::components
