// Mapping a source onto a face (.ctmap): the file, the per-frame arithmetic against numbers
// worked out by hand, combination with a hand-made animation, and the shipped maps on the
// real tracker and lip-sync files they are for.
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/mapping/apply_map.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/mapping/mapper.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/player/value_source.hpp>
#include <chartoon/player/video_probe.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace chartoon;
using namespace chartoon::mapping;
namespace fs = std::filesystem;
using Catch::Contains;

namespace {

const fs::path realdata = CHARTOON_REALDATA_DIR;
const fs::path maps = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/maps";

// p: −1…0…1; q: 0…1…1 (an eye: open at rest); r: 0…0…2.
Profile testProfile() {
    Profile p;
    p.add(Parameter{"p", "", "", -1, 0, 1});
    p.add(Parameter{"q", "", "", 0, 1, 1});
    p.add(Parameter{"r", "", "", 0, 0, 2});
    return p;
}

std::string mapText(const std::string& body, const std::string& rootAttributes = "") {
    return "<?xml version=\"1.0\"?>\n<chartoon-map format=\"1\"" + rootAttributes + ">\n" + body + "</chartoon-map>\n";
}

MapFile mapOf(const std::string& body, const std::string& rootAttributes = "", Diagnostics* warnings = nullptr) {
    return readMapText(mapText(body, rootAttributes), "test.ctmap", warnings);
}

// Maps one frame of values for channels a, b, c.
ParameterValues mapOnce(Mapper& m, const Profile& profile, std::initializer_list<double> abc) {
    std::copy(abc.begin(), abc.end(), m.inputs().begin());
    ParameterValues v(profile);
    m.map(v);
    return v;
}

std::string errorOf(const std::string& text) {
    try {
        (void)readMapText(text, "bad.ctmap");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("mapping: rests and combine modes are read as written") {
    CHECK(parseRest("0.25") == Rest{Rest::Kind::Constant, 0.25, 0});
    CHECK(parseRest("mean:30") == Rest{Rest::Kind::MeanOfFirst, 0, 30});
    CHECK(parseRest("frame:0") == Rest{Rest::Kind::Frame, 0, 0});
    std::string why;
    CHECK_FALSE(parseRest("mean:0", &why));
    CHECK_THAT(why, Contains("at least 1"));
    CHECK_FALSE(parseRest("frame:1.5"));
    CHECK_FALSE(parseRest("median:3"));
    CHECK_FALSE(parseRest("inf"));
    CHECK(combineValues(Combine::Replace, 0.3, 0.8, 0) == 0.8);
    // add: the animation's deviation from neutral on top: 0.3 + (0.8 − 0.5) = 0.6
    CHECK(combineValues(Combine::Add, 0.3, 0.8, 0.5) == Approx(0.6));
    // multiply: the captured deviation scaled: 0.5 + (0.9 − 0.5) × 0.5 = 0.7
    CHECK(combineValues(Combine::Multiply, 0.9, 0.5, 0.5) == Approx(0.7));
}

TEST_CASE("mapping: a map survives a save and a read unchanged") {
    MapFile m = mapOf("  <define name=\"s\" expr=\"avg(a, b)\"/>\n"
                      "  <parameter id=\"p\" expr=\"max(s, c)\" gain=\"1.5\" offset=\"0.1\" dead-zone=\"0.05\" rest=\"mean:4\" combine=\"add\"/>\n"
                      "  <parameter id=\"q\" expr=\"a\"/>\n",
                      " name=\"round trip\" face=\"../faces/default.ctface\" rest=\"frame:2\" combine=\"multiply\"");
    const fs::path file = test::outputDir() / "mapping" / "round-trip.ctmap";
    fs::create_directories(file.parent_path());
    saveMap(m, file);
    Diagnostics warnings;
    MapFile back = loadMap(file, &warnings);
    CHECK(warnings.warnings().empty());
    CHECK(back.name == "round trip");
    CHECK(back.face == m.face);
    CHECK(back.rest == m.rest);
    CHECK(back.combine == Combine::Multiply);
    CHECK(back.defines == m.defines);
    CHECK(back.entries == m.entries);
    CHECK(back.facePath() == file.parent_path() / "../faces/default.ctface");
    CHECK(writeMapText(back) == writeMapText(m));
}

TEST_CASE("mapping: every kind of broken map is refused at its line") {
    CHECK_THAT(errorOf("<chartoon-animation format=\"1\"/>"), Contains("bad.ctmap:1:"));
    CHECK_THAT(errorOf("<chartoon-map format=\"2\"><parameter id=\"p\" expr=\"a\"/></chartoon-map>"), Contains("format"));
    CHECK_THAT(errorOf("<chartoon-map format=\"1\"/>"), Contains("no <parameter> entries"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a +\"/>\n")), Contains("bad.ctmap:3: p: 'a +'"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"max(a,\"/>\n")), Contains("bad.ctmap:3:"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"2 * mean(a, b)\"/>\n")), Contains("bad.ctmap:3: p: '2 * mean(a, b)': 'mean' is not a function of map expressions"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"  \"/>\n")), Contains("bad.ctmap:3: p: the expression is empty"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\"/>\n")), Contains("bad.ctmap:3:"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\"/>\n  <parameter id=\"p\" expr=\"b\"/>\n")),
               Contains("bad.ctmap:4: a second entry for parameter 'p'"));
    CHECK_THAT(errorOf(mapText("  <define name=\"s\" expr=\"a\"/>\n  <define name=\"s\" expr=\"b\"/>\n  <parameter id=\"p\" expr=\"s\"/>\n")),
               Contains("bad.ctmap:4: a second define named 's'"));
    CHECK_THAT(errorOf(mapText("  <define name=\"2x\" expr=\"a\"/>\n  <parameter id=\"p\" expr=\"a\"/>\n")), Contains("bad.ctmap:3: define name '2x'"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\" gain=\"lots\"/>\n")), Contains("bad.ctmap:3:"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\" gain=\"inf\"/>\n")), Contains("bad.ctmap:3: <parameter> attribute 'gain' must be a number"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\" dead-zone=\"-0.1\"/>\n")), Contains("bad.ctmap:3: dead-zone -0.1 is below 0"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\" rest=\"mean:0\"/>\n")), Contains("bad.ctmap:3: rest 'mean:0'"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\" combine=\"mix\"/>\n")), Contains("bad.ctmap:3: combine 'mix' is not replace, add or multiply"));
    CHECK_THAT(errorOf(mapText("  <parameter id=\"p\" expr=\"a\"/>\n", " rest=\"soon\"")), Contains("bad.ctmap:2: rest 'soon'"));
    CHECK_THAT(errorOf("<chartoon-map format=\"1\"><parameter id=\"p\" expr=\"a\"></chartoon-map>"), Contains("bad.ctmap:1:"));
    // Several mistakes are reported together.
    const std::string two = errorOf(mapText("  <parameter id=\"p\" expr=\"a +\"/>\n  <parameter id=\"q\" expr=\"b\" gain=\"x\"/>\n"));
    CHECK_THAT(two, Contains("bad.ctmap:3:"));
    CHECK_THAT(two, Contains("bad.ctmap:4:"));
    // A misspelt attribute reads, with a warning at its line.
    Diagnostics warnings;
    (void)readMapText(mapText("  <parameter id=\"p\" expr=\"a\" gian=\"2\"/>\n"), "typo.ctmap", &warnings);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].what(), Contains("typo.ctmap:3:"));
    CHECK_THAT(warnings.warnings()[0].what(), Contains("gian"));
}

