// Lip-sync: mouth shapes into mouth motion through the repertoire's visemes, each blending
// into the next and none lost, worked out by hand; and merged into an animation.
#include "test_support.hpp"

#include <chartoon/core/lipsync.hpp>
#include <chartoon/core/viseme_map.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/error.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
using namespace chartoon::core;
namespace fs = std::filesystem;
using Knots = std::vector<Knot>;

namespace {

const fs::path visemeDir = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/expressions/mouths/visemes";

Profile mouth(const std::string& prefix = "") {
    Profile p;
    p.add({prefix + "mouth.open", "", "", 0, 0, 1, 0});
    p.add({prefix + "mouth.smile", "", "", -1, 0, 1, 0});
    p.add({prefix + "mouth.wide", "", "", -1, 0, 1, 0});
    p.add({prefix + "mouth.upper", "", "", 0, 0, 1, 0});
    return p;
}

Knots knots(const Animation& a, const std::string& id) {
    const Channel* c = a.find(id);
    REQUIRE(c);
    return c->knots;
}

} // namespace

TEST_CASE("lipsync: each shape blends into the next across their boundary, a brief one is held for half its time") {
    const VisemeSet v = loadVisemes(visemeDir);
    // Rest until 0.2 s, D (open 0.85) to 0.5, a brief A (closed) of 20 ms, C (open 0.42) to 1 s.
    const std::vector<Label> cues{{0.2, 0.5, "D"}, {0.5, 0.52, "A"}, {0.52, 1.0, "C"}};
    const Animation a = lipsync(cues, v, mouth(), {});
    // Blends of 0.1 s, at most a quarter of the shapes beside them: 0.05 s either side of 0.2
    // (rest lasts 0.2, D 0.3), 5 ms either side of 0.5 and of 0.52 (A lasts 20 ms).
    // After the last shape, back to rest over 0.1 s: C lasts 0.48, the rest 0.1, so 25 ms either
    // side of 1 s.
    CHECK(knots(a, "mouth.open") == Knots{{0, 0}, {0.15, 0}, {0.25, 0.85}, {0.495, 0.85}, {0.505, 0}, {0.515, 0}, {0.525, 0.42}, {0.975, 0.42}, {1.025, 0}, {1.1, 0}});
    // The smile is no shape's: the visemes leave it to other expressions.
    CHECK_FALSE(a.find("mouth.smile"));
    // mouth.wide: rest 0, D 0.1, A −0.15, C 0.2.
    CHECK(knots(a, "mouth.wide") == Knots{{0, 0}, {0.15, 0}, {0.25, 0.1}, {0.495, 0.1}, {0.505, -0.15}, {0.515, -0.15}, {0.525, 0.2}, {0.975, 0.2}, {1.025, 0}, {1.1, 0}});
    // At half intensity each shape goes half as far from the neutral.
    LipsyncOptions half;
    half.intensity = 0.5;
    CHECK(lipsync(cues, v, mouth(), half).find("mouth.open")->valueAt(0.3, 0) == Approx(0.425));
    // With no blend, steps at the boundaries.
    LipsyncOptions none;
    none.blend = 0;
    CHECK(knots(lipsync(cues, v, mouth(), none), "mouth.open") == Knots{{0, 0}, {0.2, 0}, {0.2, 0.85}, {0.5, 0.85}, {0.5, 0}, {0.52, 0}, {0.52, 0.42}, {1, 0.42}, {1, 0}, {1.1, 0}});
}

