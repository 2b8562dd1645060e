// MediaPipe's blendshapes and MPEG-4 FAP files, on the real files of ../shared/realdata (see its
// SOURCES.txt) and on broken variants of them, each refused with file:line: message.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <fstream>

using namespace chartoon;
namespace fs = std::filesystem;
using Catch::Contains;

namespace {

const fs::path realdata = CHARTOON_REALDATA_DIR;
const fs::path pbtxt = realdata / "mediapipe-blendshapes/portrait_expected_blendshapes.pbtxt";
const fs::path vsekai = realdata / "mediapipe-blendshapes/vsekai_blendshapes.json";
const fs::path joy = realdata / "mpeg4-fap-xface/joy.fap";
const fs::path anger = realdata / "mpeg4-fap-xface/anger.fap";

// Lines as they are, CR included (the FAP files end theirs with " \r").




double at(const MovieScript& m, std::size_t frame, const std::string& column) {
    const int c = m.column(column);
    REQUIRE(c >= 0);
    return m.rows.at(frame).at(static_cast<std::size_t>(c));
}

} // namespace

TEST_CASE("MediaPipe's text proto: one frame of 52 scores under their labels") {
    REQUIRE(fs::exists(pbtxt)); // CI always has ../shared
    const ImporterType* imp = test::plugins().importerFor(pbtxt);
    REQUIRE(imp);
    CHECK(imp->id == "mediapipe.pbtxt");
    ImportedData d = test::plugins().importFile(pbtxt);
    REQUIRE(d.frames);
    CHECK(d.frames->frames() == 1);
    CHECK(d.frames->columns.size() == 52);
    CHECK(d.frames->columns.front() == "_neutral");
    CHECK(d.frames->columns.back() == "noseSneerRight");
    // index 44 in the file: score 0.9271871, label "mouthSmileLeft"; index 25 jawOpen 0.13099338
    CHECK(at(*d.frames, 0, "mouthSmileLeft") == Approx(0.9271871));
    CHECK(at(*d.frames, 0, "jawOpen") == Approx(0.13099338));
    CHECK(at(*d.frames, 0, "_neutral") == Approx(2.922153e-05));
}

TEST_CASE("MediaPipe's JSON: the people of one image, and frames of a video") {
    REQUIRE(fs::exists(vsekai));
    ImportedData d = test::plugins().importFile(vsekai);
    REQUIRE(d.frames);
    CHECK(d.frames->frames() == 1);
    CHECK(d.frames->columns.size() == 52);
    CHECK(at(*d.frames, 0, "eyeBlinkLeft") == Approx(0.2620159685611725));
    CHECK(at(*d.frames, 0, "jawOpen") == Approx(0.1216563731431961));

    const std::string person = R"([{"name": "jawOpen", "score": 0.5}, {"name": "eyeBlinkLeft", "score": 0.25}])";
    const fs::path video = test::writeFormatFile("mp-video.json", "{\n\"fps\": 10,\n\"frames\": [\n{\"people\": [" + person + ", " + person +
                                                      "]},\n{\"people\": [[{\"name\": \"eyeBlinkLeft\", \"score\": 1}, {\"name\": \"jawOpen\", \"score\": 0}]]}\n]}\n");
    Diagnostics warnings;
    ImportedData v = test::plugins().importFile(video, &warnings);
    REQUIRE(v.frames);
    CHECK(v.frames->fps == 10);
    CHECK(v.frames->frames() == 2);
    CHECK(at(*v.frames, 1, "eyeBlinkLeft") == 1); // matched by name, whatever the order
    CHECK(at(*v.frames, 1, "jawOpen") == 0);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].what(), Contains("2 faces: the first is read"));

    const fs::path js = test::writeFormatFile("mp-tasks.json", R"({"faceBlendshapes": [{"categories": [{"index": 0, "categoryName": "jawOpen", "score": 0.75, "displayName": ""}]}]})");
    ImportedData t = test::plugins().importFile(js);
    CHECK(at(*t.frames, 0, "jawOpen") == 0.75);
}

