// Importers on real files from other tools (../shared/realdata, see its SOURCES.txt) and on
// broken variants of them, each refused with file:line: message.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

const fs::path take = fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";



} // namespace

TEST_CASE("a real Live Link Face take: 328 frames at 60 fps, the 61 columns after the count") {
    REQUIRE(fs::exists(take)); // CI always has ../shared
    const ImporterType* imp = test::plugins().importerFor(take);
    REQUIRE(imp);
    CHECK(imp->id == "livelink.csv");
    Diagnostics warnings;
    ImportedData d = test::plugins().importFile(take, &warnings);
    CHECK(warnings.warnings().empty());
    REQUIRE(d.frames);
    const MovieScript& m = *d.frames;
    // Frame numbers count up to 59 within each second: 60 fps. 00:32:09:07.867 to
    // 00:32:14:35.066 is (14 + 35.066/60) − (9 + 7.867/60) = 5.4533 s: frames 0…327.
    CHECK(m.fps == 60);
    CHECK(m.frames() == 328);
    CHECK(d.nativeFps() == 60);
    CHECK(d.duration() == Approx(327.0 / 60));
    REQUIRE(m.columns.size() == 61);
    CHECK(m.columns.front() == "EyeBlinkLeft");
    CHECK(m.columns[17] == "JawOpen");
    CHECK(m.columns.back() == "RightEyeRoll");
    // The first two rows' EyeBlinkLeft, as written.
    CHECK(m.rows[0][0] == 0.0491091609);
    CHECK(m.rows[1][0] == 0.0468161702);
    CHECK(m.rows.back()[0] == 0.0001242031);
}

TEST_CASE("broken Live Link Face takes are refused with their line, a skipped frame is filled") {
    REQUIRE(fs::exists(take));
    const auto lines = test::linesOf(take);
    REQUIRE(lines.size() == 329);
    const Registry& r = test::plugins();
    auto refused = [&](const std::string& name, std::vector<std::string> changed, const std::string& message) {
        const fs::path f = test::writeFormatLines(name, changed);
        INFO(name);
        CHECK_THROWS_WITH(r.importFile(f), f.string() + ":" + message);
    };
    {
        auto l = lines; // a row one cell short
        l[2] = l[2].substr(0, l[2].rfind(','));
        refused("ragged.csv", l, "3: this row has 62 cells; the header has 63");
    }
    {
        auto l = lines; // text in JawOpen (the 20th cell)
        std::vector<std::string> cells;
        std::stringstream in(l[3]);
        for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
        cells[19] = "wide";
        std::string row;
        for (const auto& c : cells) row += (row.empty() ? "" : ",") + c;
        l[3] = row;
        refused("text.csv", l, "4: column JawOpen: 'wide' is not a number");
    }
    {
        auto l = lines; // rows 2 and 3 swapped: time goes back
        std::swap(l[2], l[3]);
        refused("backwards.csv", l, "4: the timecode goes back or repeats (frame 1 after 2)");
    }
    {
        auto l = lines;
        l[5].replace(0, l[5].find(','), "32:09.1");
        refused("timecode.csv", l, "6: '32:09.1' is not a timecode like 00:32:09:07.867");
    }
    {
        auto l = lines; // named .csv, but not a take: its reader says why
        l[0].replace(0, 8, "Time");
        // Named .csv but neither format: both are named, with the first one's reason.
        refused("other.csv", l,
                "1: not a file of any format read as .csv (Live Link Face take (CSV), OpenFace FeatureExtraction (CSV)); as a Live Link Face "
                "take (CSV): not a Live Link Face take: the header must start with Timecode,BlendShapeCount");
    }
    // The other spelling of the count column, and a frame the app dropped: filled in between.
    auto l = lines;
    l[0].replace(l[0].find("BlendShapeCount"), 15, "BlendshapeCount");
    const std::string dropped = l[4];
    l.erase(l.begin() + 4);
    const fs::path f = test::writeFormatLines("dropped.csv", l);
    Diagnostics warnings;
    ImportedData d = r.importFile(f, &warnings);
    REQUIRE(d.frames);
    CHECK(d.frames->frames() == 328);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].message(), Catch::Contains("1 frame missing from the take filled in between its neighbours"));
    // Frame 3 (the dropped row) lies halfway between frames 2 and 4.
    const auto& rows = d.frames->rows;
    CHECK(rows[3][0] == Approx((rows[2][0] + rows[4][0]) / 2));
    // …and is marked made up, so calibration passes it by: 3/60 s to 4/60 s.
    REQUIRE(d.labels.size() == 1);
    CHECK(d.labels[0].name == "gaps");
    REQUIRE(d.labels[0].labels.size() == 1);
    CHECK(d.labels[0].labels[0].start == Approx(3.0 / 60));
    CHECK(d.labels[0].labels[0].end == Approx(4.0 / 60));
    CHECK(d.labels[0].labels[0].text == "filled: dropped by the app");
    // The whole take as it came, nothing made up: no gaps track.
    CHECK(r.importFile(test::writeFormatLines("whole.csv", lines)).labels.empty());
}

