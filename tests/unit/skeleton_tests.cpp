// Point and edge skeletons posed against hand-computed numbers (docs/architecture.md, "Model: skeletons").
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

// Edge skeleton A(0,0) fixed, B(10,0) driven: "len" stretches it along x (5…20), "turn"
// swings B to (0,10).
std::string edgeFace(const std::string& body, const std::string& extraSkeleton = "") {
    return test::faceXml(R"(<parameter id="len"/><parameter id="turn" min="0" neutral="0" max="1"/>)",
                         R"(
  <component type="chartoon.edge-skeleton" id="e" body="polyline">
    <points>
      <point id="a" kind="fixed" x="0" y="0"/>
      <point id="b" kind="master" x="10" y="0"><x param="len" at-min="5" at-max="20"/><y param="turn" at-min="0" at-max="10"/></point>)" +
                             extraSkeleton + R"(
    </points>
    <body>)" + body + R"(</body>
  </component>)");
}

const PosedPointSet& bodyOf(const Pose& p, const char* id) { return p.find(id)->pointSets.at(0); }

Pose poseAt(const Face& f, std::initializer_list<std::pair<const char*, double>> set) {
    ParameterValues v(f.profile);
    for (auto [id, value] : set) v.set(id, value);
    return pose(f, v);
}

} // namespace

TEST_CASE("edge skeleton: binding is ratio along the edge and offset in its frame") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="5" y="2"/><point kind="fixed" x="8" y="-1"/>)"));
    Pose rest = poseAt(f, {});
    const auto& b = bodyOf(rest, "e").bindings;
    REQUIRE(b.size() == 2);
    CHECK(b[0].kind == PointBinding::Kind::Edge);
    CHECK(b[0].target == 0);
    CHECK(b[0].r == Approx(0.5));
    CHECK(b[0].a == Approx(0));
    CHECK(b[0].b == Approx(2)); // the normal is the tangent turned towards +y
    CHECK(b[1].r == Approx(0.8));
    CHECK(b[1].b == Approx(-1));
    CHECK(bodyOf(rest, "e").points[0] == Point{5, 2});
}

TEST_CASE("edge skeleton: an edge that grows and shrinks carries its points along, keeping their distance") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="5" y="2"/><point kind="fixed" x="8" y="-1"/>)"));
    auto grown = bodyOf(poseAt(f, {{"len", 1}}), "e").points; // B = (20, 0)
    CHECK(grown[0].x == Approx(10));
    CHECK(grown[0].y == Approx(2));
    CHECK(grown[1].x == Approx(16));
    CHECK(grown[1].y == Approx(-1));
    auto shrunk = bodyOf(poseAt(f, {{"len", -1}}), "e").points; // B = (5, 0)
    CHECK(shrunk[0].x == Approx(2.5));
    CHECK(shrunk[0].y == Approx(2));
}

TEST_CASE("edge skeleton: a turning edge turns its frame") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="5" y="2"/><point kind="fixed" x="8" y="-1"/>)"));
    // len 0 keeps x 10; turn 1 moves B to (10, 10): the edge runs diagonally, length 10√2.
    auto p = bodyOf(poseAt(f, {{"turn", 1}}), "e").points;
    const double s = std::sqrt(0.5);
    // P' = (5, 5); t' = (s, s); n' = (-s, s); point 0: P' + 2 n'
    CHECK(p[0].x == Approx(5 - 2 * s));
    CHECK(p[0].y == Approx(5 + 2 * s));
}

TEST_CASE("edge skeleton: a point off the end of an edge binds to the clamped end") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="-3" y="4"/><point kind="fixed" x="1" y="1"/>)"));
    Pose rest = poseAt(f, {});
    const auto& b = bodyOf(rest, "e").bindings;
    CHECK(b[0].r == 0); // projection -0.03 clamped
    CHECK(b[0].a == Approx(-3));
    CHECK(b[0].b == Approx(4));
    // A stays, so stretching the edge leaves it where it is.
    CHECK(bodyOf(poseAt(f, {{"len", 1}}), "e").points[0] == Point{-3, 4});
    // Turning the edge turns the offset about A: t' = (s, s), n' = (-s, s) for B = (10, 10).
    auto turned = bodyOf(poseAt(f, {{"turn", 1}}), "e").points[0];
    const double s = std::sqrt(0.5);
    CHECK(turned.x == Approx(-3 * s - 4 * s));
    CHECK(turned.y == Approx(-3 * s + 4 * s));
}

TEST_CASE("edge skeleton: a point equidistant from two edges binds to the first") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="5" y="5"/><point kind="fixed" x="10" y="5.5"/>)",
                                         R"(<point id="c" kind="fixed" x="10" y="10"/>)"));
    Pose rest = poseAt(f, {});
    const auto& b = bodyOf(rest, "e").bindings;
    CHECK(b[0].target == 0); // 5 from AB and 5 from BC
    CHECK(b[0].r == Approx(0.5));
    CHECK(b[0].b == Approx(5));
    CHECK(b[1].target == 1); // on BC
    CHECK(b[1].r == Approx(0.55));
}

