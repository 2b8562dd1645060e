// Each contour component type posed at neutral and at its extremes, against hand-computed
// numbers.
#include "test_support.hpp"

#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

TEST_CASE("polyline: open path through its posed points") {
    Face face = test::faceFromText(test::faceXml(R"(<parameter id="a"/>)", R"(
  <component type="chartoon.polyline" id="l">
    <style stroke="#102030" stroke-width="4"/>
    <points>
      <point kind="frozen" x="10" y="10"/>
      <point kind="master" x="50" y="10"><y param="a" at-min="30" at-max="0"/></point>
      <point kind="frozen" x="90" y="10"/>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    const PosedComponent* pc = nullptr;
    Pose neutral = pose(face, v);
    pc = neutral.find("l");
    REQUIRE(pc->drawables.size() == 1);
    CHECK(pc->drawables[0].outline().toSvg() == "M 10 10 L 50 10 L 90 10");
    CHECK_FALSE(pc->drawables[0].style.filled);
    CHECK(pc->drawables[0].style.stroke == Colour{0x10, 0x20, 0x30, 255});
    v.set("a", 1);
    Pose up = pose(face, v);
    CHECK(up.find("l")->drawables[0].outline().toSvg() == "M 10 10 L 50 0 L 90 10");
    v.set("a", -1);
    Pose down = pose(face, v);
    CHECK(down.find("l")->drawables[0].outline().toSvg() == "M 10 10 L 50 30 L 90 10");
}

TEST_CASE("polygon: closed, filled by default, bounds follow the control point") {
    Face face = test::faceFromText(test::faceXml(R"(<parameter id="a" min="0" neutral="0" max="1"/>)", R"(
  <component type="chartoon.polygon" id="g">
    <points>
      <point kind="frozen" x="0" y="0"/>
      <point kind="frozen" x="40" y="0"/>
      <point kind="master" x="20" y="30"><y param="a" at-min="30" at-max="90"/></point>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    Pose p0 = pose(face, v);
    const Drawable& d = p0.find("g")->drawables[0];
    CHECK(d.style.filled);
    CHECK(d.fill.toSvg() == "M 0 0 L 40 0 L 20 30 L 0 0 Z");
    CHECK(p0.find("g")->bounds().maxY == 30);
    v.set("a", 1);
    CHECK(pose(face, v).find("g")->bounds().maxY == 90);
    v.set("a", 0.5);
    CHECK(pose(face, v).find("g")->bounds().maxY == 60);
}

TEST_CASE("ellipse: centre and two radius points, a radius point opens and closes it") {
    Face face = test::faceFromText(test::faceXml(R"(<parameter id="open" min="0" neutral="1" max="1"/>)", R"(
  <component type="chartoon.ellipse" id="e">
    <points>
      <point kind="frozen" x="100" y="100"/>
      <point kind="frozen" x="130" y="100"/>
      <point kind="master" x="100" y="80"><y param="open" at-min="99" at-max="80"/></point>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    Bounds b = pose(face, v).find("e")->bounds();
    CHECK(b.minX == Approx(70));
    CHECK(b.maxX == Approx(130));
    CHECK(b.minY == Approx(80));
    CHECK(b.maxY == Approx(120));
    v.set("open", 0);
    Bounds closed = pose(face, v).find("e")->bounds();
    CHECK(closed.minY == Approx(99));
    CHECK(closed.maxY == Approx(101));
    CHECK(closed.width() == Approx(60));
    v.set("open", 0.5);
    Bounds half = pose(face, v).find("e")->bounds();
    CHECK(half.height() == Approx(2 * 10.5)); // ry = 20 - 9.5
}

TEST_CASE("ellipse: the first radius point sets the rotation") {
    Face face = test::faceFromText(test::faceXml("", R"(
  <component type="chartoon.ellipse" id="e">
    <points>
      <point kind="frozen" x="0" y="0"/>
      <point kind="frozen" x="0" y="50"/>
      <point kind="frozen" x="10" y="0"/>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    Pose p = pose(face, v);
    Bounds b = p.find("e")->bounds();
    CHECK(b.height() == Approx(100)); // the long axis is now vertical
    CHECK(b.width() == Approx(20));
    const Path& path = p.find("e")->drawables[0].fill;
    CHECK(path.fillContains({0, 45}));
    CHECK_FALSE(path.fillContains({15, 0}));
}

TEST_CASE("image: stretched into the rectangle of its points") {
    Face face = test::faceFromText(test::faceXml(R"(<parameter id="w" min="0" neutral="0" max="1"/>)", R"(
  <component type="chartoon.image" id="i" src="repertoire/images/flower.png">
    <points>
      <point kind="frozen" x="10" y="20"/>
      <point kind="master" x="58" y="68"><x param="w" at-min="58" at-max="106"/></point>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    Pose p = pose(face, v);
    const Drawable& d = p.find("i")->drawables[0];
    REQUIRE(d.kind == Drawable::Kind::Image);
    REQUIRE(d.image);
    CHECK(d.image->width() == 96);
    CHECK(d.imageToDrawing.a == Approx(0.5)); // 48 px wide for 96 pixels
    CHECK(d.imageToDrawing.d == Approx(0.5));
    CHECK(d.imageToDrawing.e == 10);
    CHECK(d.imageToDrawing.f == 20);
    v.set("w", 1);
    const Drawable& wide = pose(face, v).find("i")->drawables[0];
    CHECK(wide.imageToDrawing.a == Approx(1.0)); // 96 px wide
    CHECK(wide.imageToDrawing.d == Approx(0.5));
    Bounds b = pose(face, v).find("i")->bounds();
    CHECK(b.maxX == Approx(106));
    CHECK(b.maxY == Approx(68));
}

TEST_CASE("image: three points make a parallelogram") {
    Face face = test::faceFromText(test::faceXml("", R"(
  <component type="chartoon.image" id="i" src="repertoire/images/flower.png">
    <points>
      <point kind="frozen" x="0" y="0"/>
      <point kind="frozen" x="96" y="96"/>
      <point kind="frozen" x="-96" y="96"/>
    </points>
  </component>)"));
    ParameterValues v(face.profile);
    const Affine& m = pose(face, v).find("i")->drawables[0].imageToDrawing;
    Point corner = m.apply({96, 96});
    CHECK(corner.x == Approx(0));
    CHECK(corner.y == Approx(192));
}

TEST_CASE("image: JPEG and GIF decode too") {
    for (const char* file : {"images/flower.jpg", "images/flower.gif"}) {
        auto img = RasterImage::load(std::filesystem::path(CHARTOON_TEST_DATA_DIR) / file);
        CHECK(img->width() == 96);
        CHECK(img->height() == 96);
        // The middle of the flower is yellow in every format.
        std::uint32_t px = img->pixels()[48 * 96 + 48];
        CHECK(((px >> 16) & 255) > 200);
        CHECK(((px >> 8) & 255) > 150);
        CHECK((px & 255) < 120);
    }
}
