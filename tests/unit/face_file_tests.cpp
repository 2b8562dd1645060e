// .ctface and .ctprofile: lossless round trips, profiles, atomic saves, image paths.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

fs::path defaultFace() { return fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface"; }

void requireSameDocument(const Face& a, const Face& b) {
    CHECK(a.name == b.name);
    CHECK(a.width == b.width);
    CHECK(a.height == b.height);
    CHECK(a.background == b.background);
    CHECK(a.profile == b.profile);
    REQUIRE(a.components().size() == b.components().size());
    for (std::size_t i = 0; i < a.components().size(); ++i) {
        const Component& x = *a.components()[i];
        const Component& y = *b.components()[i];
        INFO("component " << x.id);
        CHECK(x.id == y.id);
        CHECK(x.typeId() == y.typeId());
        CHECK(x.layer == y.layer);
        CHECK(x.style == y.style);
        CHECK(x.points == y.points);
        CHECK(x.behaviours == y.behaviours);
        for (const char* key : {"smooth", "invisible"}) CHECK(x.property(key) == y.property(key));
    }
}

} // namespace

TEST_CASE("load, save, load is lossless for every repertoire face") {
    for (const auto& entry : fs::directory_iterator(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces")) {
        if (entry.path().extension() != ".ctface") continue;
        INFO(entry.path());
        Face first = loadFace(entry.path(), test::plugins());
        // Saved into another folder, so relative image paths must be rewritten.
        auto out = test::outputDir() / "roundtrip" / entry.path().filename();
        fs::create_directories(out.parent_path());
        saveFace(first, out);
        Face second = loadFace(out, test::plugins());
        requireSameDocument(first, second);
        // And saving again gives the same bytes.
        auto again = out;
        again.replace_extension(".again.ctface");
        saveFace(second, again);
        CHECK(test::readFile(out) == test::readFile(again));
    }
}

TEST_CASE("a round trip keeps every field of every point and behaviour") {
    std::string xml = test::faceXml(R"(<parameter id="a" label="A" group="g" min="-2" neutral="0.5" max="3" step="0.25"/>)", R"(
  <component type="chartoon.polygon" id="c" layer="fg7" smooth="0-1" invisible="2">
    <style filled="false" fill="#01020380" stroke="#a0b0c0" stroke-width="2.5" opacity="0.5"/>
    <points>
      <point id="m" kind="master" x="1.125" y="2" label="the master" step="0.5">
        <x param="a" at-min="-3" at-max="4"/>
      </point>
      <point kind="slave" master="m" x="10" y="0"/>
      <point id="fx" kind="fixed" x="5" y="5"/>
    </points>
    <behaviours>
      <translate axis="y" param="a" at-min="1" at-max="-1"/>
      <scale axis="x" param="a" at-min="0.5" at-max="2"/>
      <anchor x="3" y="4"/>
      <visible param="a" from="-1" to="1"/>
    </behaviours>
  </component>)");
    Face a = test::faceFromText(xml);
    std::string saved = writeXmlText(faceToXml(a, CHARTOON_SOURCE_DIR));
    Face b = test::faceFromText(saved);
    requireSameDocument(a, b);
    CHECK(writeXmlText(faceToXml(b, CHARTOON_SOURCE_DIR)) == saved);
    const Component& c = *b.find("c");
    CHECK(c.points[0].label == "the master");
    CHECK(c.points[0].step == 0.5);
    CHECK(c.style.fill.a == 0x80);
    CHECK(c.layer.toString() == "fg7");
}

TEST_CASE("profiles are written and read back") {
    Face face = loadFace(defaultFace(), test::plugins());
    auto file = test::outputDir() / "default.ctprofile";
    saveProfile(face.profile, face.name, file);
    Profile back = loadProfile(file);
    CHECK(back == face.profile);
    CHECK(back.find("mouth.open")->min == 0);
    CHECK(back.find("cheeks.blush")->step == 0.25);
}

TEST_CASE("a face is deep-copied, the copy is independent") {
    Face face = loadFace(defaultFace(), test::plugins());
    Face copy = face;
    copy.find("head")->style.fill = Colour{1, 2, 3, 255};
    CHECK(face.find("head")->style.fill != Colour{1, 2, 3, 255});
    ParameterValues v(copy.profile);
    CHECK(pose(copy, v).components.size() == face.components().size());
}

TEST_CASE("saving over a file replaces it atomically and keeps nothing else") {
    Face face = loadFace(defaultFace(), test::plugins());
    auto dir = test::outputDir() / "atomic-face";
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto file = dir / "f.ctface";
    test::writeFile(file, "old contents");
    saveFace(face, file);
    CHECK(test::readFile(file).find("<chartoon-face") != std::string::npos);
    int n = 0;
    for (auto& e : fs::directory_iterator(dir)) (void)e, ++n;
    CHECK(n == 1);
}

TEST_CASE("a face whose image file is missing loads, warns with the image's line and keeps the reference") {
    const fs::path file = fs::path(CHARTOON_SOURCE_DIR) / "tests/data/missing-image.ctface";
    Diagnostics warnings;
    Face f = loadFace(file, test::plugins(), &warnings);
    REQUIRE(warnings.warnings().size() == 1);
    const Error& w = warnings.warnings()[0];
    CHECK(w.file() == file.string());
    CHECK(w.line() == 6);
    CHECK_THAT(w.message(), Catch::StartsWith("component 'pic': image 'no-such-picture.png' is missing"));
    // Posed, it is a placeholder: a filled frame where the picture would be.
    ParameterValues v(f.profile);
    const Pose p = pose(f, v);
    REQUIRE(p.find("pic"));
    REQUIRE(p.find("pic")->drawables.size() == 1);
    CHECK(p.find("pic")->drawables[0].kind == Drawable::Kind::Shape);
    // Written back, it still names the file.
    CHECK_THAT(writeXmlText(faceToXml(f, file.parent_path())), Catch::Contains("src=\"no-such-picture.png\""));
}
