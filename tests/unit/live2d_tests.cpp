// The Live2D Cubism motion importer (plugins/formats-live2d) on a motion made by hand from the
// format's description (tests/data/formats/live2d-blink.motion3.json; no real motion may be
// shared) and on broken variants, each refused with file:line: message. Expected values are
// worked out by hand in the comments.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

const fs::path blink = fs::path(CHARTOON_TEST_DATA_DIR) / "formats/live2d-blink.motion3.json";



std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    return text;
}

// A motion whose curves (JSON objects) are on lines 5, 6, …, one a line; `meta` is the
// inside of Meta, on line 3.
std::string motion(const std::vector<std::string>& curves, const std::string& meta = "\"Duration\": 2, \"Fps\": 30, \"AreBeziersRestricted\": true") {
    std::string text = "{\n\"Version\": 3,\n\"Meta\": { " + meta + " },\n\"Curves\": [\n";
    for (std::size_t i = 0; i < curves.size(); ++i) text += curves[i] + (i + 1 < curves.size() ? ",\n" : "\n");
    return text + "]\n}\n";
}

std::string curve(const std::string& id, const std::string& segments, const std::string& target = "Parameter") {
    return "{ \"Target\": \"" + target + "\", \"Id\": \"" + id + "\", \"Segments\": [" + segments + "] }";
}

const Channel& channelOf(const ImportedData& d, const std::string& name) {
    const Channel* c = d.animation.find(name);
    if (!c) FAIL("no channel " << name);
    return *c;
}

bool timesInOrder(const Channel& c) {
    for (std::size_t i = 1; i < c.knots.size(); ++i)
        if (c.knots[i].time < c.knots[i - 1].time) return false;
    return true;
}

// Cubism's Bezier with time linear in the parameter (Meta.AreBeziersRestricted) and values
// 0, 0, 1, 1: y(u) = 3u²(1−u)·1 + u³ = 3u² − 2u³.
double smoothstep(double u) { return 3 * u * u - 2 * u * u * u; }

} // namespace

TEST_CASE("a Live2D motion3.json: one channel per curve, in file order, knots and no frames") {
    REQUIRE(fs::exists(blink));
    const ImporterType* imp = test::plugins().importerFor(blink);
    REQUIRE(imp);
    CHECK(imp->id == "live2d.motion3");
    CHECK(imp->displayName == "Live2D Cubism motion (motion3.json)");
    Diagnostics warnings;
    const ImportedData d = test::plugins().importFile(blink, &warnings);
    // Its Meta counts are right (4 curves; 4 + 5 + 2 + 1 = 12 segments; 7 + 6 + 7 + 2 = 22
    // points) and its UserData is ignored: nothing to warn of.
    CHECK(warnings.warnings().empty());
    CHECK_FALSE(d.frames);
    CHECK(d.labels.empty());
    // Knots, made at Meta.Fps (30): the default rate of what is made from it.
    CHECK(d.nativeFps() == 30);
    // A Parameter curve is named as its Id; a PartOpacity curve "part." + its Id.
    CHECK(d.channelNames() == std::vector<std::string>{"ParamEyeLOpen", "ParamEyeROpen", "ParamAngleX", "part.PartCheek"});
    CHECK(d.duration() == 2);
    for (const auto& c : d.animation.channels) {
        INFO(c.parameter);
        CHECK(timesInOrder(c));
    }
}

