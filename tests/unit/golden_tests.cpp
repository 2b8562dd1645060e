// Rendering against golden PNGs, compared per channel with a small tolerance; a diff image
// is written beside the output on failure. CHARTOON_UPDATE_GOLDENS=1 rewrites the goldens.
#include "test_support.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <map>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

constexpr int channelTolerance = 3;
constexpr long differingPixelsAllowed = 25;

const Face& defaultFace() {
    static Face f = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    return f;
}

RasterCanvas render(const Face& face, const std::map<std::string, double>& set, int w, int h) {
    ParameterValues v(face.profile);
    for (const auto& [id, value] : set) v.set(id, value);
    RasterCanvas c(w, h);
    renderPose(pose(face, v), c, fitTransform(face.width, face.height, w, h), face.background);
    return c;
}

void checkGolden(const std::string& name, const RasterCanvas& actual) {
    fs::path golden = fs::path(CHARTOON_GOLDEN_DIR) / (name + ".png");
    fs::path out = test::outputDir() / "golden";
    fs::create_directories(out);
    actual.writePng(out / (name + ".png"));
    if (std::getenv("CHARTOON_UPDATE_GOLDENS")) {
        actual.writePng(golden);
        WARN("rewrote golden " << golden);
        return;
    }
    REQUIRE(fs::exists(golden));
    RasterCanvas expected = RasterCanvas::readPng(golden);
    auto diffFile = out / (name + "-diff.png");
    auto d = test::compareImages(actual, expected, channelTolerance, diffFile);
    INFO("golden " << golden << "; actual " << (out / (name + ".png")) << "; diff " << diffFile);
    REQUIRE_FALSE(d.sizeMismatch);
    INFO(d.differing << " pixels differ beyond " << channelTolerance << " (largest difference " << d.largest << ")");
    CHECK(d.differing <= differingPixelsAllowed);
}

} // namespace

TEST_CASE("golden: the default face at neutral") {
    checkGolden("default-neutral", render(defaultFace(), {}, 400, 500));
}

TEST_CASE("golden: the default face at the high ends") {
    checkGolden("default-max", render(defaultFace(),
                                      {{"brow.left.y", 1}, {"brow.right.y", 1}, {"brow.left.inner", 1}, {"brow.right.inner", 1},
                                       {"mouth.smile", 1}, {"mouth.open", 1}, {"cheeks.blush", 1}, {"gaze.x", 1}, {"gaze.y", 1}},
                                      400, 500));
}

TEST_CASE("golden: the default face at the low ends, scaled down") {
    checkGolden("default-min", render(defaultFace(),
                                      {{"brow.left.y", -1}, {"brow.right.y", -1}, {"brow.left.inner", -1}, {"brow.right.inner", -1},
                                       {"mouth.smile", -1}, {"eye.left.open", 0}, {"eye.right.open", 0}, {"gaze.x", -1}, {"gaze.y", -1}},
                                      200, 250));
}

TEST_CASE("golden: a spline run beside straight segments, an invisible segment and a letterboxed canvas") {
    Face face = test::faceFromText(test::faceXml("", R"(
  <component type="chartoon.polygon" id="g" smooth="1-2" invisible="4">
    <style filled="true" fill="#ffd080" stroke="#803000" stroke-width="4"/>
    <points>
      <point kind="frozen" x="20" y="170"/>
      <point kind="frozen" x="20" y="60"/>
      <point kind="frozen" x="100" y="20"/>
      <point kind="frozen" x="180" y="60"/>
      <point kind="frozen" x="180" y="170"/>
    </points>
  </component>
  <component type="chartoon.image" id="i" src="repertoire/images/flower.png">
    <points><point kind="frozen" x="70" y="80"/><point kind="frozen" x="130" y="140"/></points>
  </component>)"));
    checkGolden("contour-features", render(face, {}, 300, 200));
}

TEST_CASE("golden: faces assembled from repertoire features, at rest and in motion") {
    for (const char* name : {"round", "long"}) {
        Face face = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / (std::string(name) + ".ctface"), test::plugins());
        checkGolden(std::string(name) + "-neutral", render(face, {}, 200, 250));
        std::map<std::string, double> motion{{"mouth.smile", 1}, {"mouth.open", 0.7}, {"left.eye.open", 0}, {"right.gaze.x", 1}};
        if (face.profile.find("left.brow.arch")) motion["left.brow.arch"] = 1;
        if (face.profile.find("right.brow.inner.y")) motion["right.brow.inner.y"] = -1;
        if (face.profile.find("lip.upper.up")) motion["lip.upper.up"] = 1;
        checkGolden(std::string(name) + "-motion", render(face, motion, 200, 250));
    }
}

TEST_CASE("a control parameter moves only its part of the drawing, in its direction, within its range") {
    const Face& face = defaultFace();
    RasterCanvas neutral = render(face, {}, 400, 500);
    RasterCanvas raised = render(face, {{"brow.left.inner", 1}}, 400, 500);
    RasterCanvas beyond = render(face, {{"brow.left.inner", 5}}, 400, 500);
    // Where the pixels changed: only around the left brow's inner end (x 108–174, y ~175–210).
    Bounds changed;
    for (int y = 0; y < 500; ++y)
        for (int x = 0; x < 400; ++x)
            if (!(neutral.pixel(x, y) == raised.pixel(x, y))) changed.include(Point{double(x), double(y)});
    REQUIRE_FALSE(changed.empty());
    CHECK(changed.minX >= 100);
    CHECK(changed.maxX <= 182);
    CHECK(changed.minY >= 170);
    CHECK(changed.maxY <= 212);
    // Up, not down: the brow colour appears above the rest position of the inner end.
    CHECK(raised.pixel(174, 180) == Colour{0x4a, 0x2a, 0x18, 255});
    CHECK_FALSE(neutral.pixel(174, 180) == Colour{0x4a, 0x2a, 0x18, 255});
    // And no further than the range: 5 is clamped to the max, drawing the same.
    auto d = test::compareImages(beyond, raised, 0, {});
    CHECK(d.differing == 0);
}

TEST_CASE("a player's cached background plus the foreground equals the full render") {
    const Face& face = defaultFace();
    ParameterValues v(face.profile);
    v.set("mouth.open", 0.7);
    v.set("gaze.x", -0.5);
    RasterCanvas full(320, 400);
    renderPose(pose(face, v), full, fitTransform(face.width, face.height, 320, 400), face.background);
    FramePainter painter(face, 320, 400, face.background);
    RasterCanvas frame(320, 400);
    painter.paint(pose(face, v, false, true), frame);
    auto d = test::compareImages(frame, full, 1, test::outputDir() / "frame-painter-diff.png");
    CHECK(d.differing == 0);
}
