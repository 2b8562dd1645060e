// The model's rules as the paper states them, against hand-computed numbers: granularity
// inside the range, slaves that move as their master does (behaviours and composites
// included), visibility set for good, skeletons drawn on demand, mirrored features that keep
// screen directions, and every problem of a file reported at once.
#include "test_support.hpp"

#include <chartoon/core/document.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/mirroring.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

Pose poseAt(const Face& f, std::initializer_list<std::pair<const char*, double>> set) {
    ParameterValues v(f.profile);
    for (auto [id, value] : set) v.set(id, value);
    return pose(f, v);
}

int countOf(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

} // namespace

TEST_CASE("a point's step never takes it outside its range") {
    // Range 50..58 from a rest of 50, step 5: the reachable values are 50 and 55.
    Face f = test::faceFromText(test::faceXml(R"(<parameter id="p" min="0" neutral="0" max="1"/>)", R"(
      <component type="chartoon.polyline" id="l"><points>
        <point id="m" kind="master" x="50" y="0" step="5"><x param="p" at-min="50" at-max="58"/></point>
        <point kind="frozen" x="0" y="0"/>
      </points></component>)"));
    CHECK(poseAt(f, {{"p", 1}}).find("l")->points[0].x == Approx(55));       // 8 → 5, not 10
    CHECK(poseAt(f, {{"p", 0.7}}).find("l")->points[0].x == Approx(55));     // 5.6 → 5
    CHECK(poseAt(f, {{"p", 0.2}}).find("l")->points[0].x == Approx(50));     // 1.6 → 0
    // Downwards too: rest 10 in 2..10 with step 3 reaches 7 and 4, never 1.
    Face g = test::faceFromText(test::faceXml(R"(<parameter id="p"/>)", R"(
      <component type="chartoon.polyline" id="l"><points>
        <point id="m" kind="master" x="0" y="10" step="3"><y param="p" at-min="2" at-max="10"/></point>
        <point kind="frozen" x="0" y="0"/>
      </points></component>)"));
    CHECK(poseAt(g, {{"p", -1}}).find("l")->points[0].y == Approx(4));
}

TEST_CASE("validate warns when a step does not divide its range") {
    auto file = test::outputDir() / "step.ctface";
    test::writeFile(file, test::faceXml(R"(<parameter id="p" min="0" neutral="0" max="1" step="0.3"/>)", R"(
      <component type="chartoon.polyline" id="l"><points>
        <point id="m" kind="master" x="50" y="0" step="5"><x param="p" at-min="50" at-max="58"/></point>
        <point kind="frozen" x="0" y="0"/>
      </points></component>)"));
    auto r = test::runChartoon("validate " + file.string());
    CHECK(r.status == 0); // warnings do not fail the file
    CHECK_THAT(r.err, Catch::Contains("step.ctface:2: warning: parameter 'p': its step 0.3 does not divide its range [0, 1]"));
    CHECK_THAT(r.err, Catch::Contains("warning: component 'l' point 'm' x: its step 5 does not divide its range [50, 58]"));
}

TEST_CASE("a slave follows its master's translation, and composites carry the displacement into its frame") {
    // The pupil translates with the gaze by up to 10 and its master point also moves up by
    // up to 4 with "open". A slave in the static lid, one in the pupil itself, and one inside
    // a composite scaled by 2.
    Face f = test::faceFromText(test::faceXml(R"(<parameter id="gaze"/><parameter id="open" min="0" neutral="0" max="1"/>)", R"(
      <component type="chartoon.polyline" id="pupil">
        <behaviours><translate axis="x" param="gaze" at-min="-10" at-max="10"/></behaviours>
        <points>
          <point id="m" kind="master" x="100" y="100"><y param="open" at-min="100" at-max="96"/></point>
          <point id="own" kind="slave" master="m" x="110" y="100"/>
        </points>
      </component>
      <component type="chartoon.polyline" id="lid"><points>
        <point kind="slave" master="pupil/m" x="100" y="90"/>
        <point kind="frozen" x="0" y="0"/>
      </points></component>
      <component type="chartoon.composite" id="big">
        <placement matrix="2 0 0 2 0 0"/>
        <components>
          <component type="chartoon.polyline" id="inner"><points>
            <point kind="slave" master="pupil/m" x="20" y="20"/>
            <point kind="frozen" x="0" y="0"/>
          </points></component>
        </components>
      </component>)"));
    Pose p = poseAt(f, {{"gaze", 1}, {"open", 1}});
    // The master: rest (100,100), drive to y 96, translated by 10: (110, 96); moved by (10, -4).
    CHECK(p.find("pupil")->points[0] == Point{110, 96});
    CHECK(p.find("lid")->points[0] == Point{110, 86});      // (100,90) + (10,-4)
    CHECK(p.find("pupil")->points[1] == Point{120, 96});    // (110,100) + (10,-4): the translation counted once
    // Inside the ×2 composite the slave rests at (40,40) on the canvas; it moves by (10,-4)
    // there, which is (5,-2) in the composite's frame.
    CHECK(p.find("inner")->points[0] == Point{50, 36});
    // At neutral all are at rest.
    Pose n = poseAt(f, {});
    CHECK(n.find("lid")->points[0] == Point{100, 90});
    CHECK(n.find("inner")->points[0] == Point{40, 40});
}

TEST_CASE("a slave follows a master scaled by its component's behaviour") {
    // The master's component scales ×2 about (0,0) with "grow": the master at (10,0) is drawn at
    // (20,0), so it moved by (10,0); the slave in a static component moves by the same.
    Face f = test::faceFromText(test::faceXml(R"(<parameter id="grow" min="0" neutral="0" max="1"/>)", R"(
      <component type="chartoon.polyline" id="a">
        <behaviours><scale axis="x" param="grow" at-min="1" at-max="2"/><scale axis="y" param="grow" at-min="1" at-max="2"/>
          <anchor x="0" y="0"/></behaviours>
        <points><point id="m" kind="master" x="10" y="0"><x param="grow" at-min="10" at-max="10"/></point>
          <point kind="frozen" x="0" y="0"/></points>
      </component>
      <component type="chartoon.polyline" id="b"><points>
        <point kind="slave" master="a/m" x="10" y="5"/><point kind="frozen" x="0" y="0"/>
      </points></component>)"));
    CHECK(poseAt(f, {{"grow", 1}}).find("b")->points[0] == Point{20, 5});
}

TEST_CASE("a component hidden for good is kept, saved and never drawn") {
    Face f = test::faceFromText(test::faceXml("", R"(
      <component type="chartoon.polygon" id="ghost" hidden="true"><points>
        <point kind="frozen" x="0" y="0"/><point kind="frozen" x="10" y="0"/><point kind="frozen" x="0" y="10"/>
      </points></component>
      <component type="chartoon.composite" id="group" hidden="true"><components>
        <component type="chartoon.polyline" id="inside"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="5" y="5"/></points></component>
      </components></component>)"));
    REQUIRE(f.find("ghost")->hidden);
    // Editors set it through the generic properties.
    CHECK(f.find("ghost")->property("hidden") == "true");
    Face g = f;
    REQUIRE(g.find("ghost")->setProperty("hidden", "false"));
    CHECK_FALSE(g.find("ghost")->hidden);
    CHECK_FALSE(g.find("ghost")->setProperty("hidden", "maybe"));
    Pose p = poseAt(f, {});
    CHECK_FALSE(p.find("ghost")->visible);
    CHECK_FALSE(p.find("inside")->visible); // hidden with its composite
    const std::string xml = writeXmlText(faceToXml(f, CHARTOON_SOURCE_DIR));
    CHECK(countOf(xml, "hidden=\"true\"") == 2);
    Face back = readFace(readXmlText(xml, "back.ctface"), test::plugins(), CHARTOON_SOURCE_DIR);
    CHECK(back.find("ghost")->hidden);
}

TEST_CASE("a skeleton is drawn never, always, or while a parameter is in a range, in its own style") {
    auto face = [](const std::string& drawing) {
        return test::faceFromText(test::faceXml(R"(<parameter id="show" min="0" neutral="0" max="1"/>)", R"(
          <component type="chartoon.point-skeleton" id="s" body="polyline">
            <points><point kind="fixed" x="0" y="0"/><point kind="fixed" x="10" y="0"/></points>
            <body><point kind="fixed" x="0" y="5"/><point kind="fixed" x="10" y="5"/></body>)" +
                                                drawing + R"(
          </component>)"));
    };
    CHECK(poseAt(face(""), {{"show", 1}}).find("s")->drawables.size() == 1);
    Face always = face(R"(<skeleton-drawing show="always"><style stroke="#ff0000" stroke-width="3" filled="false"/></skeleton-drawing>)");
    const Pose posed = poseAt(always, {});
    const auto& d = posed.find("s")->drawables;
    REQUIRE(d.size() == 2);
    CHECK(d[1].style.stroke == Colour{255, 0, 0});
    CHECK(d[1].style.strokeWidth == 3);
    CHECK(d[1].outline().bounds().minY == Approx(0)); // through the skeleton, not the body
    CHECK(d[1].outline().bounds().maxX == Approx(10));
    Face whileOn = face(R"(<skeleton-drawing show="while" param="show" from="0.5" to="1"/>)");
    CHECK(poseAt(whileOn, {{"show", 0}}).find("s")->drawables.size() == 1);
    CHECK(poseAt(whileOn, {{"show", 0.75}}).find("s")->drawables.size() == 2);
    // Saved and read back the same.
    const std::string xml = writeXmlText(faceToXml(whileOn, CHARTOON_SOURCE_DIR));
    CHECK_THAT(xml, Catch::Contains("<skeleton-drawing show=\"while\" param=\"show\" from=\"0.5\" to=\"1\""));
    // An unknown parameter is an error of the face.
    CHECK_THROWS_WITH(face(R"(<skeleton-drawing show="while" param="nope" from="0" to="1"/>)"),
                      Catch::Contains("component 's' refers to the unknown parameter 'nope'"));
}

TEST_CASE("a flipped feature keeps screen directions for screen parameters and mirrors anatomical ones") {
    Part eye = loadPart(std::filesystem::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eye.ctpart", test::plugins());
    REQUIRE(eye.parameters.find("gaze.x")->direction == Parameter::Direction::Screen);
    Part brow = loadPart(std::filesystem::path(CHARTOON_SOURCE_DIR) / "repertoire/features/brow-joint.ctpart", test::plugins());
    REQUIRE(brow.parameters.find("brow.inner.y")->direction == Parameter::Direction::Anatomical);

    Face blank;
    blank.width = 400;
    blank.height = 300;
    core::Document doc{blank};
    core::InsertOptions left{{100, 150}, 1, 0, "left.", "", Layer{}};
    core::InsertOptions right{{300, 150}, 1, 'h', "right.", "", Layer{}};
    core::insertPart(doc, eye, left, test::plugins());
    core::insertPart(doc, eye, right, test::plugins());
    core::insertPart(doc, brow, core::InsertOptions{{100, 100}, 1, 0, "left.", "", Layer{}}, test::plugins());
    core::insertPart(doc, brow, core::InsertOptions{{300, 100}, 1, 'h', "right.", "", Layer{}}, test::plugins());
    const Face& f = doc.face();

    auto centreX = [](const Pose& p, const char* id) {
        Bounds b = p.find(id)->bounds();
        return (b.minX + b.maxX) / 2;
    };
    Pose rest = poseAt(f, {});
    Pose lookRight = poseAt(f, {{"left.gaze.x", 1}, {"right.gaze.x", 1}});
    // Both pupils move to the right (towards +x) by the same amount.
    const double dl = centreX(lookRight, "left.pupil") - centreX(rest, "left.pupil");
    const double dr = centreX(lookRight, "right.pupil") - centreX(rest, "right.pupil");
    CHECK(dl > 1);
    CHECK(dr == Approx(dl));
    // The inner end of each brow is the end nearer the middle (x = 200): raising it raises
    // the right end of the left brow and the left end of the right brow.
    Pose inner = poseAt(f, {{"left.brow.inner.y", 1}, {"right.brow.inner.y", 1}});
    auto movedMost = [&](const char* id) {
        const auto& a = rest.find(id)->points;
        const auto& b = inner.find(id)->points;
        std::size_t best = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (std::abs(b[i].y - a[i].y) > std::abs(b[best].y - a[best].y)) best = i;
        return a[best].x;
    };
    CHECK(movedMost("left.brow") > 100);
    CHECK(movedMost("right.brow") < 300);
}

TEST_CASE("the bundled faces look right with both eyes") {
    for (const char* name : {"round", "long"}) {
        INFO(name);
        Face f = loadFace(std::filesystem::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / (std::string(name) + ".ctface"),
                          test::plugins());
        REQUIRE(f.profile.find("right.gaze.x")->direction == Parameter::Direction::Screen);
        Pose rest = poseAt(f, {});
        Pose right = poseAt(f, {{"left.gaze.x", 1}, {"right.gaze.x", 1}});
        for (const char* pupil : {"left.pupil", "right.pupil"}) {
            Bounds a = rest.find(pupil)->bounds(), b = right.find(pupil)->bounds();
            CHECK(b.minX > a.minX + 1);
        }
    }
}

TEST_CASE("a mirror declaration other than anatomical or screen is refused, and screen is saved") {
    CHECK_THROWS_WITH(test::faceFromText(test::faceXml(R"(<parameter id="p" mirror="sideways"/>)", ""), "m.ctface"),
                      Catch::Contains("m.ctface:2: <parameter> mirror must be anatomical or screen, not 'sideways'"));
    Profile p;
    Parameter q;
    q.id = "gaze";
    q.direction = Parameter::Direction::Screen;
    p.add(q);
    CHECK_THAT(writeXmlText(profileToXml(p, "")), Catch::Contains("mirror=\"screen\""));
}

TEST_CASE("validate reports every problem of a face at once") {
    auto file = test::outputDir() / "five.ctface";
    test::writeFile(file, test::faceXml(R"(
  <parameter id="bad" min="1" neutral="0" max="-1"/>
  <parameter id="ok"/>)", R"(
  <component type="chartoon.polyline" id="a"><points>
    <point id="m" kind="master" x="0" y="0"><x param="ok" at-min="-5" at-max="5"/></point>
    <point kind="sideways" x="1" y="1"/>
  </points></component>
  <component type="chartoon.polyline" id="b"><points>
    <point kind="master" x="0" y="0"><x param="ghost" at-min="-5" at-max="5"/></point>
    <point kind="slave" master="nowhere/m" x="0" y="0"/>
    <point kind="master" x="10" y="0"><x param="ok" at-min="20" at-max="30"/></point>
  </points></component>
  <component type="chartoon.polyline" id="c"><points>
    <point kind="master" x="0" y="0"><x param="bad" at-min="-5" at-max="5"/></point>
    <point kind="frozen" x="1" y="0"/>
  </points></component>)"));
    auto r = test::runChartoon("validate " + file.string());
    CHECK(r.status == 1);
    CAPTURE(r.err);
    CHECK(countOf(r.err, "five.ctface:") == 5);
    CHECK_THAT(r.err, Catch::Contains("five.ctface:3: parameter 'bad': min (1) must be below max (-1)"));
    CHECK_THAT(r.err, Catch::Contains("five.ctface:9: unknown point kind 'sideways'"));
    CHECK_THAT(r.err, Catch::Contains("five.ctface:12: component 'b' point x refers to the unknown parameter 'ghost'"));
    CHECK_THAT(r.err, Catch::Contains("five.ctface:13: component 'b' slave point: its master 'nowhere/m' names no component 'nowhere'"));
    CHECK_THAT(r.err, Catch::Contains("five.ctface:14: component 'b' point x: the range [20, 30] does not contain its rest value 10"));
    // The drive on 'bad' is not blamed again: the parameter's own problem was reported.
    CHECK(countOf(r.err, "'bad'") == 1);
}

TEST_CASE("unknown attributes and elements are warned about with their line") {
    auto file = test::outputDir() / "tipz.ctface";
    test::writeFile(file, test::faceXml("", R"(
  <component type="chartoon.polyline" id="a" tipz="5"><points>
    <point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/>
  </points><style stroke="#000000"><sparkle/></style></component>)"));
    auto r = test::runChartoon("validate " + file.string());
    CHECK(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("tipz.ctface:5: warning: unknown attribute 'tipz' on <component> is ignored"));
    CHECK_THAT(r.err, Catch::Contains("tipz.ctface:7: warning: unknown element <sparkle> in <style> is ignored"));
    // The repertoire has none.
    for (const char* f : {"faces/default.ctface", "faces/round.ctface", "faces/long.ctface", "features/eye.ctpart",
                          "features/brow-edge.ctpart", "animations/default.ctanim"}) {
        auto ok = test::runChartoon("validate " + (std::filesystem::path(CHARTOON_SOURCE_DIR) / "repertoire" / f).string());
        INFO(f << ": " << ok.err);
        CHECK(ok.status == 0);
        CHECK(ok.err.find("warning") == std::string::npos);
    }
}