TEST_CASE("Live2D linear, stepped and inverse stepped segments become exactly these knots") {
    const ImportedData d = test::plugins().importFile(blink);
    // ParamEyeROpen: [0,1, 0,1.2,1, 3,1.3,0, 2,1.5,0.5, 0,1.6,1, 0,2,1]
    //   first point (0,1)
    //   0 linear to (1.2,1)               → (1.2,1)
    //   3 inverse stepped to (1.3,0)      → the end value from the start: (1.2,0), (1.3,0)
    //   2 stepped to (1.5,0.5)            → the start value until the end: (1.5,0), (1.5,0.5)
    //   0 linear to (1.6,1), then (2,1)   → (1.6,1), (2,1)
    const Channel& r = channelOf(d, "ParamEyeROpen");
    CHECK(r.knots == std::vector<Knot>{{0, 1}, {1.2, 1}, {1.2, 0}, {1.3, 0}, {1.5, 0}, {1.5, 0.5}, {1.6, 1}, {2, 1}});
    // As Cubism plays it: at a segment's end time the next segment counts.
    CHECK(r.valueAt(1.1, 0) == 1);
    CHECK(r.valueAt(1.2, 0) == 0);   // inverse stepped from its start
    CHECK(r.valueAt(1.4, 0) == 0);   // stepped holds 0 …
    CHECK(r.valueAt(1.5, 0) == 0.5); // … and jumps at its end
    CHECK(r.valueAt(1.55, 0) == Approx(0.75)); // halfway from (1.5,0.5) to (1.6,1)
    // part.PartCheek: [0,1, 0,2,1], one linear segment.
    CHECK(channelOf(d, "part.PartCheek").knots == std::vector<Knot>{{0, 1}, {2, 1}});
    // ParamEyeLOpen: [0,1, 0,1.2,1, 0,1.3,0, 1,…,1.5,1, 0,2,1]: linear knots at each end; the
    // Bezier segment's knots lie between 1.3 and 1.5.
    const Channel& l = channelOf(d, "ParamEyeLOpen");
    REQUIRE(l.knots.size() > 5);
    CHECK(l.knots[0] == Knot{0, 1});
    CHECK(l.knots[1] == Knot{1.2, 1});
    CHECK(l.knots[2] == Knot{1.3, 0});
    CHECK(l.knots[l.knots.size() - 2] == Knot{1.5, 1});
    CHECK(l.knots.back() == Knot{2, 1});
    CHECK(l.valueAt(1.25, 0) == Approx(0.5)); // halfway from (1.2,1) to (1.3,0)
}

TEST_CASE("a restricted Live2D Bezier is timed linearly and matches its closed form within a thousandth of its swing") {
    const ImportedData d = test::plugins().importFile(blink);
    // ParamEyeLOpen's segment 3: from (1.3,0), handles (1.367,0) (1.433,1), to (1.5,1). With
    // AreBeziersRestricted u = (t − 1.3)/0.2 and v = 3u² − 2u³.
    //   t = 1.35: u = 0.25, v = 0.1875 − 0.03125 = 0.15625
    //   t = 1.4:  u = 0.5,  v = 0.75 − 0.25 = 0.5
    //   t = 1.45: u = 0.75, v = 1.6875 − 0.84375 = 0.84375
    const Channel& l = channelOf(d, "ParamEyeLOpen");
    // The eye swings by 1: within 1e-3.
    CHECK(l.valueAt(1.35, 0) == Approx(0.15625).margin(1e-3));
    CHECK(l.valueAt(1.4, 0) == Approx(0.5).margin(1e-3));
    CHECK(l.valueAt(1.45, 0) == Approx(0.84375).margin(1e-3));
    for (int i = 0; i <= 100; ++i) {
        const double t = 1.3 + 0.2 * i / 100;
        INFO(t);
        CHECK(l.valueAt(t, 0) == Approx(smoothstep((t - 1.3) / 0.2)).margin(1e-3));
    }
    // ParamAngleX: [0,0, 1,0.333,0,0.667,10,1,10, 1,1.333,10,1.667,0,2,0]: 10·(3u² − 2u³)
    // over 0…1, then 10·(1 − (3u² − 2u³)) over 1…2.
    //   t = 0.25: 10 · 0.15625 = 1.5625;  t = 0.5: 5;  t = 1: 10 (a segment's end)
    //   t = 1.25: 10 · (1 − 0.15625) = 8.4375;  t = 1.5: 5;  t = 2: 0
    // The angle swings by 10: within 1e-2.
    const Channel& a = channelOf(d, "ParamAngleX");
    CHECK(a.valueAt(0.25, 0) == Approx(1.5625).margin(1e-2));
    CHECK(a.valueAt(0.5, 0) == Approx(5).margin(1e-2));
    CHECK(a.valueAt(1, 0) == 10);
    CHECK(a.valueAt(1.25, 0) == Approx(8.4375).margin(1e-2));
    CHECK(a.valueAt(1.5, 0) == Approx(5).margin(1e-2));
    CHECK(a.valueAt(2, 0) == 0);
    // Pieces only as short as the tolerance needs: a chord of length h (in u) strays by about
    // h²/8 · |y''| ≤ h²/8 · 60 from this curve, so h = 1/32 is always close enough (7.5/32²
    // = 7.3e-3 ≤ 1e-2), and halving never goes below it: at most 32 pieces a segment.
    CHECK(a.knots.size() <= 2 * 32 + 1);
}