TEST_CASE("mapping: value = neutral + offset + gain × deadZone(expression − rest), clamped") {
    const Profile profile = testProfile();
    MapFile m = mapOf("  <parameter id=\"p\" expr=\"a\" gain=\"2\"/>\n"
                      "  <parameter id=\"q\" expr=\"b\" gain=\"-1\"/>\n"
                      "  <parameter id=\"r\" expr=\"a + c\" offset=\"0.25\" dead-zone=\"0.1\"/>\n");
    Mapper mapper(m, {"a", "b", "c"}, profile);
    auto v = mapOnce(mapper, profile, {0.3, 0.4, 0.2});
    CHECK(v.get("p") == Approx(0.6));  // 0 + 2 × 0.3
    CHECK(v.get("q") == Approx(0.6));  // 1 − 0.4
    CHECK(v.get("r") == Approx(0.65)); // 0 + 0.25 + (0.5 − 0.1)
    v = mapOnce(mapper, profile, {0.05, 2, 0.03});
    CHECK(v.get("p") == Approx(0.1));
    CHECK(v.get("q") == 0);    // 1 − 2 = −1, clamped to the eye's 0
    CHECK(v.get("r") == 0.25); // 0.08 is inside the dead zone
    v = mapOnce(mapper, profile, {-4, -1, 1.5});
    CHECK(v.get("p") == -1);  // −8 clamped
    CHECK(v.get("q") == 1);   // 2 clamped to 1
    CHECK(v.get("r") == Approx(0)); // 0.25 + (−2.5 + 0.1) = −2.15, clamped to 0
}