TEST_CASE("MediaPipe files that are broken are refused at their line") {
    REQUIRE(fs::exists(pbtxt));
    auto lines = test::linesOf(pbtxt);
    // Line 5 is "  score: 2.922153e-05" of the first classification (lines 3–7).
    REQUIRE(lines[4] == "  score: 2.922153e-05");
    auto bad = lines;
    bad[4] = "  score: lots";
    CHECK_THAT(test::importError(test::writeFormatLines("bad-score.pbtxt", bad)), Contains("bad-score.pbtxt:5: score 'lots' is not a number"));
    bad = lines;
    bad[3] = "  colour: \"red\"";
    CHECK_THAT(test::importError(test::writeFormatLines("bad-field.pbtxt", bad)), Contains("bad-field.pbtxt:4: unknown field 'colour'"));
    bad = lines;
    bad.pop_back(); // the last "}"
    CHECK_THAT(test::importError(test::writeFormatLines("unclosed.pbtxt", bad)), Contains("unclosed.pbtxt:"));
    CHECK_THAT(test::importError(test::writeFormatLines("unclosed.pbtxt", bad)), Contains("not closed"));
    bad = lines;
    bad[5] = "  label: \"browDownLeft\""; // the first classification (lines 3–7) as well as the second
    CHECK_THAT(test::importError(test::writeFormatLines("twice.pbtxt", bad)), Contains("scored twice"));

    CHECK_THAT(test::importError(test::writeFormatFile("not.json", "{\"people\": [[{\"name\": \"a\", \"score\": 0.1},\n  oops]]}")), Contains("not.json:2: not JSON"));
    CHECK_THAT(test::importError(test::writeFormatFile("empty-people.json", "{\"people\": []}")), Contains("empty-people.json"));
    CHECK_THAT(test::importError(test::writeFormatFile("empty-people.json", "{\"people\": []}")), Contains("at least one face"));
    CHECK_THAT(test::importError(test::writeFormatFile("no-score.json", "{\"people\": [[\n{\"name\": \"a\", \"score\": 0.1},\n{\"name\": \"b\", \"score\": \"high\"}]]}")),
               Contains("no-score.json:3: a blendshape should be"));
    CHECK_THAT(test::importError(test::writeFormatFile("ragged.json", "{\"fps\": 30, \"frames\": [\n{\"people\": [[{\"name\": \"a\", \"score\": 0.1}]]},\n"
                                                "{\"people\": [[{\"name\": \"a\", \"score\": 0.1}, {\"name\": \"b\", \"score\": 0.2}]]}]}")),
               Contains("ragged.json:3: this frame has 2 blendshapes, the first had 1"));
}

TEST_CASE("MPEG-4 FAP files: every FAP in its unit at the file's rate") {
    REQUIRE(fs::exists(joy));
    const ImporterType* imp = test::plugins().importerFor(joy);
    REQUIRE(imp);
    CHECK(imp->id == "mpeg4.fap");
    ImportedData d = test::plugins().importFile(joy);
    REQUIRE(d.frames);
    const MovieScript& m = *d.frames;
    // Header "2.1 C:\…\TempFile 25 108": 25 fps, 108 frames; FAPs 3–68 are 66 channels.
    CHECK(m.fps == 25);
    CHECK(m.frames() == 108);
    CHECK(m.columns.size() == 66);
    CHECK(m.columns.front() == "open_jaw");
    CHECK(m.columns.back() == "pull_r_ear");
    // Frame 1: "1 0 8 10 …": FAP 3 = 0, FAP 4 = 8, FAP 5 = 10, in 1/1024 of their FAPU.
    CHECK(at(m, 1, "open_jaw") == 0);
    CHECK(at(m, 1, "lower_t_midlip") == Approx(8.0 / 1024));
    CHECK(at(m, 1, "raise_b_midlip") == Approx(10.0 / 1024));
    // Frame 80: open_jaw 57, raise_l_cornerlip 150, yaw_l_eyeball −1085 (1e-5 rad),
    // head_pitch 1414, head_roll −3622.
    CHECK(at(m, 80, "open_jaw") == Approx(57.0 / 1024));
    CHECK(at(m, 80, "raise_l_cornerlip") == Approx(150.0 / 1024));
    CHECK(at(m, 80, "yaw_l_eyeball") == Approx(-0.01085));
    CHECK(at(m, 80, "head_pitch") == Approx(0.01414));
    CHECK(at(m, 80, "head_roll") == Approx(-0.03622));
    // FAP 31 (raise_l_i_eyebrow) is not set in joy's mask: 0 throughout.
    for (std::size_t f = 0; f < m.frames(); ++f) CHECK(at(m, f, "raise_l_i_eyebrow") == 0);
    // anger sets it: −70 at frame 10.
    ImportedData a = test::plugins().importFile(anger);
    CHECK(at(*a.frames, 10, "raise_l_i_eyebrow") == Approx(-70.0 / 1024));
}