TEST_CASE("a Live Link Face take that jumps more than a second is refused, not filled") {
    REQUIRE(fs::exists(take));
    auto lines = test::linesOf(take);
    // 00:32:09:… becomes 00:32:19:… from line 11 on: ten seconds missing.
    for (std::size_t i = 10; i < lines.size(); ++i) lines[i].replace(0, 8, "00:32:19");
    const fs::path f = test::writeFormatLines("jump.csv", lines);
    CHECK_THROWS_WITH(test::plugins().importFile(f), Catch::StartsWith(f.string() + ":11: the timecode jumps"));
}

namespace {

const fs::path openFace = fs::path(CHARTOON_REALDATA_DIR) / "openface-pyfeat/OpenFace_Test.csv";

int columnOf(const MovieScript& m, const std::string& c) { return m.column(c); }

} // namespace

TEST_CASE("a real OpenFace export (the older layout): frames from 1, action units, gaze and head pose") {
    REQUIRE(fs::exists(openFace));
    const ImporterType* imp = test::plugins().importerFor(openFace);
    REQUIRE(imp);
    CHECK(imp->id == "openface.csv");
    Diagnostics warnings;
    ImportedData d = test::plugins().importFile(openFace, &warnings);
    REQUIRE(d.frames);
    const MovieScript& m = *d.frames;
    // 100 rows, frames 1…100; its timestamps step by 1 ms (an image sequence without a rate):
    // read at OpenFace's 30 fps, with a warning.
    CHECK(m.frames() == 100);
    CHECK(m.fps == 30);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].message(), Catch::Contains("the timestamps step by 0.001 s"));
    // 6 gaze, 6 pose, 17 intensities and 18 presences; no landmarks.
    CHECK(m.columns.size() == 47);
    CHECK(columnOf(m, "x_0") < 0);
    REQUIRE(columnOf(m, "AU01_r") >= 0);
    REQUIRE(columnOf(m, "pose_Rx") >= 0);
    const auto au1 = static_cast<std::size_t>(columnOf(m, "AU01_r"));
    CHECK(m.rows[0][au1] == 0.6773);
    CHECK(m.rows[1][au1] == 0.5958);
    CHECK(m.rows[98][au1] == 0.2157);
}

