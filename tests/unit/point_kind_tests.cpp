// The four point kinds, posed at neutral and at the extremes (docs/architecture.md, "Model: points").
#include "test_support.hpp"

#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

const char* params = R"(
  <parameter id="p.x" min="-1" neutral="0" max="1"/>
  <parameter id="p.y" min="0" neutral="0.5" max="2"/>)";

const char* components = R"(
  <component type="chartoon.polyline" id="line">
    <points>
      <point id="m" kind="master" x="50" y="50">
        <x param="p.x" at-min="30" at-max="80"/>
        <y param="p.y" at-min="60" at-max="40"/>
      </point>
      <point id="s" kind="slave" master="m" x="100" y="100"/>
      <point id="z" kind="frozen" x="150" y="150"/>
      <point id="f" kind="fixed" x="160" y="10"/>
    </points>
  </component>
  <component type="chartoon.polyline" id="other">
    <points>
      <point kind="slave" master="line/m" x="0" y="0"/>
      <point kind="frozen" x="10" y="0"/>
    </points>
  </component>)";

Pose poseWith(const Face& face, double x, double y) {
    ParameterValues v(face.profile);
    v.set("p.x", x);
    v.set("p.y", y);
    return pose(face, v);
}

} // namespace

TEST_CASE("point kinds at neutral stay at rest") {
    Face face = test::faceFromText(test::faceXml(params, components));
    Pose p = poseWith(face, 0, 0.5);
    const auto& pts = p.find("line")->points;
    CHECK(pts[0] == Point{50, 50});
    CHECK(pts[1] == Point{100, 100});
    CHECK(pts[2] == Point{150, 150});
    CHECK(pts[3] == Point{160, 10});
}

TEST_CASE("a master moves within its range, slaves follow by its displacement") {
    Face face = test::faceFromText(test::faceXml(params, components));
    SECTION("at max") {
        Pose p = poseWith(face, 1, 2);
        const auto& pts = p.find("line")->points;
        CHECK(pts[0] == Point{80, 40});
        CHECK(pts[1] == Point{130, 90}); // displaced by (+30, -10)
        CHECK(pts[2] == Point{150, 150});
        CHECK(pts[3] == Point{160, 10}); // fixed: nothing drives it in a contour
        CHECK(p.find("other")->points[0] == Point{30, -10}); // a slave in another component
    }
    SECTION("at min") {
        Pose p = poseWith(face, -1, 0);
        CHECK(p.find("line")->points[0] == Point{30, 60});
        CHECK(p.find("line")->points[1] == Point{80, 110});
    }
    SECTION("halfway, piecewise") {
        Pose p = poseWith(face, -0.5, 1.25); // y: (1.25-0.5)/(2-0.5) = 0.5 of the way to 40
        CHECK(p.find("line")->points[0].x == Approx(40));
        CHECK(p.find("line")->points[0].y == Approx(45));
    }
    SECTION("never beyond the range") {
        Pose p = poseWith(face, 7, -3);
        CHECK(p.find("line")->points[0] == Point{80, 60});
    }
}

TEST_CASE("a point's granularity snaps its displacement") {
    Face face = test::faceFromText(test::faceXml(R"(<parameter id="a"/>)", R"(
  <component type="chartoon.polyline" id="l">
    <points>
      <point kind="master" x="0" y="0" step="5"><x param="a" at-min="-20" at-max="20"/></point>
      <point kind="frozen" x="100" y="0"/>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    v.set("a", 0.33); // 6.6 → 5
    CHECK(pose(face, v).find("l")->points[0].x == Approx(5));
    v.set("a", 0.4); // 8 → 10
    CHECK(pose(face, v).find("l")->points[0].x == Approx(10));
}

TEST_CASE("posing is pure: the face is unchanged and repeated poses agree") {
    Face face = test::faceFromText(test::faceXml(params, components));
    Pose a = poseWith(face, 1, 2);
    Pose b = poseWith(face, 1, 2);
    CHECK(a.find("line")->points == b.find("line")->points);
    CHECK(face.find("line")->points[0].rest == Point{50, 50});
}
