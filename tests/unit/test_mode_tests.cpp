// Test Mode: dragging a control point gives back the parameter values that put it there.
#include "test_support.hpp"

#include <chartoon/core/test_mode.hpp>
#include <chartoon/face_io.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
using namespace chartoon::core;

namespace {

const Face& defaultFace() {
    static Face f = loadFace(std::filesystem::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    return f;
}

} // namespace

TEST_CASE("the inverse of the piecewise mapping") {
    CHECK(inverseMap(115, 80, 100, 130) == Approx(0.5));
    CHECK(inverseMap(90, 80, 100, 130) == Approx(-0.5));
    CHECK(inverseMap(200, 80, 100, 130) == 1);  // clamped
    CHECK(inverseMap(0, 80, 100, 130) == -1);
    CHECK(inverseMap(85, 110, 100, 70) == Approx(0.5)); // a range running downwards
    CHECK(inverseMap(100, 100, 100, 100) == 0);
}

TEST_CASE("dragging a control point sets its parameter, within the range") {
    const Face& f = defaultFace();
    ParameterValues v(f.profile);
    // The left brow's inner end: rest y 196, at max 180.
    auto r = dragControlPoint(f, v, "brow.left", 2, {174, 193});
    CHECK(r.changed == std::vector<std::string>{"brow.left.inner"});
    CHECK(r.values.get("brow.left.inner") == Approx(0.1875)); // (193 - 196) / (180 - 196)
    CHECK(r.pose.find("brow.left")->points[2].y == Approx(193));
    auto far = dragControlPoint(f, v, "brow.left", 2, {174, 100});
    CHECK(far.values.get("brow.left.inner") == 1);
    CHECK(far.pose.find("brow.left")->points[2].y == Approx(180)); // no further than its range
}

TEST_CASE("the drag goes through the component's current behaviours") {
    const Face& f = defaultFace();
    ParameterValues v(f.profile);
    v.set("brow.left.y", 1); // the brow is translated up by 20
    auto r = dragControlPoint(f, v, "brow.left", 2, {174, 170}); // 190 in the brow's own frame
    CHECK(r.values.get("brow.left.inner") == Approx(0.375));
    CHECK(r.values.get("brow.left.y") == 1); // untouched
}

TEST_CASE("dragging a slave drags its master") {
    const Face& f = defaultFace();
    ParameterValues v(f.profile);
    // A lower-lip slave (rest 377) is dragged down by 22: its master (rest 380, 380…424) goes to 402.
    auto r = dragControlPoint(f, v, "mouth", 5, {225, 399});
    CHECK(r.values.get("mouth.open") == Approx(0.5));
    CHECK(r.pose.find("mouth")->points[6].y == Approx(402));
}

TEST_CASE("granularity snaps the value, one parameter driving x and y takes the nearest point of its path") {
    Face f = test::faceFromText(test::faceXml(R"(<parameter id="p" step="0.25"/><parameter id="q"/>)", R"(
  <component type="chartoon.polyline" id="l">
    <points>
      <point kind="master" x="0" y="0"><x param="p" at-min="-10" at-max="10"/></point>
      <point kind="master" x="50" y="50"><x param="q" at-min="40" at-max="60"/><y param="q" at-min="50" at-max="60"/></point>
    </points>
  </component>)"));
    ParameterValues v(f.profile);
    CHECK(dragControlPoint(f, v, "l", 0, {3.3, 7}).values.get("p") == Approx(0.25));
    CHECK(dragControlPoint(f, v, "l", 0, {-4, 0}).values.get("p") == Approx(-0.5));
    // Target (60, 50): nearest on the segment to (60, 60) is t = 0.5; on the one to (40, 50) it is the rest.
    CHECK(dragControlPoint(f, v, "l", 1, {60, 50}).values.get("q") == Approx(0.5));
    CHECK_THROWS_WITH(dragControlPoint(f, v, "l", 7, {0, 0}), Catch::Contains("no point 7"));
    CHECK_THROWS_WITH(dragControlPoint(defaultFace(), ParameterValues(defaultFace().profile), "head", 0, {0, 0}),
                      Catch::Contains("not moved by any parameter"));
}
