// Papagayo documents and Audacity label tracks: label tracks, and the mouth shapes they give as
// viseme channels; the real Papagayo example of ../shared/realdata and broken variants of it.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <fstream>

using namespace chartoon;
namespace fs = std::filesystem;
using Catch::Contains;

namespace {

const fs::path pgo = fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.pgo";





const LabelTrack& track(const ImportedData& d, const std::string& name) {
    for (const auto& t : d.labels)
        if (t.name == name) return t;
    FAIL("no label track " << name);
    throw;
}

// 1 where the viseme channel of `shape` shows at t.
double shows(const ImportedData& d, const std::string& shape, double t) {
    const Channel* c = d.animation.find("viseme." + shape);
    REQUIRE(c);
    return c->valueAt(t, 0);
}

} // namespace

TEST_CASE("Papagayo's example: words and phonemes on frames at 24 fps, and the mouth shapes they show") {
    REQUIRE(fs::exists(pgo)); // CI always has ../shared
    const ImporterType* imp = test::plugins().importerFor(pgo);
    REQUIRE(imp);
    CHECK(imp->id == "papagayo.pgo");
    ImportedData d = test::plugins().importFile(pgo);
    CHECK_FALSE(d.frames);
    // 24 fps; the sound is 71 frames long: 71 / 24 s.
    CHECK(d.duration() == Approx(71.0 / 24));
    const LabelTrack& words = track(d, "words");
    REQUIRE(words.labels.size() == 6);
    // "Short 1 7 4": frames 1 to 7 inclusive, so from 1/24 s to 8/24 s.
    CHECK(words.labels[0] == Label{1.0 / 24, 8.0 / 24, "Short"});
    CHECK(words.labels[5].text == "slightly.");
    const LabelTrack& phrases = track(d, "phrases");
    REQUIRE(phrases.labels.size() == 1);
    CHECK(phrases.labels[0] == Label{1.0 / 24, 71.0 / 24, "Short term treasury bills fell slightly."});
    const LabelTrack& phonemes = track(d, "phonemes");
    // "Short": 1 etc, 3 O, 5 etc, 6 etc — each until the next, the last until the word ends.
    REQUIRE(phonemes.labels.size() >= 4);
    CHECK(phonemes.labels[0] == Label{1.0 / 24, 3.0 / 24, "etc"});
    CHECK(phonemes.labels[1] == Label{3.0 / 24, 5.0 / 24, "O"});
    CHECK(phonemes.labels[3] == Label{6.0 / 24, 8.0 / 24, "etc"});
    // Preston Blair's set: etc → B, O → E, E → C, MBP → A; rest (X) before and between words.
    CHECK(shows(d, "X", 0.5 / 24) == 1);
    CHECK(shows(d, "B", 2.0 / 24) == 1);
    CHECK(shows(d, "E", 4.0 / 24) == 1);
    CHECK(shows(d, "B", 7.0 / 24) == 1);
    CHECK(shows(d, "X", 8.5 / 24) == 1); // frame 8 is between "Short" (1–7) and "term" (9–18)
    CHECK(shows(d, "C", 13.0 / 24) == 1); // "term": 12 E
    CHECK(shows(d, "A", 17.0 / 24) == 1); // "term": 16 MBP
    CHECK(shows(d, "A", 4.0 / 24) == 0);
    const LabelTrack& mouth = track(d, "mouth");
    CHECK(mouth.labels[2] == Label{3.0 / 24, 5.0 / 24, "E"});
    // the two "etc" of frames 5 and 6 are one B
    CHECK(mouth.labels[3] == Label{5.0 / 24, 8.0 / 24, "B"});
}