TEST_CASE("lipsync: point labels last until the next, overlaps end at the next start, a repeated shape is one, an unknown one rests") {
    const VisemeSet v = loadVisemes(visemeDir);
    LipsyncOptions o;
    o.blend = 0;
    Diagnostics w;
    // D at 0 (a point: until 0.4), D again from 0.4 (one shape), C from 0.6 overlapping "Q" at 0.5.
    const std::vector<Label> cues{{0, 0, "D"}, {0.4, 0.6, "D"}, {0.5, 0.8, "Q"}, {0.6, 1, "C"}};
    const Animation a = lipsync(cues, v, mouth(), o, &w);
    CHECK(knots(a, "mouth.open") == Knots{{0, 0.85}, {0.5, 0.85}, {0.5, 0}, {0.6, 0}, {0.6, 0.42}, {1, 0.42}, {1, 0}, {1.1, 0}});
    REQUIRE(w.warnings().size() == 1);
    CHECK_THAT(w.warnings()[0].what(), Catch::Contains("'Q' at 0.5 s is no mouth shape (A–H, X): the mouth rests there"));
}

TEST_CASE("lipsync: every mouth the shapes fit, or one by its prefix; what cannot be done is said") {
    const VisemeSet v = loadVisemes(visemeDir);
    Profile two = mouth("left.");
    const Profile right = mouth("right.");
    for (const auto& p : right.parameters()) two.add(p);
    const std::vector<Label> cues{{0, 1, "D"}};
    CHECK(lipsync(cues, v, two, {}).channels.size() == 6);
    LipsyncOptions o;
    o.prefix = "right.";
    const Animation one = lipsync(cues, v, two, o);
    CHECK(one.channels.size() == 3);
    CHECK(one.find("right.mouth.open"));
    o.prefix = "middle.";
    CHECK_THROWS_WITH(lipsync(cues, v, two, o), Catch::Contains("do not fit the face under the prefix 'middle.' (they fit 'left.', 'right.')"));
    Profile eyes;
    eyes.add({"eye.open", "", "", 0, 1, 1, 0});
    CHECK_THROWS_WITH(lipsync(cues, v, eyes, {}), Catch::Contains("fit no part of the face"));
    // A face with a mouth that only opens: the rest is said, the opening done.
    Profile opens;
    opens.add({"mouth.open", "", "", 0, 0, 1, 0});
    Diagnostics w;
    CHECK(lipsync(cues, v, opens, {}, &w).channels.size() == 1);
    CHECK(w.warnings().size() == 2); // no mouth.wide, no mouth.upper
    // A folder lacking shapes names each one missing.
    const fs::path partial = test::outputDir() / "visemes-partial";
    fs::create_directories(partial);
    fs::copy_file(visemeDir / "A.ctexpr", partial / "A.ctexpr", fs::copy_options::overwrite_existing);
    try {
        (void)loadVisemes(partial);
        FAIL("accepted");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("no mouth shape B (B.ctexpr)"));
        CHECK_THAT(e.what(), Catch::Contains("no mouth shape X (X.ctexpr)"));
    }
}

TEST_CASE("lipsync: merged into an animation, the mouth follows the speech while it lasts and the rest is kept") {
    Animation base;
    base.channel("mouth.open").knots = {{0, 0.3}, {10, 0.3}};
    base.channel("mouth.smile").knots = {{0, 0}, {1, 0.8}};
    base.channel("brow.y").knots = {{0.5, 1}};
    const std::vector<Label> cues{{1, 2, "D"}};
    // The speech spans 0.9 (the blend before D) to 2.1 (the rest after it). Within, the
    // lip-sync's knots: D's rise at 0.95–1.05, its fall back to rest at 1.975–2.025.
    const auto [from, to] = speechSpan(cues, 0.1);
    CHECK(from == Approx(0.9));
    CHECK(to == Approx(2.1));
    const Animation lip = lipsync(cues, loadVisemes(visemeDir), mouth(), {});
    const Animation m = mergeChannels(base, lip, from, to);
    CHECK(m.find("mouth.open")->knots == Knots{{0, 0.3}, {0.9, 0.3}, {0.95, 0}, {1.05, 0.85}, {1.975, 0.85}, {2.025, 0}, {2.1, 0.3}, {10, 0.3}});
    CHECK(m.find("mouth.smile")->knots == base.find("mouth.smile")->knots);
    CHECK(m.find("brow.y")->knots == base.find("brow.y")->knots);
    CHECK(m.find("mouth.wide")->knots == lip.find("mouth.wide")->knots); // none of its own: the lip-sync's
    CHECK(speechSpan({{0, 1, "X"}}, 0.1).first > speechSpan({{0, 1, "X"}}, 0.1).second);
}