TEST_CASE("MPEG-4 FAP files as real writers make them: a name with spaces, Greta's 69 mask flags") {
    REQUIRE(fs::exists(joy));
    const auto lines = test::linesOf(joy);
    const MovieScript reference = *test::plugins().importFile(joy).frames;
    // The name is everything between the version and the last two numbers.
    auto spaced = lines;
    spaced[0] = "2.1 my first take.fap 25 108\r";
    const fs::path named = test::writeFormatLines("spaced-name.fap", spaced);
    REQUIRE(test::plugins().importerFor(named));
    CHECK(test::plugins().importerFor(named)->id == "mpeg4.fap");
    const auto n = test::plugins().importFile(named);
    CHECK(n.frames->fps == 25);
    CHECK(n.frames->frames() == 108);
    CHECK(n.frames->rows == reference.rows);

    // Greta's C# writer: each mask over its array of 69, index 0 (no FAP) first, "1 " or "0 "
    // per entry; a value for index 0 after the frame number when its flag is set. Made here
    // the same way from joy's frames: index 0 unset in even frames, set (value 0) in odd ones.
    auto greta = lines;
    for (std::size_t f = 0; f < 108; ++f) {
        std::string& mask = greta[1 + 2 * f];
        std::string& values = greta[2 + 2 * f];
        const bool set = f % 2 == 1;
        mask = (set ? "1 " : "0 ") + mask;
        if (set) values.insert(values.find(' ') + 1, "0 ");
    }
    const fs::path gretaFile = test::writeFormatLines("greta.fap", greta);
    Diagnostics warnings;
    const auto g = test::plugins().importFile(gretaFile, &warnings);
    CHECK(g.frames->columns == reference.columns);
    CHECK(g.frames->rows == reference.rows);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].what(), Contains("greta.fap:2: its mask lines have 69 flags, the first for index 0 before FAPs 1 to 68, as Greta's writer lays them out"));
    // A file is one layout or the other: a line of 68 among lines of 69 is refused.
    auto mixed = greta;
    mixed[5] = lines[5];
    CHECK_THAT(test::importError(test::writeFormatLines("mixed.fap", mixed)),
               Contains("mixed.fap:6: a mask line of this file has 69 flags (index 0, then one per FAP, as its first has); this one has 68"));
}

TEST_CASE("MPEG-4 FAP files that are broken are refused at their line") {
    REQUIRE(fs::exists(joy));
    const auto lines = test::linesOf(joy);
    REQUIRE(lines.size() == 217);
    auto bad = lines;
    bad[3] = bad[3].substr(0, bad[3].size() - 4) + " \r"; // mask of frame 1 loses its last flag: 67 flags
    CHECK_THAT(test::importError(test::writeFormatLines("short-mask.fap", bad)), Contains("short-mask.fap:4: a mask line has 68 flags (0 or 1), one per FAP; this one has 67"));
    bad = lines;
    bad[3][0] = '2';
    CHECK_THAT(test::importError(test::writeFormatLines("flag.fap", bad)), Contains("flag.fap:4: mask flag 1 is '2', not 0 or 1"));
    bad = lines;
    bad[4] = "1 0 8 10 \r";
    CHECK_THAT(test::importError(test::writeFormatLines("values.fap", bad)), Contains("values.fap:5: the mask sets 42 FAPs, so this line should hold the frame number and 42 values; it holds 4 numbers"));
    bad = lines;
    bad[4][0] = '7';
    CHECK_THAT(test::importError(test::writeFormatLines("order.fap", bad)), Contains("order.fap:5: frame 7 comes where frame 1 should"));
    bad = lines;
    bad[4].replace(bad[4].find(" 8 "), 3, " x ");
    CHECK_THAT(test::importError(test::writeFormatLines("text.fap", bad)), Contains("text.fap:5: the value of FAP 4 'x' is not a number"));
    bad = lines;
    bad.resize(201);
    CHECK_THAT(test::importError(test::writeFormatLines("short.fap", bad)), Contains("the header promises 108 frames, the file ends after 100"));
    bad = lines;
    bad.push_back(lines[1]);
    bad.push_back(lines[2]);
    CHECK_THAT(test::importError(test::writeFormatLines("long.fap", bad)), Contains("long.fap:218: the header promises 108 frames, but more follow"));
    bad = lines;
    bad[0] = "2.1 joy 0 108\r";
    CHECK_THAT(test::importError(test::writeFormatLines("rate.fap", bad)), Contains("rate.fap:1: frame rate 0 is out of range"));
    bad[0] = "2.1 joy 25\r";
    CHECK_THAT(test::importError(test::writeFormatLines("header.fap", bad)), Contains("header.fap:1: the header should be"));
}