TEST_CASE("OpenFace: failed frames are gaps filled from their neighbours, one face of several is read, broken rows are refused") {
    const fs::path dir = test::outputDir() / "formats";
    fs::create_directories(dir);
    // OpenFace 2.x: face_id, and spaces after the commas. Frame 2 failed; face 1 appears too.
    const fs::path two = dir / "openface2.csv";
    test::writeFile(two, "frame, face_id, timestamp, confidence, success, gaze_angle_x, AU12_r, x_0\n"
                         "1, 0, 0.000, 0.98, 1, 0.1, 1.0, 300\n"
                         "1, 1, 0.000, 0.90, 1, 0.5, 4.0, 100\n"
                         "2, 0, 0.040, 0.10, 0, 0.0, 0.0, 0\n"
                         "3, 0, 0.080, 0.97, 1, 0.3, 2.0, 302\n");
    Diagnostics warnings;
    ImportedData d = test::plugins().importFile(two, &warnings);
    REQUIRE(d.frames);
    const MovieScript& m = *d.frames;
    CHECK(m.fps == 25); // 40 ms steps
    CHECK(m.columns == std::vector<std::string>{"gaze_angle_x", "AU12_r"});
    REQUIRE(m.frames() == 3);
    // Frame 2 failed: halfway between frames 1 and 3, not the zeros it holds.
    CHECK(m.rows[1][0] == Approx(0.2));
    CHECK(m.rows[1][1] == Approx(1.5));
    CHECK(m.rows[0][1] == 1.0); // face 0's, not face 1's
    REQUIRE(warnings.warnings().size() == 2);
    CHECK_THAT(warnings.warnings()[0].message(), Catch::Contains("the file tracks 2 faces; face 0 (the first) is read"));
    CHECK_THAT(warnings.warnings()[1].message(), Catch::Contains("1 frames without a tracked face were filled"));
    // Frame 2 (the second, 40 ms to 80 ms) is marked made up.
    REQUIRE(d.labels.size() == 1);
    CHECK(d.labels[0].labels == std::vector<Label>{{0.04, 0.08, "filled: no face tracked"}});
    auto refused = [&](const std::string& name, const std::string& text, const std::string& message) {
        const fs::path f = dir / name;
        test::writeFile(f, text);
        INFO(name);
        CHECK_THROWS_WITH(test::plugins().importFile(f), f.string() + ":" + message);
    };
    const std::string header = "frame, timestamp, confidence, success, AU12_r\n";
    refused("of-ragged.csv", header + "1, 0, 1, 1, 0.5\n2, 0.04, 1, 1\n", "3: this row has 4 cells; the header has 5");
    refused("of-text.csv", header + "1, 0, 1, 1, 0.5\n2, 0.04, 1, 1, big\n", "3: AU12_r: 'big' is not a number");
    refused("of-back.csv", header + "2, 0.04, 1, 1, 0.5\n1, 0, 1, 1, 0.5\n", "3: frame 1 comes after frame 2");
    refused("of-frame.csv", header + "1.5, 0, 1, 1, 0.5\n", "2: frame '1.5' is not a frame number (a whole number up to 1000000)");
    const fs::path failed = dir / "of-failed.csv";
    test::writeFile(failed, header + "1, 0, 0.1, 0, 0.5\n");
    CHECK_THROWS_WITH(test::plugins().importFile(failed), failed.string() + ":2: OpenFace tracked no face in any frame (success is 0 throughout)");
}

TEST_CASE("OpenFace: the rate comes from the whole span of the timestamps, snapped to a camera's rate") {
    const fs::path dir = test::outputDir() / "formats";
    fs::create_directories(dir);
    // Frames 1…n at `rate`, their timestamps rounded to milliseconds as OpenFace writes them.
    auto take = [&](const std::string& name, double rate, int frames) {
        std::string text = "frame, timestamp, confidence, success, AU12_r\n";
        char row[128];
        for (int f = 1; f <= frames; ++f) {
            std::snprintf(row, sizeof row, "%d, %.3f, 0.98, 1, %.1f\n", f, (f - 1) / rate, f % 2 ? 1.0 : 2.0);
            text += row;
        }
        const fs::path p = dir / name;
        test::writeFile(p, text);
        return *test::plugins().importFile(p).frames;
    };
    // 15 fps: a step of 0.067 s read 14.925 fps, and the last of 46 frames landed 0.1 s late.
    const MovieScript fifteen = take("of-15.csv", 15, 46);
    CHECK(fifteen.fps == 15);
    CHECK(fifteen.frames() == 46);
    CHECK(static_cast<double>(fifteen.frames() - 1) / fifteen.fps == Approx(3.0)); // its last frame at 3 s, as recorded
    // 58 fps is no camera rate to snap to: 58 (to the 0.01 % that millisecond timestamps over
    // 5 s tell), not the 58.8 of a 0.017 s step.
    CHECK(take("of-58.csv", 58, 300).fps == Approx(58).margin(0.01));
    // NTSC's 29.97 is 30000/1001 exactly; 30 is 30.
    CHECK(take("of-2997.csv", 30000.0 / 1001, 300).fps == 30000.0 / 1001);
    CHECK(take("of-30.csv", 30, 300).fps == 30);
    CHECK(take("of-24.csv", 24, 100).fps == 24);

    // Intensities that never exceed 1 are said to look scaled to 0–1 (OpenFace's run 0 to 5).
    const fs::path scaled = dir / "of-scaled.csv";
    test::writeFile(scaled, "frame, timestamp, confidence, success, AU12_r\n1, 0.000, 1, 1, 0.25\n2, 0.040, 1, 1, 0.75\n");
    Diagnostics warnings;
    (void)test::plugins().importFile(scaled, &warnings);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].what(), Catch::Contains("of-scaled.csv: its action-unit intensities (AUnn_r) never exceed 1, where OpenFace's run 0 to 5"));
}

