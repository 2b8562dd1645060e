#include <chartoon/geometry.hpp>

#include <algorithm>

namespace chartoon {

Affine Affine::scalingAbout(Point anchor, double sx, double sy) {
    return translation(anchor.x, anchor.y) * scaling(sx, sy) * translation(-anchor.x, -anchor.y);
}

Affine Affine::rotation(double radians) {
    double c = std::cos(radians), s = std::sin(radians);
    return {c, s, -s, c, 0, 0};
}

Affine Affine::operator*(const Affine& o) const {
    return {a * o.a + c * o.b,       b * o.a + d * o.b,       a * o.c + c * o.d,
            b * o.c + d * o.d,       a * o.e + c * o.f + e,   b * o.e + d * o.f + f};
}

Affine Affine::inverse() const {
    double det = determinant();
    if (std::abs(det) <= 1e-12) return identity();
    double ia = d / det, ib = -b / det, ic = -c / det, id = a / det;
    return {ia, ib, ic, id, -(ia * e + ic * f), -(ib * e + id * f)};
}

void Bounds::include(Point p) {
    minX = std::min(minX, p.x);
    minY = std::min(minY, p.y);
    maxX = std::max(maxX, p.x);
    maxY = std::max(maxY, p.y);
}

void Bounds::include(const Bounds& o) {
    if (o.empty()) return;
    include(Point{o.minX, o.minY});
    include(Point{o.maxX, o.maxY});
}

Point CubicBezier::at(double t) const {
    double u = 1 - t;
    return p0 * (u * u * u) + p1 * (3 * u * u * t) + p2 * (3 * u * t * t) + p3 * (t * t * t);
}

Point CubicBezier::derivative(double t) const {
    double u = 1 - t;
    return (p1 - p0) * (3 * u * u) + (p2 - p1) * (6 * u * t) + (p3 - p2) * (3 * t * t);
}

namespace {

// Roots in (0, 1) of the derivative of one coordinate of a cubic: a quadratic.
void extremaOf(double q0, double q1, double q2, double q3, std::vector<double>& ts) {
    double a = -q0 + 3 * q1 - 3 * q2 + q3;
    double b = 2 * (q0 - 2 * q1 + q2);
    double c = q1 - q0;
    auto keep = [&](double t) {
        if (t > 0 && t < 1) ts.push_back(t);
    };
    if (std::abs(a) < 1e-12) {
        if (std::abs(b) > 1e-12) keep(-c / b);
        return;
    }
    double disc = b * b - 4 * a * c;
    if (disc < 0) return;
    double r = std::sqrt(disc);
    keep((-b + r) / (2 * a));
    keep((-b - r) / (2 * a));
}

} // namespace

Bounds CubicBezier::bounds() const {
    Bounds b;
    b.include(p0);
    b.include(p3);
    std::vector<double> ts;
    extremaOf(p0.x, p1.x, p2.x, p3.x, ts);
    extremaOf(p0.y, p1.y, p2.y, p3.y, ts);
    for (double t : ts) b.include(at(t));
    return b;
}

void CubicBezier::split(double t, CubicBezier& left, CubicBezier& right) const {
    Point a = lerp(p0, p1, t), b = lerp(p1, p2, t), c = lerp(p2, p3, t);
    Point d = lerp(a, b, t), e = lerp(b, c, t);
    Point m = lerp(d, e, t);
    left = {p0, a, d, m};
    right = {m, e, c, p3};
}

void CubicBezier::flatten(double tolerance, std::vector<Point>& out) const {
    // The control polygon's deviation from the chord bounds the curve's; a fixed count from
    // it avoids recursion and is exact enough for hit tests and bounds checks.
    double dev = std::max(distanceToSegment(p1, p0, p3), distanceToSegment(p2, p0, p3));
    int n = std::clamp(static_cast<int>(std::ceil(std::sqrt(dev / std::max(tolerance, 1e-6)))), 1, 256);
    for (int i = 1; i <= n; ++i) out.push_back(at(static_cast<double>(i) / n));
}

double distanceToSegment(Point p, Point a, Point b, double* tOut) {
    Point ab = b - a;
    double len2 = dot(ab, ab);
    double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    if (tOut) *tOut = t;
    return distance(p, a + ab * t);
}

double distanceToPolyline(Point p, std::span<const Point> pts, bool closed) {
    if (pts.empty()) return std::numeric_limits<double>::infinity();
    if (pts.size() == 1) return distance(p, pts[0]);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) best = std::min(best, distanceToSegment(p, pts[i], pts[i + 1]));
    if (closed) best = std::min(best, distanceToSegment(p, pts.back(), pts.front()));
    return best;
}

bool polygonContains(std::span<const Point> ring, Point p) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        Point a = ring[i], b = ring[j];
        if ((a.y > p.y) != (b.y > p.y)) {
            double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < x) inside = !inside;
        }
    }
    return inside;
}

Bounds boundsOf(std::span<const Point> pts) {
    Bounds b;
    for (Point p : pts) b.include(p);
    return b;
}

} // namespace chartoon