TEST_CASE("broken Papagayo documents are refused at their line") {
    REQUIRE(fs::exists(pgo));
    const auto lines = test::linesOf(pgo);
    // Line 13 is "\t\t\tShort 1 7 4", line 14 "\t\t\t\t1 etc".
    REQUIRE(lines[12] == "\t\t\tShort 1 7 4");
    auto bad = lines;
    bad[2] = "fast";
    CHECK_THAT(test::importError(test::writeFormatLines("fps.pgo", bad)), Contains("fps.pgo:3: the frame rate should be a whole number, not 'fast'"));
    bad = lines;
    bad[12] = "\t\t\tShort 1 7";
    CHECK_THAT(test::importError(test::writeFormatLines("word.pgo", bad)), Contains("word.pgo:13: a word line is the word"));
    bad = lines;
    bad[13] = "\t\t\t\t9 etc";
    CHECK_THAT(test::importError(test::writeFormatLines("outside.pgo", bad)), Contains("outside.pgo:14: the phoneme's frame should be a whole number from 1 to 7, not '9'"));
    bad = lines;
    bad[13] = "\t\t\t\t1 QQ";
    CHECK_THAT(test::importError(test::writeFormatLines("phoneme.pgo", bad)), Contains("phoneme.pgo:14: 'QQ' is not a phoneme"));
    bad = lines;
    bad[15] = "\t\t\t\t2 etc"; // after "3 O"
    CHECK_THAT(test::importError(test::writeFormatLines("order.pgo", bad)), Contains("order.pgo:16: the phoneme at frame 2 comes after one at frame 3"));
    bad = lines;
    bad[17] = "\t\t\tterm 5 18 3"; // starts inside "Short" (1–7)
    CHECK_THAT(test::importError(test::writeFormatLines("overlap.pgo", bad)), Contains("overlap.pgo:18: 'term' starts at frame 5, before 'Short' ends (frame 7)"));
    bad = lines;
    bad.resize(20);
    CHECK_THAT(test::importError(test::writeFormatLines("cut.pgo", bad)), Contains("cut.pgo:20: the document ends where a phoneme should be"));
    bad = lines;
    bad[0] = "lipsync";
    CHECK_THAT(test::importError(test::writeFormatLines("header.pgo", bad)), Contains("header.pgo:1: a Papagayo document starts with 'lipsync version 1'"));
}

TEST_CASE("Audacity labels: regions, points, frequency lines, the oldest layout and a decimal comma") {
    const fs::path f = test::writeFormatFile("labels.txt", "1.000000\t1.500000\thello\n"
                                           "\\\t100.000000\t200.000000\n"
                                           "2,500000\t3,250000\tworld\n"
                                           "4.0\tend\n"
                                           "3.000000\t3.000000\tclick\n");
    const ImporterType* imp = test::plugins().importerFor(f);
    REQUIRE(imp);
    CHECK(imp->id == "audacity.labels");
    ImportedData d = test::plugins().importFile(f);
    CHECK(d.channelNames().empty()); // words, not mouth shapes
    const LabelTrack& t = track(d, "labels");
    REQUIRE(t.labels.size() == 4);
    // sorted by start, as Audacity keeps them
    CHECK(t.labels[0] == Label{1, 1.5, "hello"});
    CHECK(t.labels[1] == Label{2.5, 3.25, "world"});
    CHECK(t.labels[2] == Label{3, 3, "click"});
    CHECK(t.labels[3] == Label{4, 4, "end"});
}