TEST_CASE("lipsync: the Animation Editor's lip-sync from a label track is one undoable step; phonemes are read as shapes, words refused") {
    AnimationDocument doc;
    Animation base;
    base.channel("mouth.smile").knots = {{0, 0.5}};
    doc.replace(base, "start");
    // CMU phonemes: HH (C) 0.2–0.3, AA (D) 0.3–0.5.
    doc.replaceLabels({{"phonemes", {{0.2, 0.3, "HH"}, {0.3, 0.5, "AA1"}}}, {"words", {{0.2, 0.5, "ha"}}}}, "labels");
    const std::string before = doc.undoDescription();
    const auto changed = lipsyncTrack(doc, mouth(), loadVisemes(visemeDir), 0);
    CHECK(changed == std::vector<std::string>{"mouth.open", "mouth.wide", "mouth.upper"});
    CHECK(doc.undoDescription() == "Lip-sync from 'phonemes'");
    CHECK(doc.animation().find("mouth.open")->valueAt(0.25, 0) == Approx(0.42)); // C
    CHECK(doc.animation().find("mouth.open")->valueAt(0.4, 0) == Approx(0.85));  // D
    CHECK(doc.animation().find("mouth.smile")->knots == Knots{{0, 0.5}});
    doc.undo();
    CHECK(doc.undoDescription() == before);
    CHECK_FALSE(doc.animation().find("mouth.open"));
    CHECK_THROWS_WITH(lipsyncTrack(doc, mouth(), loadVisemes(visemeDir), 1), Catch::Contains("names no mouth shape or phoneme"));
    CHECK_THROWS_WITH(lipsyncTrack(doc, mouth(), loadVisemes(visemeDir), 5), Catch::Contains("no label track"));
}