TEST_CASE("mapping: action-unit intensities are brought to the scale the map says it expects") {
    // r (0…0…2) = AU12_r × 0.4: an intensity of 5 reaches the top of r's range.
    const Profile profile = testProfile();
    const std::string entry = "  <parameter id=\"r\" expr=\"AU12_r * 0.4\"/>\n";
    auto take = [](std::initializer_list<double> values) {
        ImportedData d;
        MovieScript m;
        m.fps = 30;
        m.columns = {"AU12_r"};
        for (double v : values) m.rows.push_back({v});
        d.frames = std::move(m);
        return d;
    };
    auto r = [&](const ImportedData& mapped, std::size_t frame) { return mapped.frames->rows.at(frame).at(0); };
    const ImportedData scaled = take({0, 0.5, 1}), own = take({0, 2.5, 5});
    // A map that says 0–5 gets a 0–1 take multiplied by 5, with a warning; OpenFace's own as it is.
    {
        const MapFile m = mapOf(entry, " au-scale=\"5\"");
        CHECK(m.auScale == 5);
        Diagnostics w;
        const ImportedData mapped = applyMap(m, scaled, profile, nullptr, &w);
        CHECK(r(mapped, 1) == Approx(1.0)); // 0.5 × 5 × 0.4
        CHECK(r(mapped, 2) == Approx(2.0));
        REQUIRE(w.warnings().size() == 1);
        CHECK_THAT(w.warnings()[0].what(), Contains("never exceed 1, where OpenFace's run 0 to 5: they look scaled to 0–1; the map expects 0 to 5 (au-scale), so they are multiplied by 5"));
        Diagnostics none;
        CHECK(r(applyMap(m, own, profile, nullptr, &none), 1) == Approx(1.0));
        CHECK(none.warnings().empty());
        // --au-scale says what the take is, whatever it looks like: 5 keeps a take that looks 0–1.
        CHECK(r(applyMap(m, scaled, profile, nullptr, nullptr, 5), 1) == Approx(0.2));
    }
    // A map that does not say: the take is read as it is, and the warning says what to do.
    {
        const MapFile m = mapOf(entry);
        Diagnostics w;
        CHECK(r(applyMap(m, scaled, profile, nullptr, &w), 1) == Approx(0.2));
        REQUIRE(w.warnings().size() == 1);
        CHECK_THAT(w.warnings()[0].what(), Contains("the map does not say which it expects (au-scale=\"5\" on its root)"));
        CHECK(r(applyMap(m, scaled, profile, nullptr, nullptr, 1), 1) == Approx(1.0)); // --au-scale 1: ×5 to OpenFace's 5
    }
    // A map for 0–1 given OpenFace's own 0–5: multiplied by 0.2.
    {
        const MapFile m = mapOf("  <parameter id=\"r\" expr=\"AU12_r * 2\"/>\n", " au-scale=\"1\"");
        Diagnostics w;
        CHECK(r(applyMap(m, own, profile, nullptr, &w), 1) == Approx(1.0)); // 2.5 × 0.2 × 2
        REQUIRE(w.warnings().size() == 1);
        CHECK_THAT(w.warnings()[0].what(), Contains("reach 5, beyond the 0 to 1 the map expects (au-scale): taken for OpenFace's 0 to 5 and multiplied by 0.2"));
    }
    // A map's au-scale survives a save and a read; a bad one is refused at its line.
    CHECK(readMapText(writeMapText(mapOf(entry, " au-scale=\"5\"")), "again.ctmap").auScale == 5);
    CHECK_THAT(errorOf(mapText(entry, " au-scale=\"0\"")), Contains("bad.ctmap:2: au-scale is the largest action-unit intensity the map expects"));
}

