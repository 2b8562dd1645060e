// Translate, scale and visibility behaviours driven by parameters.
#include "test_support.hpp"

#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

const char* params = R"(
  <parameter id="tx"/>
  <parameter id="sc" min="0" neutral="0" max="1"/>
  <parameter id="show" min="0" neutral="0" max="1" step="0.1"/>)";

const char* square = R"(
  <component type="chartoon.polygon" id="sq">
    <points>
      <point kind="frozen" x="10" y="10"/>
      <point kind="frozen" x="30" y="10"/>
      <point kind="frozen" x="30" y="30"/>
      <point kind="frozen" x="10" y="30"/>
    </points>
    <behaviours>
      <translate axis="x" param="tx" at-min="-10" at-max="40"/>
      <scale axis="x" param="sc" at-min="1" at-max="2"/>
      <scale axis="y" param="sc" at-min="1" at-max="0.5"/>
      <anchor x="10" y="10"/>
      <visible param="show" from="0" to="0.5"/>
    </behaviours>
  </component>)";

} // namespace

TEST_CASE("translation moves the whole component by the mapped offset") {
    Face face = test::faceFromText(test::faceXml(params, square));
    ParameterValues v(face.profile);
    v.set("tx", 1);
    Bounds b = pose(face, v).find("sq")->bounds();
    CHECK(b.minX == 50);
    CHECK(b.maxX == 70);
    v.set("tx", -0.5);
    CHECK(pose(face, v).find("sq")->bounds().minX == 5);
}

TEST_CASE("scaling is about the anchor and applies before translation") {
    Face face = test::faceFromText(test::faceXml(params, square));
    ParameterValues v(face.profile);
    v.set("sc", 1);
    Bounds b = pose(face, v).find("sq")->bounds();
    CHECK(b.minX == 10);
    CHECK(b.maxX == 50);
    CHECK(b.minY == 10);
    CHECK(b.maxY == 20);
    v.set("tx", 1);
    Bounds moved = pose(face, v).find("sq")->bounds();
    CHECK(moved.minX == 50);
    CHECK(moved.maxX == 90);
    // The posed points carry the behaviours too.
    CHECK(pose(face, v).find("sq")->points[2] == Point{90, 20});
}

TEST_CASE("visibility follows the parameter's quantized value") {
    Face face = test::faceFromText(test::faceXml(params, square));
    ParameterValues v(face.profile);
    CHECK(pose(face, v).find("sq")->visible);
    v.set("show", 0.5);
    CHECK(pose(face, v).find("sq")->visible);
    v.set("show", 0.54); // snaps to 0.5
    CHECK(pose(face, v).find("sq")->visible);
    v.set("show", 0.56); // snaps to 0.6
    CHECK_FALSE(pose(face, v).find("sq")->visible);
}

TEST_CASE("drawing order: background 0-9, then foreground 0-9, insertion order within a layer") {
    Face face = test::faceFromText(test::faceXml("", R"(
  <component type="chartoon.polyline" id="f2" layer="fg2"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>
  <component type="chartoon.polyline" id="b9" layer="bg9"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>
  <component type="chartoon.polyline" id="f0a" layer="fg0"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>
  <component type="chartoon.polyline" id="b0" layer="bg0"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>
  <component type="chartoon.polyline" id="f0b" layer="fg0"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>)"));
    ParameterValues v(face.profile);
    Pose p = pose(face, v);
    std::vector<std::string> ids;
    for (const auto& c : p.components) ids.push_back(c.component->id);
    CHECK(ids == std::vector<std::string>{"b0", "b9", "f0a", "f0b", "f2"});
    Pose fg = pose(face, v, false, true);
    CHECK(fg.components.size() == 3);
}