TEST_CASE("lipsync: a map says how the nine shapes drive a mouth of its own, a jaw and a smile") {
    Profile jawed;
    jawed.add({"jaw", "", "", 0, 0, 1, 0});
    jawed.add({"smile", "", "", -1, 0, 1, 0});
    Diagnostics w;
    const mapping::MapFile map = mapping::readMapText(R"(<?xml version="1.0"?>
<chartoon-map format="1" name="Jaw mouth">
  <parameter id="jaw" expr="0.2 * viseme.B + 0.4 * viseme.C + 0.9 * viseme.D"/>
  <parameter id="smile" expr="0.3 * viseme.B - 0.6 * viseme.F"/>
  <parameter id="tongue" expr="viseme.H"/>
  <parameter id="smile.left" expr="AU12_r"/>
</chartoon-map>
)", "jaw.ctmap");
    const VisemeSet v = visemesFromMap(map, jawed, &w);
    // The parameter the face lacks, and the entry reading no shape, are left out and said.
    REQUIRE(w.warnings().size() == 2);
    // Each shape's pose is the map with its channel at 1: F's smile −0.6, D's jaw 0.9, X nothing.
    CHECK(v.shapes.at("F").targets == std::vector<ExpressionTarget>{{"jaw", 0}, {"smile", -0.6}});
    CHECK(v.shapes.at("D").targets == std::vector<ExpressionTarget>{{"jaw", 0.9}, {"smile", 0}});
    CHECK(v.shapes.at("X").targets == std::vector<ExpressionTarget>{{"jaw", 0}, {"smile", 0}});

    // D from 0.2 to 0.5 s, F to 1 s: blends of 0.1 s, at most a quarter of the shapes beside
    // them (0.05 either side of 0.2 and 0.5; F lasts 0.5, the rest after it 0.1: 25 ms either
    // side of 1 s). The jaw drops for D and closes for F; the smile pulls in for F.
    const Animation a = lipsync({{0.2, 0.5, "D"}, {0.5, 1.0, "F"}}, v, jawed, {});
    CHECK(knots(a, "jaw") == Knots{{0, 0}, {0.15, 0}, {0.25, 0.9}, {0.45, 0.9}, {0.55, 0}, {1.1, 0}});
    CHECK(knots(a, "smile") == Knots{{0, 0}, {0.45, 0}, {0.55, -0.6}, {0.975, -0.6}, {1.025, 0}, {1.1, 0}});

    // A constant entry moves nothing: said; a map of nothing but constants is refused.
    const mapping::MapFile constant = mapping::readMapText(R"(<?xml version="1.0"?>
<chartoon-map format="1" name="Still">
  <parameter id="jaw" expr="0.5"/>
  <parameter id="smile" expr="0.3 * viseme.B"/>
</chartoon-map>
)", "still.ctmap");
    Diagnostics said;
    visemesFromMap(constant, jawed, &said);
    REQUIRE(said.warnings().size() == 1);
    CHECK_THAT(said.warnings()[0].what(), Catch::Contains("still.ctmap") && Catch::Contains("the same in every mouth shape") && Catch::Contains("jaw"));
    mapping::MapFile onlyConstant = constant;
    onlyConstant.entries.pop_back();
    CHECK_THROWS_WITH(visemesFromMap(onlyConstant, jawed), Catch::Contains("every mouth shape gives the face the same pose (jaw)"));

    // A map that drives none of the face's parameters from the shapes is refused, named.
    Profile other;
    other.add({"brow", "", "", -1, 0, 1, 0});
    try {
        visemesFromMap(map, other);
        FAIL("a map driving nothing was accepted");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("jaw.ctmap") && Catch::Contains("none of the map's 4 entries fits") && Catch::Contains("viseme.A … viseme.X"));
    }
}

TEST_CASE("lipsync: a map's parameters are the face's own ids, not a feature's found under a prefix") {
    // "open" in the map is the face's "open", not also its eye's "eye.open".
    Profile p;
    p.add({"open", "", "", 0, 0, 1, 0});
    p.add({"eye.open", "", "", 0, 1, 1, 0});
    const VisemeSet v = visemesFromMap(mapping::readMapText(R"(<?xml version="1.0"?>
<chartoon-map format="1" name="Open">
  <parameter id="open" expr="0.9 * viseme.D"/>
</chartoon-map>
)", "open.ctmap"), p);
    const Animation a = lipsync({{0.2, 0.5, "D"}}, v, p, {});
    REQUIRE(a.channels.size() == 1);
    CHECK(a.channels[0].parameter == "open");
}

TEST_CASE("lipsync: the shipped visemes maps are the repertoire's shapes, so a map and a lip-sync show the same mouth") {
    const VisemeSet shapes = loadVisemes(visemeDir);
    for (const char* face : {"default", "round"}) {
        INFO(face);
        const fs::path faceFile = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / (std::string(face) + ".ctface");
        const Profile profile = loadFace(faceFile, test::plugins()).profile;
        const VisemeSet mapped = visemesFromMap(mapping::loadMap(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/maps" / ("visemes-" + std::string(face) + ".ctmap")), profile);
        for (const auto& n : visemeNames()) {
            INFO(n);
            std::map<std::string, double> expected, got;
            for (const auto& t : shapes.shapes.at(n).targets) expected[t.parameter] = t.value;
            for (const auto& t : mapped.shapes.at(n).targets) got[t.parameter] = t.value;
            REQUIRE(got.size() == expected.size());
            for (const auto& [p, x] : expected) CHECK(got[p] == Approx(x).margin(1e-12));
        }
    }
}