TEST_CASE("mapping: defines, max, min, avg, abs and clamp") {
    const Profile profile = testProfile();
    MapFile m = mapOf("  <define name=\"s\" expr=\"avg(a, b)\"/>\n"
                      "  <define name=\"t.wide\" expr=\"s * 2\"/>\n"
                      "  <parameter id=\"p\" expr=\"max(s, c) - min(a, b, c)\"/>\n"
                      "  <parameter id=\"q\" expr=\"clamp(abs(t.wide - 1), 0.25, 0.5)\" gain=\"-1\"/>\n"
                      "  <parameter id=\"r\" expr=\"a &gt; 0.1 ? 2 : 0\"/>\n");
    Mapper mapper(m, {"a", "b", "c"}, profile);
    auto v = mapOnce(mapper, profile, {0.2, 0.4, 0.1});
    CHECK(v.get("p") == Approx(0.2));  // max(0.3, 0.1) − 0.1
    CHECK(v.get("q") == Approx(0.6));  // |0.6 − 1| = 0.4 → 1 − 0.4
    CHECK(v.get("r") == 2);
    v = mapOnce(mapper, profile, {0, 0, 0});
    CHECK(v.get("q") == Approx(0.5));  // |0 − 1| = 1, clamped to 0.5 → 1 − 0.5
    CHECK(v.get("r") == 0);
}

TEST_CASE("mapping: rests are calibrated on the first frames, or on a chosen one") {
    const Profile profile = testProfile();
    MapFile m = mapOf("  <parameter id=\"p\" expr=\"a\" rest=\"mean:3\"/>\n"
                      "  <parameter id=\"q\" expr=\"a\" rest=\"frame:1\" gain=\"-1\"/>\n"
                      "  <parameter id=\"r\" expr=\"a\" rest=\"0.05\"/>\n");
    Mapper mapper(m, {"a", "b", "c"}, profile);
    CHECK_FALSE(mapper.calibrated());
    for (double a : {0.1, 0.2, 0.3}) {
        mapper.inputs()[0] = a;
        mapper.observe();
    }
    CHECK(mapper.calibrated());
    const auto rests = mapper.rests();
    CHECK(rests[0] == Approx(0.2)); // (0.1 + 0.2 + 0.3) / 3
    CHECK(rests[1] == Approx(0.2)); // frame 1
    CHECK(rests[2] == 0.05);
    mapper.inputs()[0] = 0.9; // ignored: calibration is over
    mapper.observe();
    auto v = mapOnce(mapper, profile, {0.5, 0, 0});
    CHECK(v.get("p") == Approx(0.3));
    CHECK(v.get("q") == Approx(0.7));
    CHECK(v.get("r") == Approx(0.45));

    // Before frame 1 arrives (a live source), the mean so far stands in.
    Mapper live(m, {"a", "b", "c"}, profile);
    live.inputs()[0] = 0.4;
    live.observe();
    CHECK(live.rests()[1] == Approx(0.4));
}