TEST_CASE("an unrestricted Live2D Bezier is solved for its time as Cubism does") {
    // [0,0, 1, 0.5,0, 0.5,1, 1,1]: x(u) = 3(1−u)²u·0.5 + 3(1−u)u²·0.5 + u³ = u³ − 1.5u² + 1.5u
    // and y(u) = 3(1−u)u² + u³ = 3u² − 2u³. Cubism (Cardano) solves x(u) = 0.25: u = 0.201964,
    // so v = 3·0.0407897 − 2·0.0082381 = 0.105893. By symmetry v(0.75) = 1 − 0.105893, and
    // x(0.5) = 0.5 gives v(0.5) = 0.5. Timed linearly (restricted) v(0.25) would be 0.15625.
    const std::string segments = "0,0, 1, 0.5,0, 0.5,1, 1,1";
    for (const std::string meta : {"\"Duration\": 1, \"Fps\": 30, \"AreBeziersRestricted\": false", "\"Duration\": 1, \"Fps\": 30"}) {
        INFO(meta); // AreBeziersRestricted absent is false, as in Cubism
        const fs::path f = test::writeFormatFile("live2d-cardano.motion3.json", motion({curve("ParamA", segments)}, meta));
        const ImportedData d = test::plugins().importFile(f);
        const Channel& c = channelOf(d, "ParamA");
        CHECK(timesInOrder(c));
        CHECK(c.valueAt(0.25, 0) == Approx(0.105893).margin(1e-3));
        CHECK(c.valueAt(0.5, 0) == Approx(0.5).margin(1e-3));
        CHECK(c.valueAt(0.75, 0) == Approx(1 - 0.105893).margin(1e-3));
        // Everywhere within 1e-3 of the curve (a thousandth of its swing of 1): u for each t by bisection on x(u).
        for (int i = 1; i < 100; ++i) {
            const double t = i / 100.0;
            double lo = 0, hi = 1;
            for (int k = 0; k < 60; ++k) {
                const double u = (lo + hi) / 2;
                if (u * u * u - 1.5 * u * u + 1.5 * u < t) lo = u;
                else hi = u;
            }
            INFO(t);
            CHECK(c.valueAt(t, 0) == Approx(smoothstep(lo)).margin(1e-3));
        }
    }
    const fs::path f = test::writeFormatFile("live2d-restricted.motion3.json", motion({curve("ParamA", segments)}));
    const ImportedData d = test::plugins().importFile(f);
    CHECK(channelOf(d, "ParamA").valueAt(0.25, 0) == Approx(0.15625).margin(1e-3));
}

TEST_CASE("Live2D Model curves, steps at the start and segments of no duration") {
    const fs::path f = test::writeFormatFile("live2d-edges.motion3.json",
                             motion({curve("EyeBlink", "0,0, 3,0.5,1", "Model"),  // inverse stepped first: (0,0) (0,1) (0.5,1)
                                     curve("ParamA", "0,0, 0,0,1, 0,1,1"),         // linear of no duration: a step at 0
                                     curve("ParamB", "0,0, 2,1,1, 0,1,0, 0,2,0"), // a step up and straight back at 1: nothing
                                     curve("ParamC", "0,0, 0,1,0, 1,1,0.3,1,0.6,1,2, 0,2,1")})); // a Bezier of no duration at 1: a jump to 2
    const ImportedData d = test::plugins().importFile(f);
    CHECK(d.channelNames() == std::vector<std::string>{"model.EyeBlink", "ParamA", "ParamB", "ParamC"});
    CHECK(channelOf(d, "model.EyeBlink").knots == std::vector<Knot>{{0, 0}, {0, 1}, {0.5, 1}});
    CHECK(channelOf(d, "ParamA").knots == std::vector<Knot>{{0, 0}, {0, 1}, {1, 1}});
    // Stepped (0,0)→(1,1) gives (1,0) (1,1); linear (1,1)→(1,0) takes the step back: of the
    // knots at 1 only the first and the last count, and they are the same.
    CHECK(channelOf(d, "ParamB").knots == std::vector<Knot>{{0, 0}, {1, 0}, {2, 0}});
    CHECK(channelOf(d, "ParamC").knots == std::vector<Knot>{{0, 0}, {1, 0}, {1, 2}, {2, 1}});
}