TEST_CASE("point skeleton: a body point keeps its offset from its skeleton point, a fixed one is a joint") {
    Face f = test::faceFromText(test::faceXml(R"(<parameter id="p"/>)", R"(
  <component type="chartoon.point-skeleton" id="s">
    <points>
      <point id="joint" kind="fixed" x="0" y="0"/>
      <point id="tip" kind="master" x="10" y="0"><y param="p" at-min="10" at-max="-10"/></point>
    </points>
    <body>
      <point kind="fixed" x="-1" y="1"/>
      <point kind="fixed" x="11" y="1"/>
      <point kind="frozen" x="5" y="3"/>
    </body>
  </component>)"));
    Pose up = poseAt(f, {{"p", 1}});
    const auto& body = bodyOf(up, "s");
    CHECK(body.bindings[0].kind == PointBinding::Kind::Point);
    CHECK(body.bindings[0].target == 0);
    CHECK(body.bindings[1].target == 1);
    CHECK(body.bindings[1].offset == Point{1, 1});
    CHECK(body.bindings[2].kind == PointBinding::Kind::None);
    CHECK(body.points[0] == Point{-1, 1});  // bound to the joint: stays
    CHECK(body.points[1] == Point{11, -9}); // follows the tip by its offset
    CHECK(body.points[2] == Point{5, 3});   // frozen
    // The drawn body is the posed body.
    CHECK(up.find("s")->drawables[0].fill.points()[1] == Point{11, -9});
}

TEST_CASE("the binding is stored and survives edits of the rest pose until re-bound") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="5" y="2"/><point kind="fixed" x="9" y="2"/>)"));
    std::string saved = writeXmlText(faceToXml(f, CHARTOON_SOURCE_DIR));
    CHECK_THAT(saved, Catch::Contains(R"(<bind edge="0" r="0.5" a="0" b="2"/>)"));
    // A stored binding is used as it is, even when it is not what binding now would give.
    std::string edited = saved;
    edited.replace(edited.find(R"(b="2")"), 5, R"(b="7")");
    Face g = test::faceFromText(edited);
    CHECK(bodyOf(poseAt(g, {}), "e").points[0].y == Approx(7));
    g.find("e")->runAction("rebind");
    g.bind();
    CHECK(bodyOf(poseAt(g, {}), "e").points[0].y == Approx(2));
}

TEST_CASE("a moved, scaled or flipped skeleton keeps its rest pose exactly") {
    Face f = test::faceFromText(edgeFace(R"(<point kind="fixed" x="5" y="2"/><point kind="fixed" x="-3" y="4"/>)"));
    Component& c = *f.find("e");
    c.transformRest(Affine::translation(100, 50) * Affine::scaling(-2, 3));
    f.bind();
    auto p = bodyOf(poseAt(f, {}), "e").points;
    CHECK(p[0].x == Approx(100 - 10));
    CHECK(p[0].y == Approx(50 + 6));
    CHECK(p[1].x == Approx(100 + 6));
    CHECK(p[1].y == Approx(50 + 12));
}

TEST_CASE("skeleton rules are checked") {
    auto bad = [](const std::string& components) {
        try {
            test::faceFromText(test::faceXml(R"(<parameter id="p"/>)", components), "s.ctface");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    CHECK_THAT(bad(R"(<component type="chartoon.point-skeleton" id="s"><points><point kind="frozen" x="0" y="0"/></points>
        <body><point kind="fixed" x="0" y="0"/><point kind="fixed" x="1" y="0"/><point kind="fixed" x="1" y="1"/></body></component>)"),
               Catch::Contains("s.ctface:4: component 's': skeleton point is frozen"));
    CHECK_THAT(bad(R"(<component type="chartoon.point-skeleton" id="s"><points><point kind="fixed" x="0" y="0"/></points>
        <body><point kind="slave" master="x" x="0" y="0"/><point kind="fixed" x="1" y="0"/><point kind="fixed" x="1" y="1"/></body></component>)"),
               Catch::Contains("body point is slave; a body holds fixed and frozen points"));
    CHECK_THAT(bad(R"(<component type="chartoon.edge-skeleton" id="s"><points><point kind="fixed" x="0" y="0"/><point kind="fixed" x="9" y="0"/></points>
        <body><point kind="fixed" x="0" y="0"/><point kind="fixed" x="1" y="0"/><point kind="fixed" x="1" y="1"/></body>
        <binding><bind edge="0" r="0" a="0" b="0"/></binding></component>)"),
               Catch::Contains("the binding has 1 entries for 3 body points; re-bind the skeleton"));
    CHECK_THAT(bad(R"(<component type="chartoon.edge-skeleton" id="s"><points><point kind="fixed" x="0" y="0"/><point kind="fixed" x="9" y="0"/></points>
        <body><point kind="fixed" x="0" y="0"/><point kind="fixed" x="1" y="0"/></body>
        <binding><bind edge="4" r="0" a="0" b="0"/><bind edge="0" r="1.5" a="0" b="0"/></binding></component>)"),
               Catch::Contains("r must be between 0 and 1"));
}
