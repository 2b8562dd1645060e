// The Animation Editor's commands in host/core, without wx: every command done, undone and
// redone, compared as the saved .ctanim text; the .ctanim's labels and sound; label files in
// and out. Expected knots are worked out by hand from what each command promises.
#include "test_support.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/core/score_commands.hpp>
#include <chartoon/error.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
using namespace chartoon::core;
namespace fs = std::filesystem;
using Knots = std::vector<Knot>;

namespace {

const fs::path realdata = CHARTOON_REALDATA_DIR;

// brow.left.y and brow.right.y −1…0…1; eye.left.open 0…1…1; cheeks.blush 0…1 in steps of 0.25.
Profile profile() {
    Profile p;
    p.add({"brow.left.y", "", "brows", -1, 0, 1, 0});
    p.add({"brow.right.y", "", "brows", -1, 0, 1, 0});
    p.add({"eye.left.open", "", "eyes", 0, 1, 1, 0});
    p.add({"cheeks.blush", "", "cheeks", 0, 0, 1, 0.25});
    return p;
}

AnimationFile sample() {
    AnimationFile f;
    f.animation.name = "sample";
    f.animation.channels.push_back({"brow.left.y", {{0, 0}, {1, 0.5}, {2, 0.5}, {3, 0}}});
    f.animation.channels.push_back({"eye.left.open", {{0, 1}, {1.5, 0}, {1.6, 1}}});
    return f;
}

std::string saved(const AnimationDocument& d) { return writeXmlText(animationFileToXml(d.content(), "score.ctanim")); }

const Knots& knots(const AnimationDocument& d, const std::string& p) {
    const Channel* c = d.animation().find(p);
    REQUIRE(c != nullptr);
    return c->knots;
}

// Does the step, then checks undo gives back the text before and redo the text after.
template <class F>
void undoable(AnimationDocument& d, F&& step) {
    const std::string before = saved(d);
    step();
    const std::string after = saved(d);
    REQUIRE(after != before);
    REQUIRE(d.undo());
    CHECK(saved(d) == before);
    REQUIRE(d.redo());
    CHECK(saved(d) == after);
}

std::string errorOf(const std::string& text) {
    try {
        (void)readAnimationFile(readXmlText(text, "b.ctanim"));
    } catch (const Error& e) {
        return e.what();
    }
    return "(accepted)";
}

} // namespace