TEST_CASE("Rhubarb's mouth cues in all three of its formats: one label track, a channel per shape") {
    const fs::path dir = fs::path(CHARTOON_REALDATA_DIR) / "rhubarb-official-readme-examples";
    REQUIRE(fs::exists(dir / "hi.tsv"));
    const std::vector<Label> expected{{0, 0.05, "X"}, {0.05, 0.27, "D"}, {0.27, 0.31, "C"}, {0.31, 0.43, "B"}, {0.43, 0.47, "X"}};
    for (const char* ext : {"xml", "json", "tsv"}) {
        INFO(ext);
        const fs::path f = dir / (std::string("hi.") + ext);
        REQUIRE(test::plugins().importerFor(f));
        CHECK(test::plugins().importerFor(f)->id == std::string("rhubarb.") + ext);
        ImportedData d = test::plugins().importFile(f);
        REQUIRE(d.labels.size() == 1);
        CHECK(d.labels[0].name == "mouth");
        // TSV gives starts only: each cue lasts until the next starts, and its last line (X
        // again at 0.47, where the sound ends) extends the X before it: the same five cues.
        CHECK(d.labels[0].labels == expected);
        // viseme.D is 1 from 0.05 to 0.27 and 0 around; viseme.C from 0.27 to 0.31.
        const Channel* vd = d.animation.find("viseme.D");
        const Channel* vc = d.animation.find("viseme.C");
        REQUIRE(vd);
        REQUIRE(vc);
        CHECK(vd->valueAt(0.02, 0) == 0);
        CHECK(vd->valueAt(0.1, 0) == 1);
        CHECK(vd->valueAt(0.3, 0) == 0);
        CHECK(vc->valueAt(0.29, 0) == 1);
        CHECK(d.animation.channels.size() == 9);
        CHECK_FALSE(d.frames);
    }
}

TEST_CASE("broken mouth cues are refused with their line") {
    const fs::path dir = test::outputDir() / "formats";
    fs::create_directories(dir);
    auto refused = [&](const std::string& name, const std::string& text, const std::string& message) {
        const fs::path f = dir / name;
        test::writeFile(f, text);
        INFO(name);
        CHECK_THROWS_WITH(test::plugins().importFile(f), f.string() + ":" + message);
    };
    refused("space.tsv", "0.00\tX\n0.05 D\n", "2: expected a time and a mouth shape separated by a tab, like 0.05<tab>D");
    refused("shape.tsv", "0.00\tX\n0.05\tQ\n", "2: 'Q' is not a mouth shape (A to H, or X)");
    refused("order.tsv", "0.00\tX\n0.30\tD\n0.10\tC\n", "3: the cue starts (0.1 s) before the one before it (0.3 s)");
    refused("no-end.xml", "<rhubarbResult>\n<mouthCues>\n<mouthCue start=\"0\">X</mouthCue>\n</mouthCues>\n</rhubarbResult>\n",
            "3: <mouthCue> needs the attribute 'end'");
    refused("backwards.xml", "<rhubarbResult><mouthCues>\n<mouthCue start=\"0.5\" end=\"0.2\">A</mouthCue>\n</mouthCues></rhubarbResult>\n",
            "2: the cue ends (0.2 s) before it starts (0.5 s)");
    refused("bad.json", "{\n  \"mouthCues\": [\n    { \"start\": 0, \"end\": 0.1, \"value\": \"X\" },,\n  ]\n}\n", "3: not well-formed JSON");
    refused("value.json", "{\n\"mouthCues\": [\n{ \"start\": 0, \"end\": 0.1 }\n]\n}\n",
            "3: mouth cue 1 needs a numeric start and end and a value (its shape)");
    refused("other.json", "{ \"mouthCues\": 3 }\n", "1: not Rhubarb's JSON: it has no \"mouthCues\" list");
}

TEST_CASE("gaps: a track of made-up frames gives back the same frames at camera rates, however many runs") {
    for (double fps : {15.0, 24.0, 25.0, 30000.0 / 1001, 30.0, 60000.0 / 1001, 60.0}) {
        INFO(fps);
        // Every third frame made up, and a run of five at the end: 30,000 frames.
        std::vector<bool> made(30000, false);
        for (std::size_t f = 0; f < made.size(); f += 3) made[f] = true;
        for (std::size_t f = made.size() - 5; f < made.size(); ++f) made[f] = true;
        const LabelTrack t = gapsTrack(made, fps, "filled");
        CHECK(filledFrames({t}, made.size(), fps) == made);
    }
}