TEST_CASE("mapping: a mean rest is of the frames the source sent, not of those an importer filled in, as live") {
    const Profile profile = testProfile();
    const MapFile m = mapOf("  <parameter id=\"p\" expr=\"a\" rest=\"mean:3\"/>\n");
    // At 10 fps: frame 0 sent (0.1), frames 1 and 2 filled (0.5 each, where the tracker lost the
    // face), frames 3 and 4 sent (0.3, 0.5), frame 5 sent (0.8).
    ImportedData take;
    MovieScript frames;
    frames.fps = 10;
    frames.columns = {"a"};
    for (double v : {0.1, 0.5, 0.5, 0.3, 0.5, 0.8}) frames.rows.push_back({v});
    take.frames = std::move(frames);
    take.labels.push_back(gapsTrack({false, true, true, false, false, false}, 10, "filled: no face tracked"));
    REQUIRE(take.labels[0].labels == std::vector<Label>{{0.1, 0.3, "filled: no face tracked"}});
    // The rest is the mean of 0.1, 0.3 and 0.5 (0.3), not of 0.1, 0.5 and 0.5: p at frame 5 is
    // 0.8 − 0.3.
    const ImportedData mapped = applyMap(m, take, profile);
    CHECK(mapped.frames->rows.at(5).at(0) == Approx(0.5));
    // Live, the filled frames never arrive: the same rest.
    Mapper live(m, {"a"}, profile);
    for (double a : {0.1, 0.3, 0.5}) {
        live.inputs()[0] = a;
        live.observe();
    }
    CHECK(live.rests()[0] == Approx(0.3));
    // The gaps track is passed on, so a score shows where the frames were made up.
    REQUIRE(mapped.labels.size() == 1);
    CHECK(mapped.labels[0].name == "gaps");
}

TEST_CASE("mapping: what a source or face lacks is left out with a warning, and a gap rests the parameter") {
    const Profile profile = testProfile();
    MapFile m = mapOf("  <define name=\"s\" expr=\"a + missing\"/>\n"
                      "  <parameter id=\"p\" expr=\"a\"/>\n"
                      "  <parameter id=\"q\" expr=\"s\"/>\n"
                      "  <parameter id=\"r\" expr=\"JawOpne\"/>\n"
                      "  <parameter id=\"nose.length\" expr=\"a\"/>\n");
    Diagnostics warnings;
    Mapper mapper(m, {"a", "b", "c"}, profile, &warnings);
    CHECK(mapper.parameters() == std::vector<std::size_t>{0});
    REQUIRE(warnings.warnings().size() == 3);
    CHECK_THAT(warnings.warnings()[0].what(), Contains("test.ctmap:5: q is not mapped: define 's': the source has no channel 'missing'"));
    CHECK_THAT(warnings.warnings()[1].what(), Contains("test.ctmap:6: r is not mapped: the source has no channel 'JawOpne'"));
    CHECK_THAT(warnings.warnings()[2].what(), Contains("test.ctmap:7: the face has no parameter 'nose.length'"));
    ParameterValues v(profile);
    v.set("q", 0.5);
    mapper.inputs()[0] = std::numeric_limits<double>::quiet_NaN();
    mapper.map(v);
    CHECK(v.get("p") == 0);   // a gap: neutral
    CHECK(v.get("q") == 0.5); // not the map's: untouched

    MapFile none = mapOf("  <parameter id=\"p\" expr=\"x\"/>\n  <parameter id=\"zz\" expr=\"a\"/>\n");
    try {
        Mapper bad(none, {"a"}, profile);
        FAIL("a map that fits nothing was bound");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Contains("none of the map's 2 entries fits"));
        CHECK_THAT(e.what(), Contains("the source has no channel 'x'"));
    }
}