TEST_CASE("score: .ctanim keeps label tracks and the sound, relative to itself, and says format 2 only then") {
    const fs::path dir = test::outputDir() / "score-files";
    fs::create_directories(dir / "sub");
    AnimationFile f = sample();
    f.audio = fs::absolute(dir / "speech.wav");
    f.labels.push_back({"phonemes", {{0.1, 0.3, "HH"}, {0.3, 0.3, ""}, {0.3, 0.5, "AY"}}});
    f.labels.push_back({"words", {{0.1, 0.5, "hi, there"}}});
    saveAnimationFile(f, dir / "sub/a.ctanim");
    const std::string text = test::readFile(dir / "sub/a.ctanim");
    CHECK_THAT(text, Catch::Contains("format=\"2\""));
    CHECK_THAT(text, Catch::Contains("<audio file=\"../speech.wav\"/>"));
    CHECK(loadAnimationFile(dir / "sub/a.ctanim") == f);
    // Moved elsewhere, the sound still names the same file.
    saveAnimationFile(loadAnimationFile(dir / "sub/a.ctanim"), dir / "b.ctanim");
    CHECK_THAT(test::readFile(dir / "b.ctanim"), Catch::Contains("<audio file=\"speech.wav\"/>"));
    CHECK(loadAnimationFile(dir / "b.ctanim").audio == f.audio);
    // Channels alone stay format 1, which every CharToon reads; loadAnimation reads both.
    saveAnimationFile(sample(), dir / "c.ctanim");
    CHECK_THAT(test::readFile(dir / "c.ctanim"), Catch::Contains("format=\"1\""));
    CHECK(loadAnimation(dir / "sub/a.ctanim") == f.animation);
    CHECK(loadAnimationFile(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim").labels.empty());

    const std::string head = "<chartoon-animation format=\"2\">\n";
    CHECK_THAT(errorOf(head + "<labels name=\"p\">\n<label start=\"1\" end=\"0.5\" text=\"AH\"/>\n</labels>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: label 'AH' ends (0.5 s) before it starts (1 s)"));
    CHECK_THAT(errorOf(head + "<labels name=\"p\">\n<label start=\"-1\" end=\"0.5\"/>\n</labels>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: label '' starts at -1 s, before 0"));
    CHECK_THAT(errorOf(head + "<labels name=\"p\">\n<label start=\"1\" end=\"2\" text=\"a\"/>\n<label start=\"0.5\" end=\"2\" text=\"b\"/>\n</labels>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:4: label 'b' at 0.5 s comes after one at 1 s; labels must be in time order"));
    CHECK_THAT(errorOf(head + "<labels name=\"p\"/>\n<labels name=\"p\"/>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: a second label track named 'p'"));
    CHECK_THAT(errorOf(head + "<labels name=\"\"/>\n</chartoon-animation>"), Catch::Contains("b.ctanim:2: <labels> name is empty"));
    CHECK_THAT(errorOf(head + "<labels name=\"p\">\n<knot t=\"0\" v=\"0\"/>\n</labels>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: unknown element <knot> in <labels>"));
    CHECK_THAT(errorOf(head + "<labels name=\"p\">\n<label end=\"2\"/>\n</labels>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: <label> needs the attribute 'start'"));
    CHECK_THAT(errorOf(head + "<audio file=\"a.wav\"/>\n<audio file=\"b.wav\"/>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: a second <audio>: an animation has one sound"));
    CHECK_THAT(errorOf(head + "<audio file=\"\"/>\n</chartoon-animation>"), Catch::Contains("b.ctanim:2: <audio> file is empty"));
    CHECK_THAT(errorOf("<chartoon-animation format=\"1\">\n<labels name=\"p\"/>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:2: <labels> is format 2; this file says format=\"1\""));
    // Every problem at once, each at its line.
    const std::string two = errorOf(head + "<audio/>\n<labels/>\n</chartoon-animation>");
    CHECK_THAT(two, Catch::Contains("b.ctanim:2:"));
    CHECK_THAT(two, Catch::Contains("b.ctanim:3:"));
}

TEST_CASE("score: knots are added clamped to the range, a second at one time makes a jump") {
    const Profile p = profile();
    AnimationDocument d(sample());
    KnotRef r;
    undoable(d, [&] { r = addKnot(d, &p, "brow.left.y", {1.5, 3}); });
    CHECK(r == KnotRef{"brow.left.y", 2});
    CHECK(knots(d, "brow.left.y") == Knots{{0, 0}, {1, 0.5}, {1.5, 1}, {2, 0.5}, {3, 0}});
    CHECK(d.undoDescription() == "Add a knot to brow.left.y at 1.5 s");
    // At the time of a knot: after it, so the channel jumps there.
    undoable(d, [&] { r = addKnot(d, &p, "brow.left.y", {1, -0.25}); });
    CHECK(r == KnotRef{"brow.left.y", 2});
    CHECK(knots(d, "brow.left.y")[1] == Knot{1, 0.5});
    CHECK(knots(d, "brow.left.y")[2] == Knot{1, -0.25});
    CHECK(d.animation().find("brow.left.y")->valueAt(1, 0) == -0.25);
    // A channel the animation lacks is made.
    undoable(d, [&] { r = addKnot(d, &p, "cheeks.blush", {2, 0.5}); });
    CHECK(knots(d, "cheeks.blush") == Knots{{2, 0.5}});
    const std::string before = saved(d);
    CHECK_THROWS_WITH(addKnot(d, &p, "brow.left.y", {-1, 0}), Catch::Contains("before 0"));
    CHECK_THROWS_WITH(addKnot(d, &p, "brow.left.y", {std::nan(""), 0}), Catch::Contains("must be numbers"));
    CHECK(saved(d) == before);
}

TEST_CASE("score: snapping to frames and to a parameter's granularity") {
    const Profile p = profile();
    CHECK(snapTime(1.019, 25) == 1.0);
    CHECK(snapTime(1.021, 25) == 1.04);
    CHECK(snapTime(-0.3, 25) == 0);
    CHECK(snapTime(1.019, 0) == 1.019);
    CHECK(snapValue(p.find("cheeks.blush"), 0.4) == 0.5);
    CHECK(snapValue(p.find("cheeks.blush"), 0.1) == 0);
    CHECK(snapValue(p.find("cheeks.blush"), 7) == 1);
    CHECK(snapValue(p.find("brow.left.y"), 0.4321) == 0.4321);
    CHECK(snapValue(nullptr, 7) == 7);
}

TEST_CASE("score: a drag moves the selection by one time, never past an unselected neighbour, as one undo step") {
    const Profile p = profile();
    AnimationDocument d(sample());
    const std::string start = saved(d);
    // brow knots 1 (1 s) and 2 (2 s) move; the neighbours at 0 and 3 bound them: dt ≤ 1.
    std::vector<KnotRef> sel{{"brow.left.y", 1}, {"brow.left.y", 2}};
    sel = moveKnots(d, &p, sel, 0.25, 0.25, "drag");
    sel = moveKnots(d, &p, sel, 0.25, 0.5, "drag");
    CHECK(knots(d, "brow.left.y") == Knots{{0, 0}, {1.5, 1}, {2.5, 1}, {3, 0}}); // values clamped at 1
    sel = moveKnots(d, &p, sel, 2, 0, "drag"); // only 0.5 s more fits: the second lands on 3 s, a jump
    CHECK(knots(d, "brow.left.y") == Knots{{0, 0}, {2, 1}, {3, 1}, {3, 0}});
    CHECK(sel == std::vector<KnotRef>{{"brow.left.y", 1}, {"brow.left.y", 2}});
    CHECK(d.undoDescription() == "Move 2 knots");
    d.breakMerge();
    REQUIRE(d.undo()); // the whole drag, at once
    CHECK(saved(d) == start);
    CHECK_FALSE(d.canUndo());
    REQUIRE(d.redo());
    CHECK(knots(d, "brow.left.y") == Knots{{0, 0}, {2, 1}, {3, 1}, {3, 0}});

    // Across channels, one dt for all: the eye's knot 1 (1.5 s) may go back to 0 s only,
    // the brow's knot 3 (3 s) to 3 s: dt = −1.5 is cut to what both allow (0: the brow's 3 s neighbour).
    AnimationDocument e(sample());
    std::vector<KnotRef> both{{"eye.left.open", 1}, {"brow.left.y", 1}};
    both = moveKnots(e, &p, both, -1.5, -2, "");
    // The brow's knot 1 may go back to its neighbour at 0 s (dt ≥ −1); the eye's to 0 s (dt ≥ −1.5): dt = −1.
    CHECK(knots(e, "brow.left.y") == Knots{{0, 0}, {0, -1}, {2, 0.5}, {3, 0}});
    CHECK(knots(e, "eye.left.open") == Knots{{0, 1}, {0.5, 0}, {1.6, 1}}); // the eye's value clamped at its min
    CHECK(both == std::vector<KnotRef>{{"eye.left.open", 1}, {"brow.left.y", 1}});
}

TEST_CASE("score: knots placed exactly, deleted, and found in a rubber band") {
    const Profile p = profile();
    AnimationDocument d(sample());
    std::vector<KnotRef> at;
    undoable(d, [&] { at = setKnots(d, &p, {{{"brow.left.y", 1}, {2.5, -0.75}}}, "Set knot"); });
    // Its neighbours are at 0 and 2 s (knot 2 is not selected): it stops at 2 s, after it.
    CHECK(knots(d, "brow.left.y") == Knots{{0, 0}, {2, -0.75}, {2, 0.5}, {3, 0}});
    CHECK(at == std::vector<KnotRef>{{"brow.left.y", 1}});
    // Two selected knots may swap places between their neighbours.
    undoable(d, [&] { at = setKnots(d, &p, {{{"brow.left.y", 1}, {2.5, -0.75}}, {{"brow.left.y", 2}, {1, 0.5}}}, "Set knots"); });
    CHECK(knots(d, "brow.left.y") == Knots{{0, 0}, {1, 0.5}, {2.5, -0.75}, {3, 0}});
    CHECK(at == std::vector<KnotRef>{{"brow.left.y", 2}, {"brow.left.y", 1}});
    const std::string before = saved(d);
    CHECK_THROWS_WITH(setKnots(d, &p, {{{"brow.left.y", 9}, {0, 0}}}, "x"), Catch::Contains("channel 'brow.left.y' has no knot 10 (it has 4)"));
    CHECK_THROWS_WITH(setKnots(d, &p, {{{"mouth.open", 0}, {0, 0}}}, "x"), Catch::Contains("no channel 'mouth.open'"));
    CHECK_THROWS_WITH(setKnots(d, &p, {{{"brow.left.y", 1}, {0, 0}}, {{"brow.left.y", 1}, {1, 0}}}, "x"), Catch::Contains("placed twice"));
    CHECK(saved(d) == before);

    const auto band = knotsIn(d.animation(), "brow.left.y", 0.5, 3, 0.25, -1); // either way round
    CHECK(band == std::vector<KnotRef>{{"brow.left.y", 2}, {"brow.left.y", 3}});
    undoable(d, [&] { deleteKnots(d, {{"brow.left.y", 3}, {"eye.left.open", 0}, {"brow.left.y", 0}}); });
    CHECK(knots(d, "brow.left.y") == Knots{{1, 0.5}, {2.5, -0.75}});
    CHECK(knots(d, "eye.left.open") == Knots{{1.5, 0}, {1.6, 1}});
    CHECK(d.undoDescription() == "Delete 3 knots");
}

TEST_CASE("score: a slice copied from one animation is pasted mirrored into another, cut closes the gap") {
    const Profile p = profile();
    const Registry& reg = test::plugins();
    AnimationDocument a(sample());
    // brow.left.y over [0.5, 2.5]: 0.25 at 0.5 s (on the way up), 0.5 at 1 and 2 s, 0.25 at 2.5 s.
    const Animation clip = copySlice(a, reg, {"brow.left.y"}, 0.5, 2.5);
    REQUIRE(clip.find("brow.left.y"));
    CHECK(clip.find("brow.left.y")->knots == Knots{{0, 0.25}, {0.5, 0.5}, {1.5, 0.5}, {2, 0.25}});
    CHECK_FALSE(a.canUndo()); // copying changes nothing

    AnimationDocument b(AnimationFile{});
    undoable(b, [&] { pasteSlice(b, reg, &p, clip, 3, PasteOptions{false, true, ""}); });
    // Onto the right brow, at 3 s; before it the brow's neutral (0), after it back to 0: steps at each end.
    CHECK(knots(b, "brow.right.y") == Knots{{3, 0}, {3, 0.25}, {3.5, 0.5}, {4.5, 0.5}, {5, 0.25}, {5, 0}});
    CHECK(b.animation().find("brow.left.y") == nullptr);
    // Onto another face's channel through a map.
    AnimationDocument c(AnimationFile{});
    pasteSlice(c, reg, nullptr, clip, 0, PasteOptions{false, false, "brow.left.y=left.brow.outer.y"});
    CHECK(knots(c, "left.brow.outer.y") == Knots{{0, 0.25}, {0.5, 0.5}, {1.5, 0.5}, {2, 0.25}});

    // Cut [1, 2] of both channels: later knots come 1 s earlier, and where the two sides of
    // the cut differ the channel jumps. The eye's blink (1.5–1.6 s) was inside: gone; the eye
    // was a third of the way shut at 1 s and open at 2 s.
    Animation cut;
    undoable(a, [&] { cut = cutSlice(a, reg, &p, {}, 1, 2); });
    CHECK(knots(a, "brow.left.y") == Knots{{0, 0}, {1, 0.5}, {2, 0}});
    CHECK(knots(a, "eye.left.open") == Knots{{0, 1}, {1, 1.0 + (0.0 - 1.0) * 1.0 / 1.5}, {1, 1}});
    CHECK(cut.find("eye.left.open") != nullptr);
    CHECK_THROWS_WITH(pasteSlice(a, reg, &p, Animation{}, 0, {}), Catch::Contains("nothing to paste"));
    CHECK_THROWS_WITH(copySlice(a, reg, {}, 2, 1), Catch::Contains("a slice runs from"));
}

TEST_CASE("score: label tracks are added, retimed, renamed and deleted, one undo step each") {
    AnimationDocument d(sample());
    std::size_t t = 0;
    undoable(d, [&] { t = addLabelTrack(d, "words"); });
    CHECK(addLabelTrack(d, "words") == 1);
    CHECK(d.labels()[1].name == "words 2");
    undoable(d, [&] { renameLabelTrack(d, 1, "phonemes"); });
    CHECK_THROWS_WITH(renameLabelTrack(d, 1, "words"), Catch::Contains("a label track named 'words' already"));
    LabelRef r;
    undoable(d, [&] { r = addLabel(d, t, {1, 1.5, "world"}); });
    undoable(d, [&] { r = addLabel(d, t, {0.2, 0.9, "hello"}); });
    CHECK(r == LabelRef{0, 0});
    // A drag of a label is one step, and it keeps the track in time order.
    r = setLabel(d, r, {1.5, 2.2, "hello"}, "drag label");
    r = setLabel(d, r, {1.6, 2.3, "hello"}, "drag label");
    CHECK(r == LabelRef{0, 1});
    CHECK(d.labels()[0].labels == std::vector<Label>{{1, 1.5, "world"}, {1.6, 2.3, "hello"}});
    setLabel(d, r, {1.7, 2.3, "hello"}, "drag label");
    CHECK(d.undoDescription() == "Retime label 'hello'");
    setLabel(d, r, {1.6, 2.2, "hello"}, "drag label");
    d.breakMerge();
    d.undo();
    CHECK(d.labels()[0].labels == std::vector<Label>{{0.2, 0.9, "hello"}, {1, 1.5, "world"}});
    d.redo();
    undoable(d, [&] { setLabel(d, {0, 0}, {1, 1.55, "World"}, ""); });
    CHECK(d.undoDescription() == "Rename label 'world' to 'World'");
    const std::string before = saved(d);
    CHECK_THROWS_WITH(setLabel(d, {0, 0}, {1, 0.5, "x"}, ""), Catch::Contains("would end before it starts"));
    CHECK_THROWS_WITH(addLabel(d, 5, {0, 1, "x"}), Catch::Contains("there is no label track 6 (there are 2)"));
    CHECK(saved(d) == before);
    undoable(d, [&] { deleteLabels(d, {{0, 1}, {0, 0}}); });
    CHECK(d.labels()[0].labels.empty());
    undoable(d, [&] { removeLabelTrack(d, 0); });
    CHECK(d.labels().size() == 1);
    undoable(d, [&] { d.setAudio("/tmp/speech.wav"); });
    CHECK(d.audio() == "/tmp/speech.wav");
}

TEST_CASE("score: a gesture's value is the decimal a pixel tells apart, written as the user meant it") {
    // A staff of 2 units over 38 pixels: 0.0526 a pixel, so hundredths.
    CHECK(roundToPixel(1.0899999999999999, 2.0 / 38) == 1.09);
    CHECK(formatNumber(roundToPixel(1.0899999999999999, 2.0 / 38)) == "1.09");
    CHECK(formatNumber(roundToPixel(0.68421052631, 2.0 / 38)) == "0.68");
    // A face at 1.33 screen pixels a unit: whole units; zoomed to 20×, hundredths.
    CHECK(roundToPixel(200.0375939849623, 1 / 1.33) == 200);
    CHECK(formatNumber(roundToPixel(200.0375939849623, 1 / 20.0)) == "200.04");
    // Zoomed far out (12 units a pixel): tens.
    CHECK(roundToPixel(187.3, 12) == 190);
    CHECK(roundToPixel(-0.333333, 0.004) == -0.333);
}

TEST_CASE("score: labels of one track never overlap: refused when edited, split into tracks when imported") {
    AnimationDocument d(sample());
    const std::size_t t = addLabelTrack(d, "words");
    addLabel(d, t, {1, 1.5, "world"});
    addLabel(d, t, {0.2, 0.9, "hello"});
    const std::string before = saved(d);
    CHECK_THROWS_WITH(addLabel(d, t, {1.2, 1.3, "x"}), Catch::Contains("label 'x' would overlap 'world' (1–1.5 s)"));
    CHECK_THROWS_WITH(addLabel(d, t, {0.5, 1.2, "x"}), Catch::Contains("would overlap 'hello'"));
    CHECK_THROWS_WITH(addLabel(d, t, {1.2, 1.2, "x"}), Catch::Contains("would overlap 'world'")); // a point inside a span
    CHECK_THROWS_WITH(setLabel(d, {t, 0}, {0.5, 1.1, "hello"}), Catch::Contains("label 'hello' would overlap 'world'"));
    CHECK(saved(d) == before);
    // Touching is following: 0.9 to 1 fits between them, and a point label at an end.
    addLabel(d, t, {0.9, 1, "big"});
    addLabel(d, t, {1.5, 1.5, "!"});
    CHECK(d.labels()[t].labels.size() == 4);
    // The room a label has is from the end of the one before to the start of the one after.
    const LabelTrack& track = d.labels()[t];
    CHECK(labelRoom(track, 0.95, 1) == std::pair{0.9, 1.0}); // "big" is label 1
    CHECK(labelRoom(track, 3) == std::pair{1.5, 1e300});
    CHECK(labelRoom(track, 0.1) == std::pair{0.0, 0.2});

    // A track read with overlaps (an older file): its labels can still be renamed and moved,
    // as long as no new overlap is made.
    AnimationDocument old(sample());
    old.replaceLabels({{"words", {{0, 1, "one"}, {0.5, 1.5, "two"}, {2, 3, "three"}}}}, "read");
    setLabel(old, {0, 0}, {0, 1, "One"});
    CHECK(old.labels()[0].labels[0].text == "One");
    setLabel(old, {0, 1}, {0.4, 1.4, "two"}); // still over "One", as it was
    CHECK_THROWS_WITH(setLabel(old, {0, 1}, {1.5, 2.5, "two"}), Catch::Contains("would overlap 'three'"));

    // Audacity allows overlapping labels: the ones that overlap go to a track of their own.
    const fs::path f = test::outputDir() / "overlapping.txt";
    test::writeFile(f, "0\t1\tone\n0.5\t1.5\ttwo\n1\t2\tthree\n1.2\t1.4\tfour\n");
    AnimationDocument e(AnimationFile{});
    // "one" and "three" follow one another; "two" overlaps both; "four" (1.2–1.4) overlaps
    // "three" and "two": three tracks.
    CHECK(importLabels(e, test::plugins(), f) == 3);
    REQUIRE(e.labels().size() == 3);
    CHECK(e.labels()[0].labels == std::vector<Label>{{0, 1, "one"}, {1, 2, "three"}});
    CHECK(e.labels()[1].labels == std::vector<Label>{{0.5, 1.5, "two"}});
    CHECK(e.labels()[2].labels == std::vector<Label>{{1.2, 1.4, "four"}});
    CHECK(e.labels()[1].name == e.labels()[0].name + " 2");
}

TEST_CASE("score: label tracks are imported from Rhubarb and Papagayo files and go out as Audacity labels") {
    REQUIRE(fs::exists(realdata)); // CI always has ../shared
    const Registry& reg = test::plugins();
    AnimationDocument d(sample());
    undoable(d, [&] { CHECK(importLabels(d, reg, realdata / "rhubarb-official-readme-examples/hi.tsv") == 1); });
    REQUIRE(d.labels().size() == 1);
    // hi.tsv: X at 0, D at 0.05, C at 0.27, B at 0.31, X at 0.43, X at 0.47.
    const auto& shapes = d.labels()[0].labels;
    REQUIRE(shapes.size() >= 5);
    CHECK(shapes[1].start == 0.05);
    CHECK(shapes[1].text == "D");
    CHECK(shapes[2].start == 0.27);
    CHECK(shapes[2].text == "C");
    // Papagayo: its phrases, words and phonemes tracks, named apart from what is there.
    const std::size_t n = importLabels(d, reg, realdata / "papagayo-pgo/example1.pgo");
    CHECK(n >= 1);
    CHECK(d.labels().size() == 1 + n);
    // A file of values without labels is refused, and changes nothing.
    const std::string before = saved(d);
    CHECK_THROWS_WITH(importLabels(d, reg, fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim"), Catch::Contains("has no labels"));
    CHECK(saved(d) == before);

    // Out as Audacity labels and back in through the Audacity importer: the same labels.
    const fs::path out = test::outputDir() / "score-labels.txt";
    exportAudacityLabels(d.labels()[0], out);
    CHECK(test::readFile(out).substr(0, 21) == "0\t0.05\tX\n0.05\t0.27\tD\n");
    AnimationDocument e(AnimationFile{});
    importLabels(e, reg, out);
    REQUIRE(e.labels().size() >= 1); // and the mouth shapes the importer reads into them
    CHECK(e.labels()[0].name == "labels");
    CHECK(e.labels()[0].labels == d.labels()[0].labels);
}

TEST_CASE("score: undo keeps only what a step changed, so a dense score is not copied per edit") {
    // 100 channels of a knot per frame at 30 fps for 10 minutes.
    AnimationFile f;
    for (int c = 0; c < 100; ++c) {
        Channel ch{"p" + std::to_string(c), {}};
        for (int k = 0; k < 18000; ++k) ch.knots.push_back({k / 30.0, 0.001 * (k % 100)});
        f.animation.channels.push_back(std::move(ch));
    }
    AnimationDocument d(std::move(f));
    // 200 single-knot edits on one channel: each step holds that channel only; undoing them
    // all gives the score back exactly.
    const Animation start = d.animation();
    for (int i = 0; i < 200; ++i) addKnot(d, nullptr, "p7", {i * 0.5 + 0.01, 1});
    CHECK(knots(d, "p7").size() == 18200);
    while (d.undo()) {
    }
    CHECK(d.animation() == start);
}
