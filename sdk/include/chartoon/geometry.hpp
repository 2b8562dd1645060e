// Plane geometry in drawing coordinates (x to the right, y downwards, as in SVG and Cairo):
// points, affine transforms, bounds, cubic Béziers and hit tests.
#pragma once

#include <chartoon/export.hpp>

#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace chartoon {

struct Point {
    double x = 0, y = 0;

    friend Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
    friend Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
    friend Point operator*(Point a, double s) { return {a.x * s, a.y * s}; }
    friend Point operator*(double s, Point a) { return {a.x * s, a.y * s}; }
    friend Point operator/(Point a, double s) { return {a.x / s, a.y / s}; }
    Point& operator+=(Point b) { x += b.x; y += b.y; return *this; }
    friend bool operator==(Point a, Point b) = default;
};

inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double length(Point a) { return std::hypot(a.x, a.y); }
inline double distance(Point a, Point b) { return length(a - b); }
inline Point lerp(Point a, Point b, double t) { return a + (b - a) * t; }

// x' = a·x + c·y + e, y' = b·x + d·y + f (the layout of Cairo and SVG's matrix()).
struct CHARTOON_API Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

    static Affine identity() { return {}; }
    static Affine translation(double dx, double dy) { return {1, 0, 0, 1, dx, dy}; }
    static Affine scaling(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
    static Affine scalingAbout(Point anchor, double sx, double sy);
    static Affine rotation(double radians);

    Point apply(Point p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    Point applyToVector(Point v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
    // (this * o).apply(p) == this->apply(o.apply(p))
    Affine operator*(const Affine& o) const;
    double determinant() const { return a * d - b * c; }
    bool invertible() const { return std::abs(determinant()) > 1e-12; }
    Affine inverse() const;
    bool isIdentity() const { return a == 1 && b == 0 && c == 0 && d == 1 && e == 0 && f == 0; }
    friend bool operator==(const Affine&, const Affine&) = default;
};

struct CHARTOON_API Bounds {
    double minX = std::numeric_limits<double>::infinity();
    double minY = std::numeric_limits<double>::infinity();
    double maxX = -std::numeric_limits<double>::infinity();
    double maxY = -std::numeric_limits<double>::infinity();

    bool empty() const { return minX > maxX || minY > maxY; }
    void include(Point p);
    void include(const Bounds& o);
    double width() const { return empty() ? 0 : maxX - minX; }
    double height() const { return empty() ? 0 : maxY - minY; }
    bool contains(Point p) const { return p.x >= minX && p.x <= maxX && p.y >= minY && p.y <= maxY; }
    Bounds inflated(double by) const { return {minX - by, minY - by, maxX + by, maxY + by}; }
};

struct CHARTOON_API CubicBezier {
    Point p0, p1, p2, p3;

    Point at(double t) const;
    Point derivative(double t) const;
    // Tight bounds: end points and the curve's extrema.
    Bounds bounds() const;
    void split(double t, CubicBezier& left, CubicBezier& right) const;
    // Appends points along the curve (excluding p0) until the chord is within tolerance.
    void flatten(double tolerance, std::vector<Point>& out) const;
};

// Distance from p to the segment ab, and the clamped parameter of the closest point.
CHARTOON_API double distanceToSegment(Point p, Point a, Point b, double* tOut = nullptr);
CHARTOON_API double distanceToPolyline(Point p, std::span<const Point> pts, bool closed);
// Even-odd rule, which is what the renderers fill with.
CHARTOON_API bool polygonContains(std::span<const Point> ring, Point p);
CHARTOON_API Bounds boundsOf(std::span<const Point> pts);

} // namespace chartoon