TEST_CASE("Live2D Meta counts that disagree, unknown targets and curves out of Cubism's order are warnings") {
    auto l = test::linesOf(blink);
    REQUIRE(l.size() > 12);
    REQUIRE(l[7] == "\t\t\"CurveCount\": 4,");
    l[7] = "\t\t\"CurveCount\": 5,";
    l[8] = "\t\t\"TotalSegmentCount\": 11,";
    l[9] = "\t\t\"TotalPointCount\": \"22\",";
    const fs::path counts = test::writeFormatFile("live2d-counts.motion3.json", joined(l));
    Diagnostics w;
    const ImportedData d = test::plugins().importFile(counts, &w);
    CHECK(d.animation.channels.size() == 4); // read as it is
    REQUIRE(w.warnings().size() == 3);
    const std::string f = counts.string();
    CHECK(w.warnings()[0].what() == f + ":8: Meta's CurveCount is 5, but the file has 4 curves; they are read as they are");
    CHECK(w.warnings()[1].what() == f + ":9: Meta's TotalSegmentCount is 11, but the file has 12 segments; they are read as they are");
    CHECK(w.warnings()[2].what() == f + ":10: Meta's TotalPointCount is a string, but the file has 22 points; they are read as they are");

    // A target Cubism does not know either is left out; its segments still count (2 + 1).
    const fs::path other = test::writeFormatFile("live2d-target.motion3.json",
                                 motion({curve("ParamA", "0,0, 0,1,1"), curve("Wind", "0,0, 0,1,1", "Physics"), curve("Gust", "0,0, 0,1,1", "Physics")},
                                        "\"CurveCount\": 3, \"TotalSegmentCount\": 3, \"TotalPointCount\": 6"));
    Diagnostics w2;
    CHECK(test::plugins().importFile(other, &w2).channelNames() == std::vector<std::string>{"ParamA"});
    REQUIRE(w2.warnings().size() == 2);
    CHECK(w2.warnings()[0].what() == other.string() + ":6: curve 2 (Wind) has the Target 'Physics', none of Model, Parameter and PartOpacity: it is left out");
    CHECK(w2.warnings()[1].what() == other.string() + ":4: 1 more curve of a Target CharToon does not read left out");

    // Cubism plays Model, then Parameter, then PartOpacity curves, and stops at one out of
    // that order; CharToon reads them all and says so.
    const fs::path order = test::writeFormatFile("live2d-order.motion3.json", motion({curve("PartA", "0,1, 0,1,1", "PartOpacity"), curve("ParamA", "0,0, 0,1,1")}));
    Diagnostics w3;
    CHECK(test::plugins().importFile(order, &w3).channelNames() == std::vector<std::string>{"part.PartA", "ParamA"});
    REQUIRE(w3.warnings().size() == 1);
    CHECK(w3.warnings()[0].what() == order.string() +
                                         ":6: curve 2 (ParamA), a Parameter curve, comes after a PartOpacity curve: Cubism plays the curves in the order "
                                         "Model, Parameter, PartOpacity and skips it there; CharToon reads it");

    // Unrestricted handles beyond the segment's times would fold the curve back in time.
    const fs::path handles = test::writeFormatFile("live2d-handles.motion3.json", motion({curve("ParamA", "0,0, 1, -0.5,0, 1.5,1, 1,1")}, "\"AreBeziersRestricted\": false"));
    Diagnostics w4;
    const ImportedData folded = test::plugins().importFile(handles, &w4);
    CHECK(timesInOrder(channelOf(folded, "ParamA")));
    REQUIRE(w4.warnings().size() == 1);
    CHECK(w4.warnings()[0].what() == handles.string() +
                                         ":5: curve 1 (ParamA): the handles of segment 1 (Bezier) reach outside its times, so the curve can go back in time; "
                                         "they are read as at its start or end time");
}

