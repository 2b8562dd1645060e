// Composites: placement, nesting, behaviours and visibility of the whole, ids across the tree.
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

const char* nested = R"(
  <component type="chartoon.composite" id="outer" layer="fg2">
    <placement matrix="2 0 0 2 100 50"/>
    <behaviours><translate axis="x" param="shift" at-min="-10" at-max="10"/><visible param="show" from="0.5" to="1"/></behaviours>
    <components>
      <component type="chartoon.polygon" id="tri">
        <points>
          <point kind="frozen" x="0" y="0"/>
          <point id="m" kind="master" x="10" y="0"><y param="p" at-min="0" at-max="5"/></point>
          <point kind="frozen" x="0" y="10"/>
        </points>
      </component>
      <component type="chartoon.composite" id="inner">
        <placement matrix="1 0 0 1 5 0"/>
        <components>
          <component type="chartoon.polyline" id="line">
            <points><point kind="frozen" x="0" y="0"/><point kind="slave" master="tri/m" x="1" y="0"/></points>
          </component>
        </components>
      </component>
    </components>
  </component>)";

const char* params = R"(<parameter id="p" min="0" neutral="0" max="1"/><parameter id="shift"/><parameter id="show" min="0" neutral="1" max="1"/>)";

} // namespace

TEST_CASE("a composite's placement maps its parts, to any depth") {
    Face f = test::faceFromText(test::faceXml(params, nested));
    ParameterValues v(f.profile);
    Pose p = pose(f, v);
    REQUIRE(p.components.size() == 2); // the leaves
    const auto& tri = p.find("tri")->points;
    CHECK(tri[0] == Point{100, 50});
    CHECK(tri[1] == Point{120, 50});
    CHECK(tri[2] == Point{100, 70});
    const auto& line = p.find("line")->points;
    CHECK(line[0] == Point{110, 50}); // (0 + 5) × 2 + 100
    CHECK(p.find("line")->layer.toString() == "fg2"); // parts draw in the composite's layer
}

TEST_CASE("parts keep their parameters, slaves reach across the tree") {
    Face f = test::faceFromText(test::faceXml(params, nested));
    ParameterValues v(f.profile);
    v.set("p", 1);
    Pose p = pose(f, v);
    CHECK(p.find("tri")->points[1] == Point{120, 60});  // (10, 5) placed
    CHECK(p.find("line")->points[1] == Point{112, 60}); // (1, 5) + (5, 0), placed
}

TEST_CASE("the composite's behaviours move and hide the whole") {
    Face f = test::faceFromText(test::faceXml(params, nested));
    ParameterValues v(f.profile);
    v.set("shift", 1);
    Pose p = pose(f, v);
    CHECK(p.find("tri")->points[0] == Point{110, 50});
    CHECK(p.find("line")->points[0] == Point{120, 50});
    v.set("show", 0);
    Pose hidden = pose(f, v);
    CHECK_FALSE(hidden.find("tri")->visible);
    CHECK_FALSE(hidden.find("line")->visible);
}

TEST_CASE("move, scale and flip of a composite go into its placement, its parts stay as they were") {
    Face f = test::faceFromText(test::faceXml(params, nested));
    Component& outer = *f.find("outer");
    outer.transformRest(Affine::scalingAbout({100, 50}, -1, 1)); // flip about its corner
    f.bind();
    ParameterValues v(f.profile);
    Pose p = pose(f, v);
    CHECK(p.find("tri")->points[1] == Point{80, 50});
    CHECK(f.find("tri")->points[1].rest == Point{10, 0}); // still editable in its own frame
}

TEST_CASE("a composite round-trips with its tree and placement") {
    std::string xml = test::faceXml(params, nested);
    Face a = test::faceFromText(xml);
    std::string saved = writeXmlText(faceToXml(a, CHARTOON_SOURCE_DIR));
    Face b = test::faceFromText(saved);
    CHECK(writeXmlText(faceToXml(b, CHARTOON_SOURCE_DIR)) == saved);
    CHECK_THAT(saved, Catch::Contains(R"(<placement matrix="2 0 0 2 100 50"/>)"));
    REQUIRE(b.find("line"));
    Face copy = b; // deep: the copy's parts are its own
    copy.find("line")->points[0].rest = {9, 9};
    CHECK(b.find("line")->points[0].rest == Point{0, 0});
}

TEST_CASE("ids are unique across the whole tree, an animated composite may not be in the background") {
    std::string dup = test::faceXml(params, std::string(nested) + R"(
  <component type="chartoon.polyline" id="line"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="0"/></points></component>)");
    CHECK_THROWS_WITH(test::faceFromText(dup, "d.ctface"), Catch::Contains("duplicate component id 'line'"));
    std::string bg = test::faceXml(params, R"(
  <component type="chartoon.composite" id="c" layer="bg1"><components>
    <component type="chartoon.polyline" id="l"><points><point kind="master" x="0" y="0"><x param="p" at-min="0" at-max="3"/></point><point kind="frozen" x="1" y="0"/></points></component>
  </components></component>)");
    CHECK_THROWS_WITH(test::faceFromText(bg, "b.ctface"), Catch::Contains("component 'c' is animated but sits in background layer bg1"));
    CHECK_THROWS_WITH(test::faceFromText(test::faceXml("", R"(<component type="chartoon.composite" id="e"/>)"), "e.ctface"),
                      Catch::Contains("composite 'e' holds no components"));
}