TEST_CASE("mapping: frames stay frames, with a hand-made animation replacing, adding to or multiplying them") {
    const Profile profile = testProfile();
    ImportedData source;
    source.frames = MovieScript{};
    source.frames->fps = 10;
    source.frames->columns = {"a", "b"};
    source.frames->rows = {{0.1, 0.2}, {0.3, 0.4}, {0.5, 0.6}};
    source.labels.push_back(LabelTrack{"words", {{0, 0.1, "hi"}}});
    MapFile m = mapOf("  <parameter id=\"p\" expr=\"a\" combine=\"add\"/>\n"
                      "  <parameter id=\"q\" expr=\"b\" gain=\"-1\" combine=\"multiply\"/>\n");
    Animation hand;
    hand.channels.push_back(Channel{"p", {{0, 0}, {0.4, 0.4}}}); // 0.1 per frame, to 0.4 s: 5 frames
    hand.channels.push_back(Channel{"q", {{0, 1}, {0.2, 0.5}}});
    hand.channels.push_back(Channel{"r", {{0, 2}}});
    ImportedData out = applyMap(m, source, profile, &hand);
    REQUIRE(out.frames);
    CHECK(out.frames->fps == 10);
    CHECK(out.frames->columns == std::vector<std::string>{"p", "q", "r"});
    REQUIRE(out.frames->rows.size() == 5);
    const auto& rows = out.frames->rows;
    // p = a + hand: 0.1+0, 0.3+0.1, 0.5+0.2, then the capture holds its last frame: 0.5+0.3, 0.5+0.4
    CHECK(rows[0][0] == Approx(0.1));
    CHECK(rows[1][0] == Approx(0.4));
    CHECK(rows[2][0] == Approx(0.7));
    CHECK(rows[3][0] == Approx(0.8));
    CHECK(rows[4][0] == Approx(0.9));
    // q = 1 + (1 − b − 1) × hand: hand 1, 0.75, 0.5: 0.8, 1 − 0.4 × 0.75 = 0.7, 1 − 0.6 × 0.5 = 0.7
    CHECK(rows[0][1] == Approx(0.8));
    CHECK(rows[1][1] == Approx(0.7));
    CHECK(rows[2][1] == Approx(0.7));
    // r is the animation's alone
    CHECK(rows[0][2] == 2);
    CHECK(out.labels == source.labels);

    // replace, the map's default
    MapFile replace = mapOf("  <parameter id=\"p\" expr=\"a\"/>\n");
    ImportedData r = applyMap(replace, source, profile, &hand);
    CHECK(r.frames->rows[1][0] == Approx(0.1));
}

TEST_CASE("mapping: knots stay knots, steps kept") {
    const Profile profile = testProfile();
    ImportedData source;
    source.animation.channels.push_back(Channel{"a", {{0, 0}, {1, 0}, {1, 1}, {2, 1}}});
    source.animation.channels.push_back(Channel{"b", {{0, 0}, {1.5, 1}}});
    MapFile m = mapOf("  <parameter id=\"p\" expr=\"0.5 * a\"/>\n  <parameter id=\"r\" expr=\"b\"/>\n");
    ImportedData out = applyMap(m, source, profile);
    REQUIRE_FALSE(out.frames);
    const Channel* p = out.animation.find("p");
    REQUIRE(p);
    CHECK(p->knots == std::vector<Knot>{{0, 0}, {1, 0}, {1, 0.5}, {2, 0.5}});
    const Channel* r = out.animation.find("r");
    REQUIRE(r);
    // b rises linearly from 0 to 1 over 1.5 s: the knot at 1 s (a's step) is on the line and goes.
    CHECK(r->knots == std::vector<Knot>{{0, 0}, {1.5, 1}, {2, 1}});
}

