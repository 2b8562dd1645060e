// The score's layout and drawing (host/score-view): pixels against times and values worked
// out by hand, what is under the pointer, and the drawing against a golden picture.
#include "test_support.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/score/score_layout.hpp>
#include <chartoon/score/score_painter.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
using namespace chartoon::score;
namespace fs = std::filesystem;

namespace {

const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";

RasterCanvas draw(const ScoreLayout& L, const Animation& a, const std::vector<LabelTrack>& labels, const ScoreMarks& m) {
    RasterCanvas c(L.width(), L.height());
    cairo_t* cr = cairo_create(c.surface());
    paintScore(cr, L, a, labels, m);
    cairo_destroy(cr);
    cairo_surface_flush(c.surface());
    return c;
}

} // namespace

TEST_CASE("score view: times and values to pixels and back, staves grouped in the face's order") {
    const Face face = loadFace(repertoire / "faces/default.ctface", test::plugins());
    Animation a;
    a.channels.push_back({"mouth.smile", {{0, 0}, {2, 1}}});
    a.channels.push_back({"nose.length", {{1, 3}}}); // not a parameter of the face
    ScoreView v;
    v.timeStart = 1;
    v.pixelsPerSecond = 50;
    ScoreLayout L(a, &face.profile, {}, v, 800, 600);
    // The staves begin right of the header column: x = 168 is 1 s, 50 pixels a second.
    CHECK(L.xAt(1) == 168);
    CHECK(L.xAt(3) == 268);
    CHECK(L.timeAt(193) == 1.5);
    // Groups in order of first appearance in the face: brows, eyes, mouth, cheeks; then the
    // channel the face lacks, ranged over its knots (at least −1…1).
    std::vector<std::string> groups;
    for (const auto& g : L.groups()) groups.push_back(g.group);
    CHECK(groups == std::vector<std::string>{"brows", "eyes", "mouth", "cheeks", "not in the face"});
    REQUIRE(L.staffList().size() == face.profile.size() + 1);
    const Staff& nose = L.staffList().back();
    CHECK_FALSE(nose.inFace);
    CHECK(nose.min == -1);
    CHECK(nose.max == 3);
    // Below the overview (18) and the ruler (30): the brows' bar (20), then 52-pixel staves,
    // each plotted 7 pixels in from its top and bottom: max at y + 7, min at y + 45.
    const Staff* brow = L.staffOf("brow.left.y");
    REQUIRE(brow);
    CHECK(brow->area.y == 18 + 30 + 20);
    CHECK(L.yAt(*brow, 1) == 68 + 7);
    CHECK(L.yAt(*brow, -1) == 68 + 45);
    CHECK(L.yAt(*brow, 0) == 68 + 26);
    CHECK(L.valueAt(*brow, 68 + 16.5) == 0.5);
    // Collapsing a group takes its staves away; soloing shows one.
    v.collapsedGroups = {"brows"};
    CHECK(ScoreLayout(a, &face.profile, {}, v, 800, 600).staffOf("brow.left.y") == nullptr);
    v.collapsedGroups.clear();
    v.solo = "mouth.smile";
    CHECK(ScoreLayout(a, &face.profile, {}, v, 800, 600).staffList().size() == 1);
}

TEST_CASE("score view: what is under the pointer: a knot, the later of two at one time, a label") {
    Profile p;
    p.add({"a", "", "g", -1, 0, 1, 0});
    Animation an;
    an.channels.push_back({"a", {{1, 0}, {2, 1}, {2, -1}}});
    std::vector<LabelTrack> labels{{"words", {{0.5, 1.5, "hello"}, {3, 3, "beat"}}}};
    ScoreView v;
    v.pixelsPerSecond = 100;
    ScoreLayout L(an, &p, labels, v, 800, 400);
    // The label row comes first (26 pixels), then the group bar, then the staff.
    REQUIRE(L.labelRows().size() == 1);
    const int labelY = L.labelRows()[0].area.y + 10;
    CHECK(L.labelAt(labels, static_cast<int>(L.xAt(1)), labelY) == core::LabelRef{0, 0});
    CHECK(L.labelAt(labels, static_cast<int>(L.xAt(3)) + 3, labelY) == core::LabelRef{0, 1}); // a point label is a few pixels wide
    CHECK_FALSE(L.labelAt(labels, static_cast<int>(L.xAt(2)), labelY));
    const Staff& s = *L.staffOf("a");
    const auto at = [&](double t, double val) { return L.knotAt(an, static_cast<int>(std::lround(L.xAt(t))), static_cast<int>(std::lround(L.yAt(s, val)))); };
    CHECK(at(1, 0) == core::KnotRef{"a", 0});
    CHECK(at(2, 1) == core::KnotRef{"a", 1});
    CHECK(at(2, -1) == core::KnotRef{"a", 2});
    CHECK_FALSE(at(1.5, 0.5)); // on the line, not on a knot
}

