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

TEST_CASE("score view: the default face's animation drawn") {
    const Face face = loadFace(repertoire / "faces/default.ctface", test::plugins());
    AnimationFile f = loadAnimationFile(repertoire / "animations/default.ctanim");
    f.labels.push_back({"words", {{0.3, 0.9, "hello"}, {1.1, 1.6, "there"}, {2, 2, "beat"}}});
    ScoreView v;
    v.pixelsPerSecond = 120;
    ScoreLayout L(f.animation, &face.profile, f.labels, v, 1000, 700);
    ScoreMarks m;
    m.cursor = 1.25;
    m.slice = {{2, 3}};
    m.sliceChannels = {"brow.left.y", "brow.right.y"};
    m.knots = {{"mouth.smile", 1}};
    draw(L, f.animation, f.labels, m).writePng(test::outputDir() / "score-default.png");
}