TEST_CASE("mapping: every shipped map reads cleanly and binds all its entries on the file it is for") {
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    const std::vector<std::pair<std::string, fs::path>> kinds = {
        {"arkit-", realdata / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv"},
        {"openface-", realdata / "openface-pyfeat/OpenFace_Test.csv"},
        {"visemes-", realdata / "rhubarb-official-readme-examples/hi.tsv"},
    };
    int checked = 0;
    for (const auto& [prefix, sourceFile] : kinds) {
        const ImportedData source = test::plugins().importFile(sourceFile);
        for (const char* face : {"default", "long", "round"}) {
            const fs::path file = maps / (prefix + face + ".ctmap");
            INFO(file);
            REQUIRE(fs::exists(file));
            Diagnostics warnings;
            MapFile m = loadMap(file, &warnings);
            CHECK(warnings.warnings().empty());
            const Face f = loadFace(m.facePath(), test::plugins());
            Diagnostics bindWarnings;
            Mapper mapper(m, source.channelNames(), f.profile, &bindWarnings);
            for (const auto& w : bindWarnings.warnings()) UNSCOPED_INFO(w.what());
            CHECK(bindWarnings.warnings().empty());
            CHECK(mapper.parameters().size() == m.entries.size());
            ++checked;
        }
    }
    CHECK(checked == 9);
}

TEST_CASE("mapping: the Live Link take blinks and talks on the default face") {
    const fs::path takeFile = realdata / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";
    REQUIRE(fs::exists(takeFile));
    const Face face = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    const MapFile m = loadMap(maps / "arkit-default.ctmap");
    ImportedData out = applyMap(m, test::plugins().importFile(takeFile), face.profile);
    REQUIRE(out.frames);
    const MovieScript& ms = *out.frames;
    CHECK(ms.fps == 60);
    CHECK(ms.frames() == 328);
    const int eye = ms.column("eye.left.open"), mouth = ms.column("mouth.open");
    REQUIRE(eye >= 0);
    REQUIRE(mouth >= 0);
    // The first frames are the rest: eyes open, mouth shut.
    for (std::size_t f = 0; f < 10; ++f) {
        CHECK(ms.rows[f][static_cast<std::size_t>(eye)] > 0.9);
        CHECK(ms.rows[f][static_cast<std::size_t>(mouth)] < 0.1);
    }
    // EyeBlinkLeft peaks at 0.887 on frame 127, JawOpen at 0.816 on frame 210 (from the file).
    CHECK(ms.rows[127][static_cast<std::size_t>(eye)] < 0.1);
    CHECK(ms.rows[210][static_cast<std::size_t>(mouth)] > 0.8);
}

TEST_CASE("mapping: every real tracker and lip-sync file renders to a video on every bundled face through a shipped map") {
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    struct Source {
        fs::path file;
        std::string maps;
    };
    const std::vector<Source> sources = {
        {realdata / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv", "arkit-"},
        {realdata / "mediapipe-blendshapes/portrait_expected_blendshapes.pbtxt", "arkit-"},
        {realdata / "mediapipe-blendshapes/vsekai_blendshapes.json", "arkit-"},
        {realdata / "openface-pyfeat/OpenFace_Test.csv", "openface-"},
        {realdata / "mpeg4-fap-xface/joy.fap", "mpeg4-"},
        {realdata / "mpeg4-fap-xface/anger.fap", "mpeg4-"},
        {realdata / "rhubarb-official-readme-examples/hi.tsv", "visemes-"},
        {realdata / "papagayo-pgo/example1.pgo", "visemes-"},
    };
    for (const auto& s : sources) {
        const ImportedData data = test::plugins().importFile(s.file);
        for (const char* faceName : {"default", "long", "round"}) {
            INFO(s.file.filename() << " on " << faceName);
            const Face face = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / (std::string(faceName) + ".ctface"), test::plugins());
            const MapFile m = loadMap(maps / (s.maps + faceName + ".ctmap"));
            Diagnostics warnings;
            auto source = player::makeValueSource(applyMap(m, data, face.profile, nullptr, &warnings), face.profile, s.file.string());
            player::ExportOptions o;
            o.width = 80;
            o.height = 100;
            o.fps = source->nativeFps() > 0 ? source->nativeFps() : 25;
            const fs::path video = test::outputDir() / "mapping" / (s.file.stem().string() + "-" + faceName + ".mp4");
            fs::create_directories(video.parent_path());
            const auto summary = player::exportToFile(test::plugins(), face, *source, o, video);
            const auto info = player::probeVideo(video);
            CHECK(info.frames == static_cast<long>(summary.frames));
            CHECK(summary.frames == player::frameCount(0, source->duration(), o.fps));
        }
    }
}
