// SVG output parses as XML and holds the posed paths.
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/svg_renderer.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

#include <set>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

void collect(const XmlElement& e, const std::string& name, std::vector<const XmlElement*>& out) {
    if (e.name == name) out.push_back(&e);
    for (const auto& c : e.children) collect(c, name, out);
}

} // namespace

TEST_CASE("the default face as SVG: well-formed, sized, with every visible path and the image") {
    Face face = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    ParameterValues v(face.profile);
    v.set("mouth.open", 1);
    Pose p = pose(face, v);
    std::string svg = renderSvg(p, 400, 500, Affine{}, face.background);
    XmlDocument doc = readXmlText(svg, "default.svg");
    CHECK(doc.root.name == "svg");
    CHECK(*doc.root.attribute("width") == "400");
    CHECK(*doc.root.attribute("viewBox") == "0 0 400 500");

    std::vector<const XmlElement*> paths, images;
    collect(doc.root, "path", paths);
    collect(doc.root, "image", images);
    std::set<std::string> ds;
    for (const auto* e : paths) ds.insert(*e->attribute("d"));
    std::size_t expected = 0;
    for (const auto& pc : p.components) {
        if (!pc.visible) continue;
        for (const auto& d : pc.drawables) {
            if (d.kind == Drawable::Kind::Image) continue;
            if (d.style.filled) {
                ++expected;
                CHECK(ds.count(d.fill.toSvg()) == 1);
            }
            if (d.style.stroked()) {
                ++expected;
                CHECK(ds.count(d.outline().toSvg()) == 1);
            }
        }
    }
    CHECK(paths.size() == expected);
    REQUIRE(images.size() == 1);
    CHECK(images[0]->attribute("xlink:href")->rfind("data:image/png;base64,iVBORw0KGgo", 0) == 0);
    // The opened mouth's inside is drawn; at neutral it is hidden.
    const PosedComponent* inside = p.find("mouth.inside");
    CHECK(ds.count(inside->drawables[0].fill.toSvg()) == 1);
}

TEST_CASE("SVG transforms and opacity") {
    SvgRenderer r(100, 50, std::nullopt);
    r.save();
    r.transform(Affine::translation(5, 6));
    Path p;
    p.moveTo({0, 0});
    p.lineTo({1, 1});
    r.strokePath(p, Colour{255, 0, 0, 128}, 2, 0.5);
    r.restore();
    std::string s = r.finish();
    XmlDocument doc = readXmlText(s, "t.svg");
    std::vector<const XmlElement*> gs, paths;
    collect(doc.root, "g", gs);
    collect(doc.root, "path", paths);
    REQUIRE(gs.size() == 1);
    CHECK(*gs[0]->attribute("transform") == "matrix(1 0 0 1 5 6)");
    REQUIRE(paths.size() == 1);
    CHECK(*paths[0]->attribute("stroke") == "#ff0000");
    CHECK(std::stod(*paths[0]->attribute("stroke-opacity")) == Approx(128.0 / 255 * 0.5));
}