TEST_CASE("Audacity labels as scripts write them: a header line and columns after the text") {
    const fs::path f = test::writeFormatFile("scripted.txt", "start\tstop\ttext\tspeaker\tconfidence\n"
                                             "0.5\t1.0\thello\tann\t0.9\n"
                                             "1.2\t1.5\tworld\tbob\t0.8\n");
    const ImporterType* imp = test::plugins().importerFor(f);
    REQUIRE(imp);
    CHECK(imp->id == "audacity.labels");
    Diagnostics warnings;
    ImportedData d = test::plugins().importFile(f, &warnings);
    const LabelTrack& t = track(d, "labels");
    REQUIRE(t.labels.size() == 2);
    CHECK(t.labels[0] == Label{0.5, 1.0, "hello"});
    CHECK(t.labels[1] == Label{1.2, 1.5, "world"});
    REQUIRE(warnings.warnings().size() == 1);
    CHECK(std::string(warnings.warnings()[0].what()) ==
          f.string() + ":2: 2 labels have more columns than start, end and text; the ones after the text ('speaker', 'confidence') are left out");
    // Without a header, the extra columns are warned about the same way, unnamed.
    Diagnostics plain;
    (void)test::plugins().importFile(test::writeFormatFile("extra.txt", "0.5\t1.0\thello\tann\n"), &plain);
    REQUIRE(plain.warnings().size() == 1);
    CHECK_THAT(plain.warnings()[0].what(), Contains("extra.txt:1: 1 label has more columns than start, end and text; the ones after the text are left out"));
    // A header alone is no label track; a header in the middle of one is not a label.
    CHECK_THAT(test::importError(test::writeFormatFile("header-only.txt", "start\tstop\ttext\n")), Contains("there are no labels"));
    CHECK_THAT(test::importError(test::writeFormatFile("late-header.txt", "0.5\t1.0\thello\nstart\tstop\ttext\n")), Contains("late-header.txt:2: expected a label"));
}

TEST_CASE("Audacity labels that name phonemes give the mouth shapes, in the set they are from") {
    // Preston Blair: MBP → A, AI → D, O → E; the gap from 0.5 to 0.7 s is rest.
    ImportedData blair = test::plugins().importFile(test::writeFormatFile("blair.txt", "0\t0.2\tMBP\n0.2\t0.5\tAI\n0.7\t0.9\tO\n"));
    CHECK(shows(blair, "A", 0.1) == 1);
    CHECK(shows(blair, "D", 0.3) == 1);
    CHECK(shows(blair, "X", 0.6) == 1);
    CHECK(shows(blair, "E", 0.8) == 1);
    // CMU (AA1 is only CMU's): B is the consonant, lips closed (A); AA is wide open (D).
    ImportedData cmu = test::plugins().importFile(test::writeFormatFile("cmu.txt", "0\t0.1\tB\n0.1\t0.3\tAA1\n"));
    CHECK(shows(cmu, "A", 0.05) == 1);
    CHECK(shows(cmu, "B", 0.05) == 0);
    CHECK(shows(cmu, "D", 0.2) == 1);
    // Rhubarb's own letters as point labels, each until the next.
    ImportedData points = test::plugins().importFile(test::writeFormatFile("points.txt", "0\t0\tX\n0.1\t0.1\tD\n0.4\t0.4\tX\n"));
    CHECK(shows(points, "D", 0.3) == 1);
    CHECK(shows(points, "X", 0.05) == 1);
}

TEST_CASE("broken Audacity labels are refused at their line, and other text is not taken for them") {
    CHECK_THAT(test::importError(test::writeFormatFile("ragged.txt", "1\t2\tone\nsecond line\n")), Contains("ragged.txt:2: expected a label"));
    CHECK_THAT(test::importError(test::writeFormatFile("backwards.txt", "1\t2\tone\n3\t2.5\ttwo\n")), Contains("backwards.txt:2: the label ends (2.5 s) before it starts (3 s)"));
    CHECK_THAT(test::importError(test::writeFormatFile("freq.txt", "\\\t100\t200\n1\t2\tone\n")), Contains("freq.txt:1:"));
    CHECK_THAT(test::importError(test::writeFormatFile("negative.txt", "-1\t2\tone\n")), Contains("negative.txt:1: a label's times must be from 0"));
    CHECK_THAT(test::importError(test::writeFormatFile("empty.txt", "\n\n")), Contains("empty.txt:2: there are no labels"));
    // A text file that is not a label track is not read as one.
    const std::string prose = test::importError(test::writeFormatFile("notes.txt", "Remember to buy milk.\n"));
    CHECK_THAT(prose, Contains("notes.txt:1: expected a label: a start time, a tab, an end time"));
}
