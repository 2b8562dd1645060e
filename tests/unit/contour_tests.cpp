// Contour paths: spline runs, invisible segments, index ranges.
#include <chartoon/contour.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

TEST_CASE("index ranges parse, merge and print") {
    auto r = IndexRanges::parse("5,0-2,3");
    REQUIRE(r);
    CHECK(r->toString() == "0-3,5");
    CHECK(r->contains(3));
    CHECK_FALSE(r->contains(4));
    CHECK(r->maxIndex() == 5);
    r->remove(1);
    CHECK(r->toString() == "0,2-3,5");
    CHECK_FALSE(IndexRanges::parse("3-1"));
    CHECK_FALSE(IndexRanges::parse("a"));
    CHECK_FALSE(IndexRanges::parse("1,"));
    CHECK_FALSE(IndexRanges::parse("-1"));
    CHECK(IndexRanges::parse("")->empty());
}

TEST_CASE("a straight polyline is lines through its points") {
    std::vector<Point> pts{{0, 0}, {10, 0}, {10, 10}};
    auto c = buildContour(pts, false, {}, {});
    CHECK(c.fill.toSvg() == "M 0 0 L 10 0 L 10 10");
    CHECK(c.strokeIsFill);
    CHECK(c.outline() == c.fill);
}

TEST_CASE("a polygon closes") {
    std::vector<Point> pts{{0, 0}, {10, 0}, {10, 10}};
    auto c = buildContour(pts, true, {}, {});
    CHECK(c.fill.toSvg() == "M 0 0 L 10 0 L 10 10 L 0 0 Z");
}

TEST_CASE("a smooth run is a Catmull-Rom spline through the points") {
    // Points 0..3 on a zig-zag; segment 1 (from P1 to P2) is smooth, the others straight.
    std::vector<Point> pts{{0, 0}, {10, 0}, {20, 10}, {30, 10}};
    auto c = buildContour(pts, false, *IndexRanges::parse("1"), {});
    // At P1 only the segment after is smooth: tangent (P2 - P1)/2 = (5, 5).
    // At P2 only the segment before is smooth: tangent (P2 - P1)/2 = (5, 5).
    // Control points: P1 + (5,5)/3, P2 - (5,5)/3.
    const auto& pp = c.fill.points();
    REQUIRE(c.fill.ops().size() == 4);
    CHECK(c.fill.ops()[2] == Path::Op::Cubic);
    CHECK(pp[2].x == Approx(10 + 5.0 / 3));
    CHECK(pp[2].y == Approx(5.0 / 3));
    CHECK(pp[3].x == Approx(20 - 5.0 / 3));
    CHECK(pp[3].y == Approx(10 - 5.0 / 3));
    CHECK(pp[4] == Point{20, 10});
}

TEST_CASE("inside a run the tangent uses both neighbours, so the curve passes smoothly") {
    std::vector<Point> pts{{0, 0}, {10, 10}, {20, 0}};
    auto c = buildContour(pts, false, *IndexRanges::parse("0-1"), {});
    // Tangent at P1 = (P2 - P0)/2 = (10, 0): horizontal at the top of the arch.
    const auto& pp = c.fill.points();
    // M P0, C c1 c2 P1, C c3 c4 P2
    Point c2 = pp[2], c3 = pp[4];
    CHECK(c2.y == Approx(10));
    CHECK(c3.y == Approx(10));
    CHECK(c2.x == Approx(10 - 10.0 / 3));
    CHECK(c3.x == Approx(10 + 10.0 / 3));
    // The curve passes through every point of the run.
    CHECK(pp[3] == Point{10, 10});
}

TEST_CASE("a fully smooth polygon wraps round its closing segment") {
    std::vector<Point> pts{{0, -10}, {10, 0}, {0, 10}, {-10, 0}};
    auto c = buildContour(pts, true, *IndexRanges::parse("0-3"), {});
    int cubics = 0;
    for (auto op : c.fill.ops()) cubics += op == Path::Op::Cubic;
    CHECK(cubics == 4);
    // Tangent at P0 = (P1 - P3)/2 = (10, 0).
    CHECK(c.fill.points()[1].x == Approx(10.0 / 3));
    CHECK(c.fill.points()[1].y == Approx(-10));
}

TEST_CASE("invisible segments are filled but not stroked") {
    std::vector<Point> pts{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    auto c = buildContour(pts, true, {}, *IndexRanges::parse("1"));
    CHECK(c.fill.toSvg() == "M 0 0 L 10 0 L 10 10 L 0 10 L 0 0 Z");
    // The stroke starts after the hidden segment so it is one connected run.
    CHECK(c.stroke.toSvg() == "M 10 10 L 0 10 L 0 0 L 10 0");
    auto open = buildContour(pts, false, {}, *IndexRanges::parse("1"));
    CHECK(open.stroke.toSvg() == "M 0 0 L 10 0 M 10 10 L 0 10");
}