TEST_CASE("score view: the drawing of the default animation with a label track matches its golden") {
    const Face face = loadFace(repertoire / "faces/default.ctface", test::plugins());
    AnimationFile f = loadAnimationFile(repertoire / "animations/default.ctanim");
    f.labels.push_back({"words", {{0.3, 0.9, "hello"}, {1.1, 1.6, "there"}, {2, 2, "beat"}}});
    ScoreView v;
    v.pixelsPerSecond = 120;
    ScoreLayout L(f.animation, &face.profile, f.labels, v, 1000, 700, true);
    Waveform w;
    w.blockSeconds = 0.01;
    for (int i = 0; i < 300; ++i) w.peaks.push_back(static_cast<float>(0.5 + 0.5 * std::sin(i * 0.05)) * (i % 40 < 25 ? 1.0f : 0.1f));
    ScoreMarks m;
    m.cursor = 1.25;
    m.slice = {{2, 3}};
    m.sliceChannels = {"brow.left.y", "brow.right.y"};
    m.knots = {{"mouth.smile", 1}};
    m.labels = {{0, 1}};
    m.waveform = &w;
    const RasterCanvas shot = draw(L, f.animation, f.labels, m);
    const fs::path actual = test::outputDir() / "score-default.png", golden = fs::path(CHARTOON_GOLDEN_DIR) / "score-default.png";
    shot.writePng(actual);
    if (std::getenv("CHARTOON_UPDATE_GOLDENS")) {
        shot.writePng(golden);
        return;
    }
    REQUIRE(fs::exists(golden));
    const auto d = test::compareImages(shot, RasterCanvas::readPng(golden), 3, test::outputDir() / "score-default-diff.png");
    INFO("actual " << actual << ", the difference in " << test::outputDir() / "score-default-diff.png");
    CHECK_FALSE(d.sizeMismatch);
    CHECK(d.differing <= 20);
}

TEST_CASE("score view: the ruler's ticks fall on frames, at round seconds where they can") {
    // 25 fps, ticks 70 px apart: at 120 px/s 0.58 s is asked; 1 s (25 frames) is near enough.
    CHECK(score::rulerStep(120, 70, 25) == Approx(1));
    // At 217 px/s (5 s across a score) 0.32 s is asked; 0.5 s is 12.5 frames, 1 s too coarse:
    // 10 frames, 0.4 s.
    CHECK(score::rulerStep(217, 70, 25) == Approx(0.4));
    // At 700 px/s, 0.1 s is asked: 2.5 frames at 25 fps; 0.2 s (5 frames) is twice that, taken.
    CHECK(score::rulerStep(700, 70, 25) == Approx(0.2));
    // 30 fps, 0.32 s asked: 0.5 s is 15 frames.
    CHECK(score::rulerStep(217, 70, 30) == Approx(0.5));
    // Every step is a whole number of frames.
    for (double pps : {20.0, 50.0, 90.0, 130.0, 217.0, 400.0, 1000.0, 3000.0})
        for (double fps : {24.0, 25.0, 30.0, 60.0}) {
            const double frames = score::rulerStep(pps, 70, fps) * fps;
            CHECK(std::abs(frames - std::round(frames)) < 1e-6);
            CHECK(score::rulerStep(pps, 70, fps) * pps >= 70 - 1e-6); // never closer than asked
        }
    // Without a rate, round seconds.
    CHECK(score::rulerStep(217, 70, 0) == Approx(0.5));
}
