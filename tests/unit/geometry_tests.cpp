// Geometry against hand-computed numbers.
#include <chartoon/geometry.hpp>
#include <chartoon/path.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

TEST_CASE("affine transforms compose right to left and invert") {
    Affine t = Affine::translation(10, 20);
    Affine s = Affine::scaling(2, 3);
    Point p = (t * s).apply({1, 1}); // scale first, then translate
    CHECK(p.x == 12);
    CHECK(p.y == 23);
    Point q = (s * t).apply({1, 1}); // translate first
    CHECK(q.x == 22);
    CHECK(q.y == 63);
    Affine inv = (t * s).inverse();
    Point back = inv.apply(p);
    CHECK(back.x == Approx(1));
    CHECK(back.y == Approx(1));
}

TEST_CASE("scaling about an anchor keeps the anchor") {
    Affine m = Affine::scalingAbout({100, 50}, 2, 0.5);
    CHECK(m.apply({100, 50}) == Point{100, 50});
    Point p = m.apply({110, 60});
    CHECK(p.x == 120);
    CHECK(p.y == 55);
}

TEST_CASE("rotation by a quarter turn") {
    Point p = Affine::rotation(std::acos(-1.0) / 2).apply({1, 0});
    CHECK(p.x == Approx(0).margin(1e-12));
    CHECK(p.y == Approx(1));
}

TEST_CASE("cubic Bezier evaluation, split and tight bounds") {
    CubicBezier c{{0, 0}, {0, 10}, {10, 10}, {10, 0}};
    Point mid = c.at(0.5); // (0 + 3*0 + 3*10 + 10)/8, (0 + 30 + 30 + 0)/8
    CHECK(mid.x == Approx(5));
    CHECK(mid.y == Approx(7.5));
    Bounds b = c.bounds(); // the top is the midpoint, not the control points' 10
    CHECK(b.minX == 0);
    CHECK(b.maxX == 10);
    CHECK(b.minY == 0);
    CHECK(b.maxY == Approx(7.5));
    CubicBezier l, r;
    c.split(0.5, l, r);
    CHECK(l.p3 == r.p0);
    CHECK(l.p3.x == Approx(5));
    CHECK(l.at(0.5).x == Approx(c.at(0.25).x));
}

TEST_CASE("distance to a segment clamps to its ends") {
    double t = -1;
    CHECK(distanceToSegment({5, 3}, {0, 0}, {10, 0}, &t) == Approx(3));
    CHECK(t == Approx(0.5));
    CHECK(distanceToSegment({-3, 4}, {0, 0}, {10, 0}, &t) == Approx(5));
    CHECK(t == 0);
    CHECK(distanceToSegment({13, 4}, {0, 0}, {10, 0}, &t) == Approx(5));
    CHECK(t == 1);
}

TEST_CASE("polygon containment, even-odd") {
    std::vector<Point> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    CHECK(polygonContains(square, {5, 5}));
    CHECK_FALSE(polygonContains(square, {15, 5}));
    CHECK_FALSE(polygonContains(square, {-1, 5}));
    // A ring with a hole: the hole is outside under even-odd.
    Path p;
    for (auto ring : {std::vector<Point>{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, std::vector<Point>{{3, 3}, {7, 3}, {7, 7}, {3, 7}}}) {
        p.moveTo(ring[0]);
        for (std::size_t i = 1; i < ring.size(); ++i) p.lineTo(ring[i]);
        p.close();
    }
    CHECK(p.fillContains({1, 1}));
    CHECK_FALSE(p.fillContains({5, 5}));
}

TEST_CASE("path hit tests and bounds") {
    Path p;
    p.moveTo({0, 0});
    p.cubicTo({0, 10}, {10, 10}, {10, 0});
    Bounds b = p.bounds();
    CHECK(b.maxY == Approx(7.5));
    CHECK(p.strokeContains({5, 7.5}, 0.3));      // within the default flattening tolerance
    CHECK(p.strokeContains({5, 8.4}, 1.0, 0.01)); // finer flattening, finer answer
    CHECK_FALSE(p.strokeContains({5, 9.0}, 1.0));
    CHECK(p.fillContains({5, 3})); // implicitly closed
    CHECK_FALSE(p.fillContains({5, 8}));
}

TEST_CASE("path transform and SVG data") {
    Path p;
    p.moveTo({1, 2});
    p.lineTo({3.5, 4});
    p.cubicTo({1, 1}, {2, 2}, {0.1, 0});
    p.close();
    CHECK(p.toSvg() == "M 1 2 L 3.5 4 C 1 1 2 2 0.1 0 Z");
    Path q = p.transformed(Affine::translation(1, 0));
    CHECK(q.toSvg() == "M 2 2 L 4.5 4 C 2 1 3 2 1.1 0 Z");
}

TEST_CASE("bounds of points") {
    std::vector<Point> pts{{3, -1}, {-2, 4}, {0, 0}};
    Bounds b = boundsOf(pts);
    CHECK(b.minX == -2);
    CHECK(b.maxX == 3);
    CHECK(b.minY == -1);
    CHECK(b.maxY == 4);
    CHECK(b.width() == 5);
    CHECK(Bounds{}.empty());
}