TEST_CASE("Live2D motions are known by their name or their keys among the .json formats") {
    // Renamed: known by Meta, Curves and Segments.
    const fs::path renamed = test::writeFormatFile("live2d-renamed.json", test::readFile(blink));
    REQUIRE(test::plugins().importerFor(renamed));
    CHECK(test::plugins().importerFor(renamed)->id == "live2d.motion3");
    // Rhubarb's JSON is still Rhubarb's.
    const fs::path cues = fs::path(CHARTOON_TEST_DATA_DIR) / "formats/rhubarb-cues.json";
    REQUIRE(test::plugins().importerFor(cues));
    CHECK(test::plugins().importerFor(cues)->id == "rhubarb.json");
    // Named .motion3.json, even a file that is not JSON is the motion reader's to explain.
    const fs::path broken = test::writeFormatFile("live2d-notjson.motion3.json", "Version 3\n");
    REQUIRE(test::plugins().importerFor(broken));
    CHECK(test::plugins().importerFor(broken)->id == "live2d.motion3");
}

TEST_CASE("broken Live2D motions are refused with their line") {
    const Registry& r = test::plugins();
    auto refused = [&](const std::string& name, const std::string& text, const std::string& message) {
        const fs::path f = test::writeFormatFile(name, text);
        INFO(name);
        CHECK_THROWS_WITH(r.importFile(f), f.string() + ":" + message);
    };
    const auto one = [](const std::string& segments) { return motion({curve("ParamA", segments)}); };

    // The file as a whole.
    refused("live2d-empty.motion3.json", "\n", "1: the file is empty");
    {
        const fs::path f = test::writeFormatFile("live2d-syntax.motion3.json", "{\n\"Version\": 3,\n\"Meta\": {},,\n\"Curves\": []\n}\n");
        CHECK_THROWS_WITH(r.importFile(f), Catch::StartsWith(f.string() + ":3: not well-formed JSON: syntax error"));
    }
    refused("live2d-list.motion3.json", "\n[1, 2]\n", "2: not a Live2D motion: the file holds a list, not an object with \"Version\", \"Meta\" and \"Curves\"");
    refused("live2d-nocurves.motion3.json", "{\n\"Version\": 3,\n\"Meta\": {}\n}\n", "1: not a Live2D motion: it has no \"Curves\"");
    refused("live2d-nometa.motion3.json", "{ \"Version\": 3, \"Curves\": [] }\n", "1: not a Live2D motion: it has no \"Meta\"");
    refused("live2d-version.motion3.json", "{\n\"Version\": \"3\",\n\"Meta\": {},\n\"Curves\": []\n}\n", "2: \"Version\" is a string; it must be a number (3)");
    refused("live2d-curves.motion3.json", "{\n\"Version\": 3,\n\"Meta\": {},\n\"Curves\": {}\n}\n", "4: \"Curves\" is an object; it must be a list of curves");
    refused("live2d-restricted.motion3.json", motion({curve("ParamA", "0,0, 0,1,1")}, "\"AreBeziersRestricted\": 1"),
            "3: Meta's \"AreBeziersRestricted\" is a number; it must be true or false");
    refused("live2d-none.motion3.json", motion({}), "4: the motion has no curves");
    refused("live2d-deep.motion3.json", "{\n\"Version\": 3,\n\"Meta\": " + std::string(100, '[') + std::string(100, ']') + "\n}\n",
            "3: lists and objects are nested more than 64 deep; a motion nests 4 deep");
    // A number no double holds: JSON cannot write infinity, and 1e999 would be one.
    refused("live2d-huge.motion3.json", motion({curve("ParamA", "0,0, 0,1,1"), curve("ParamB", "0,0, 0,1,1e999")}),
            "6: a number is too large: numbers must be finite (no larger than about 1.8e308)");

    // A curve's keys; the line is the curve's (of its Id when it has one).
    refused("live2d-target.motion3.json", motion({curve("ParamA", "0,0, 0,1,1"), "{ \"Id\": \"ParamB\", \"Segments\": [0,0, 0,1,1] }"}),
            "6: curve 2 has no \"Target\" (Model, Parameter or PartOpacity)");
    refused("live2d-number.motion3.json", motion({curve("ParamA", "0,0, 0,1,1"), "3"}),
            "6: curve 2 is a number; it must be an object with \"Target\", \"Id\" and \"Segments\"");
    refused("live2d-id.motion3.json", motion({"{ \"Target\": \"Parameter\", \"Segments\": [0,0, 0,1,1] }"}), "5: curve 1 has no \"Id\"");
    refused("live2d-nosegments.motion3.json", motion({"{ \"Target\": \"Parameter\", \"Id\": \"ParamA\" }"}), "5: curve 1 (ParamA) has no \"Segments\"");
    refused("live2d-segments.motion3.json", motion({"{ \"Target\": \"Parameter\", \"Id\": \"ParamA\", \"Segments\": \"0 0 0 1 1\" }"}),
            "5: curve 1 (ParamA): \"Segments\" is a string; it must be a list of numbers");
    refused("live2d-text.motion3.json", one("0,0, \"linear\",1,1"), "5: curve 1 (ParamA): Segments number 3 is a string, not a number");
    refused("live2d-twice.motion3.json", motion({curve("ParamA", "0,0, 0,1,1"), curve("ParamA", "0,0, 0,1,1")}),
            "6: curve 2 (ParamA) is a second Parameter curve for ParamA");

    // Segments.
    refused("live2d-short.motion3.json", one("0,0, 0,1"),
            "5: curve 1 (ParamA): Segments holds only 4 numbers; a curve needs at least 5: its first point (time, value), then a segment's type and end point");
    refused("live2d-cut.motion3.json", one("0,0, 0,0.5,1, 1, 0.6,1, 0.8,0, 1"),
            "5: curve 1 (ParamA): segment 2 (Bezier) needs 6 numbers after its type (two handles and its end point), and only 5 are left");
    refused("live2d-cut1.motion3.json", one("0,0, 0,0.5,1, 2,1"),
            "5: curve 1 (ParamA): segment 2 (stepped) needs 2 numbers after its type (its end point), and only 1 is left");
    refused("live2d-beyond.motion3.json", one("0,0, 0,100000,1"),
            "5: curve 1 (ParamA): segment 1 ends at 100000 s, beyond the longest animation CharToon plays (86400 s)");
    refused("live2d-negative.motion3.json", one("-1,0, 0,1,1"), "5: curve 1 (ParamA): the curve starts at -1 s, before 0");

    // In a motion as Cubism writes it, a number a line: the line of the number at fault.
    const auto lines = test::linesOf(blink);
    REQUIRE(lines[26] == "\t\t\t\t1,"); // ParamEyeLOpen's third segment type (Bezier)
    REQUIRE(lines[24] == "\t\t\t\t1.3,"); // the end time of its second segment
    {
        auto l = lines;
        l[26] = "\t\t\t\t4,";
        refused("live2d-type.motion3.json", joined(l),
                "27: curve 1 (ParamEyeLOpen): segment 3 has the type 4; the types are 0 (linear), 1 (Bezier), 2 (stepped) and 3 (inverse stepped)");
        l[26] = "\t\t\t\t0.5,";
        refused("live2d-half.motion3.json", joined(l),
                "27: curve 1 (ParamEyeLOpen): segment 3 has the type 0.5; the types are 0 (linear), 1 (Bezier), 2 (stepped) and 3 (inverse stepped)");
    }
    {
        auto l = lines;
        l[24] = "\t\t\t\t1.1,";
        refused("live2d-back.motion3.json", joined(l), "25: curve 1 (ParamEyeLOpen): segment 2 ends at 1.1 s, before it starts (1.2 s); times must not go back");
    }
    {
        auto l = lines;
        l[22] = "\t\t\t\tnull,"; // the first segment's end value
        refused("live2d-null.motion3.json", joined(l), "23: curve 1 (ParamEyeLOpen): Segments number 5 is null, not a number");
    }
}
