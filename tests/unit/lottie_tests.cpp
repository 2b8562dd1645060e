// The Lottie exporter: every repertoire animation exported through the registry, played with
// rlottie and compared frame by frame with CharToon's own Cairo drawing; paths that change
// topology, sheared images, the JSON's structure, and a target that cannot be written.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/renderer.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <rlottie.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <set>

using namespace chartoon;
using namespace chartoon::player;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// How far a frame rlottie drew is from the one Cairo drew. Both antialias, differently, so
// edges differ by up to a full step where a line crosses a pixel; what matters is area.
struct Measured {
    int largest = 0;      // the largest difference of any channel (premultiplied ARGB)
    double over16 = 0;    // share of pixels with a channel more than 16 apart
    double over48 = 0;    // … more than 48 apart
    long solid16 = 0;     // pixels more than 16 apart whose 8 neighbours are too: an area, not an edge
    long solid48 = 0;     // … more than 48 apart
};

// What a frame may differ by. An antialiased edge gives a thin seam of differing pixels,
// never a block; a missing part, a wrong colour or a misplaced shape gives blocks of 3×3
// pixels that all differ ("solid"), which no frame may have. The shares bound the seams, at
// three to four times what the repertoire measures (default, at 320×300: at most 0.30 % of
// the pixels over 16 and 0.06 % over 48 — the flower, see below — in its worst frame; long
// and round: 0.10 % and 0.12 % over 16, none over 48). The test "the comparison sees a
// missing component and a wrong colour" checks that these limits catch both.
struct Limits {
    double over16 = 0.01, over48 = 0.0025;
    long solid16 = 0, solid48 = 0;
};
// rlottie samples pictures nearest-neighbour where Cairo filters them (CAIRO_FILTER_GOOD), so a
// scaled or sheared picture's inside differs pixel by pixel: measured at most 1.9 % over 16,
// 0.49 % over 48 and 3 solid pixels over 16, never a solid block over 48. Pictures that are
// missing or misplaced by a few pixels still make solid blocks over 48.
constexpr Limits pictureLimits{0.03, 0.01, 10, 0};

Measured measure(const RasterCanvas& a, const RasterCanvas& b) {
    Measured m;
    const test::ImageDifference d16 = test::compareImages(a, b, 16, {}), d48 = test::compareImages(a, b, 48, {});
    REQUIRE_FALSE(d16.sizeMismatch);
    const int w = a.width(), h = a.height();
    const double total = static_cast<double>(w) * h;
    m.largest = d16.largest;
    m.over16 = static_cast<double>(d16.differing) / total;
    m.over48 = static_cast<double>(d48.differing) / total;
    // The blocks: each pixel's largest channel difference, then the least of it over 3×3.
    std::vector<int> worst(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    auto at = [&](int x, int y) -> int& { return worst[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]; };
    for (int y = 0; y < h; ++y) {
        const unsigned char* ra = a.data() + static_cast<std::ptrdiff_t>(y) * a.stride();
        const unsigned char* rb = b.data() + static_cast<std::ptrdiff_t>(y) * b.stride();
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) at(x, y) = std::max(at(x, y), std::abs(ra[x * 4 + c] - rb[x * 4 + c]));
    }
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            int least = 255;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) least = std::min(least, at(x + dx, y + dy));
            m.solid16 += least > 16;
            m.solid48 += least > 48;
        }
    return m;
}

bool withinLimits(const Measured& m, const Limits& l = {}) {
    return m.over16 <= l.over16 && m.over48 <= l.over48 && m.solid16 <= l.solid16 && m.solid48 <= l.solid48;
}

std::string describe(const Measured& m) {
    return "largest " + std::to_string(m.largest) + ", >16: " + std::to_string(m.over16 * 100) + " %, >48: " +
           std::to_string(m.over48 * 100) + " %, solid >16: " + std::to_string(m.solid16) + " px, solid >48: " + std::to_string(m.solid48) + " px";
}

std::unique_ptr<rlottie::Animation> loadLottie(const fs::path& file) {
    static int loaded = 0;
    // No cache: files of one name are written again by other tests.
    auto a = rlottie::Animation::loadFromData(test::readFile(file), file.string() + "#" + std::to_string(loaded++), "", false);
    REQUIRE(a);
    return a;
}

// rlottie draws premultiplied ARGB32, as Cairo's image surfaces hold it.
RasterCanvas play(rlottie::Animation& a, std::size_t frame, int w, int h) {
    RasterCanvas c(w, h);
    std::memset(c.data(), 0, static_cast<std::size_t>(c.stride()) * static_cast<std::size_t>(h));
    rlottie::Surface s(reinterpret_cast<std::uint32_t*>(c.data()), static_cast<std::size_t>(w), static_cast<std::size_t>(h),
                       static_cast<std::size_t>(c.stride()));
    a.renderSync(frame, s);
    c.markDirty();
    return c;
}

RasterCanvas draw(const Pose& p, int w, int h, const Affine& view, std::optional<Colour> background) {
    RasterCanvas c(w, h);
    renderPose(p, c, view, background);
    return c;
}

// Writes both frames and their difference beside the test's output, for a failing frame.
void keep(const std::string& name, const RasterCanvas& lottie, const RasterCanvas& cairo) {
    const fs::path dir = test::outputDir() / "lottie";
    fs::create_directories(dir);
    lottie.writePng(dir / (name + "-lottie.png"));
    cairo.writePng(dir / (name + "-cairo.png"));
    test::compareImages(lottie, cairo, 48, dir / (name + "-diff.png"));
}

struct Repertoire {
    std::string name;
    Face face;
    Animation animation;
};

std::vector<Repertoire>& repertoire() {
    static std::vector<Repertoire> all = [] {
        std::vector<Repertoire> r;
        const fs::path root = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(root / "animations"))
            if (e.path().extension() == ".ctanim") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            const std::string name = f.stem().string();
            r.push_back({name, loadFace(root / "faces" / (name + ".ctface"), test::plugins()), loadAnimation(f)});
        }
        return r;
    }();
    return all;
}

ExportOptions options(const Face& face) {
    ExportOptions o;
    o.width = 320; // not the face's proportions: the view scales and centres
    o.height = 300;
    o.fps = 25;
    o.background = face.background;
    return o;
}

fs::path exportLottie(const Repertoire& r) {
    const fs::path dir = test::outputDir() / "lottie";
    fs::create_directories(dir);
    const fs::path file = dir / (r.name + ".json");
    fs::remove(file);
    ExportSummary s = exportToFile(test::plugins(), r.face, AnimationSource(r.animation), options(r.face), file);
    CHECK(s.written == file.string());
    REQUIRE(fs::exists(file));
    return file;
}

// The exporter opened directly, fed hand-made poses: for what no repertoire face does.
fs::path exportPoses(const std::string& name, const std::vector<Pose>& poses, int w, int h, const Affine& view,
                     std::optional<Colour> background) {
    const ExporterType* type = test::plugins().exporterType("lottie.json");
    REQUIRE(type);
    const fs::path dir = test::outputDir() / "lottie";
    fs::create_directories(dir);
    const fs::path file = dir / (name + ".json");
    fs::remove(file);
    ExportFormat f;
    f.width = w;
    f.height = h;
    f.fps = 10;
    f.frames = poses.size();
    f.view = view;
    f.background = background;
    auto writer = type->open(file, f);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        ExportFrame frame;
        frame.index = i;
        frame.time = static_cast<double>(i) / f.fps;
        frame.pose = &poses[i];
        writer->write(frame, writer->prepare(frame));
    }
    writer->finish();
    return file;
}

void compareFrames(const std::string& name, rlottie::Animation& a, const std::vector<Pose>& poses, int w, int h, const Affine& view,
                   std::optional<Colour> background, const Limits& limits = {}) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
        INFO(name << " frame " << i);
        RasterCanvas lottie = play(a, i, w, h);
        RasterCanvas cairo = draw(poses[i], w, h, view, background);
        const Measured m = measure(lottie, cairo);
        INFO(describe(m));
        if (!withinLimits(m, limits)) keep(name + "-" + std::to_string(i), lottie, cairo);
        CHECK(withinLimits(m, limits));
    }
}

Drawable shape(Path fill, Colour fillColour, Colour stroke, double width, double opacity = 1) {
    Drawable d;
    d.fill = std::move(fill);
    d.strokeIsFill = true;
    d.style.filled = true;
    d.style.fill = fillColour;
    d.style.stroke = stroke;
    d.style.strokeWidth = width;
    d.style.opacity = opacity;
    return d;
}

Path polygon(std::initializer_list<Point> pts) {
    Path p;
    bool first = true;
    for (Point q : pts) {
        if (first) p.moveTo(q);
        else p.lineTo(q);
        first = false;
    }
    p.close();
    return p;
}

// A circle of four cubics that ends where it starts, then closes (as ellipses are posed).
Path circle(Point c, double r) {
    const double k = 0.5522847498 * r;
    Path p;
    p.moveTo({c.x + r, c.y});
    p.cubicTo({c.x + r, c.y + k}, {c.x + k, c.y + r}, {c.x, c.y + r});
    p.cubicTo({c.x - k, c.y + r}, {c.x - r, c.y + k}, {c.x - r, c.y});
    p.cubicTo({c.x - r, c.y - k}, {c.x - k, c.y - r}, {c.x, c.y - r});
    p.cubicTo({c.x + k, c.y - r}, {c.x + r, c.y - k}, {c.x + r, c.y});
    p.close();
    return p;
}

const json& member(const json& o, const char* key) {
    INFO("key " << key);
    REQUIRE(o.is_object());
    if (!o.contains(key)) FAIL("no '" << key << "' in " << o.dump().substr(0, 300));
    return o.at(key);
}

// An animatable property: {a: 0, k: value} or {a: 1, k: [hold keyframes at rising frames]}.
void checkProperty(const json& p, double op, const std::function<void(const json&)>& value) {
    const json& a = member(p, "a");
    const json& k = member(p, "k");
    if (a == 0) {
        value(k);
        return;
    }
    REQUIRE(a == 1);
    REQUIRE(k.is_array());
    REQUIRE(k.size() >= 2);
    double last = -1;
    for (const json& key : k) {
        const double t = member(key, "t").get<double>();
        CHECK(t > last);
        CHECK(t < op);
        last = t;
        CHECK(member(key, "h") == 1);
        value(member(key, "s"));
    }
}

void checkShape(const json& s) {
    // A keyframe's value is the shape wrapped in an array.
    const json& shape = s.is_array() ? s.at(0) : s;
    const auto n = member(shape, "v").size();
    CHECK(n >= 1);
    CHECK(member(shape, "i").size() == n);
    CHECK(member(shape, "o").size() == n);
    CHECK(member(shape, "c").is_boolean());
    for (const char* key : {"i", "o", "v"})
        for (const json& pt : shape.at(key)) CHECK((pt.is_array() && pt.size() == 2 && pt[0].is_number() && pt[1].is_number()));
}

void checkNumber(const json& v, double lo, double hi) {
    const json& x = v.is_array() ? v.at(0) : v;
    REQUIRE(x.is_number());
    CHECK(x.get<double>() >= lo);
    CHECK(x.get<double>() <= hi);
}

void checkColour(const json& v) {
    REQUIRE(v.is_array());
    REQUIRE(v.size() == 4);
    for (const json& c : v) checkNumber(c, 0, 1);
}

struct Counts {
    int shapeLayers = 0, imageLayers = 0, solidLayers = 0, nullLayers = 0, groups = 0, fills = 0, strokes = 0, paths = 0;
};

void checkGroup(const json& g, double op, Counts& n) {
    CHECK(member(g, "ty") == "gr");
    const json& items = member(g, "it");
    REQUIRE(items.is_array());
    REQUIRE(items.size() >= 3); // at least a path, a paint and the transform
    CHECK(items.back().at("ty") == "tr");
    ++n.groups;
    for (const json& it : items) {
        const std::string ty = member(it, "ty");
        if (ty == "sh") {
            ++n.paths;
            checkProperty(member(it, "ks"), op, checkShape);
        } else if (ty == "fl") {
            ++n.fills;
            checkProperty(member(it, "c"), op, checkColour);
            checkProperty(member(it, "o"), op, [](const json& v) { checkNumber(v, 0, 100); });
            CHECK(member(it, "r") == 2); // even-odd, as Cairo fills
        } else if (ty == "st") {
            ++n.strokes;
            checkProperty(member(it, "c"), op, checkColour);
            checkProperty(member(it, "o"), op, [](const json& v) { checkNumber(v, 0, 100); });
            checkProperty(member(it, "w"), op, [](const json& v) { checkNumber(v, 0, 1000); });
            CHECK(member(it, "lc") == 2); // round, as Cairo strokes
            CHECK(member(it, "lj") == 2);
        } else if (ty == "tr") {
            for (const char* key : {"p", "a", "s", "r", "o"}) member(it, key);
        } else {
            FAIL("unexpected shape item " << ty);
        }
    }
}

// What lottie-web and rlottie need of a document, and nothing the exporter does not write.
Counts checkDocument(const json& d, int w, int h, double fps, std::size_t frames) {
    Counts n;
    CHECK(member(d, "v").is_string());
    CHECK(member(d, "fr").get<double>() == Approx(fps));
    CHECK(member(d, "ip") == 0);
    const double op = member(d, "op").get<double>();
    CHECK(op == static_cast<double>(frames));
    CHECK(member(d, "w") == w);
    CHECK(member(d, "h") == h);
    std::set<std::string> assetIds;
    for (const json& a : member(d, "assets")) {
        assetIds.insert(member(a, "id").get<std::string>());
        CHECK(member(a, "e") == 1);
        CHECK(member(a, "p").get<std::string>().rfind("data:image/png;base64,iVBORw0KGgo", 0) == 0);
        CHECK(member(a, "w").get<int>() > 0);
        CHECK(member(a, "h").get<int>() > 0);
    }
    std::set<int> inds, parents;
    const json& layers = member(d, "layers");
    REQUIRE(layers.is_array());
    for (const json& l : layers) {
        CHECK(inds.insert(member(l, "ind").get<int>()).second);
        CHECK(member(l, "ddd") == 0);
        CHECK(member(l, "ip") == 0);
        CHECK(member(l, "op") == op);
        CHECK(member(l, "st") == 0);
        CHECK(member(l, "sr") == 1);
        CHECK(member(l, "nm").is_string());
        const json& ks = member(l, "ks");
        for (const char* key : {"o", "r", "p", "a", "s"}) member(ks, key);
        checkProperty(ks.at("o"), op, [](const json& v) { checkNumber(v, 0, 100); });
        if (l.contains("parent")) parents.insert(l.at("parent").get<int>());
        const int ty = member(l, "ty");
        if (ty == 4) {
            ++n.shapeLayers;
            const json& shapes = member(l, "shapes");
            REQUIRE(shapes.is_array());
            CHECK(!shapes.empty());
            for (const json& g : shapes) checkGroup(g, op, n);
        } else if (ty == 2) {
            ++n.imageLayers;
            CHECK(assetIds.count(member(l, "refId").get<std::string>()) == 1);
        } else if (ty == 1) {
            ++n.solidLayers;
            CHECK(member(l, "sc").get<std::string>().size() == 7);
            CHECK(member(l, "sw") == w);
            CHECK(member(l, "sh") == h);
        } else if (ty == 3) {
            ++n.nullLayers;
        } else {
            FAIL("unexpected layer type " << ty);
        }
    }
    for (int p : parents) CHECK(inds.count(p) == 1);
    return n;
}

} // namespace

TEST_CASE("every repertoire animation plays in rlottie as CharToon draws it", "[slow]") {
    REQUIRE(repertoire().size() >= 3);
    for (const Repertoire& r : repertoire()) {
        INFO(r.name);
        const ExportOptions o = options(r.face);
        const fs::path file = exportLottie(r);
        auto a = loadLottie(file);
        const std::size_t frames = frameCount(0, r.animation.duration(), o.fps);
        CHECK(a->totalFrame() == frames);
        CHECK(a->frameRate() == Approx(o.fps));
        std::size_t w = 0, h = 0;
        a->size(w, h);
        CHECK(w == static_cast<std::size_t>(o.width));
        CHECK(h == static_cast<std::size_t>(o.height));

        // Every frame: rlottie against Cairo, as the pose of that frame's time.
        const Affine view = fitTransform(r.face.width, r.face.height, o.width, o.height);
        AnimationSource src(r.animation);
        Measured worst;
        std::size_t failing = 0;
        for (std::size_t i = 0; i < frames; ++i) {
            ParameterValues v(r.face.profile);
            src.valuesAt(static_cast<double>(i) / o.fps, v);
            RasterCanvas cairo = draw(pose(r.face, v), o.width, o.height, view, o.background);
            RasterCanvas lottie = play(*a, i, o.width, o.height);
            const Measured m = measure(lottie, cairo);
            worst.largest = std::max(worst.largest, m.largest);
            worst.over16 = std::max(worst.over16, m.over16);
            worst.over48 = std::max(worst.over48, m.over48);
            worst.solid16 = std::max(worst.solid16, m.solid16);
            worst.solid48 = std::max(worst.solid48, m.solid48);
            if (!withinLimits(m) && failing++ < 3) keep(r.name + "-" + std::to_string(i), lottie, cairo);
        }
        // Shown when a check fails; the numbers in the comment at Limits are these.
        INFO(r.name << ": " << frames << " frames, worst frame: " << describe(worst));
        CHECK(failing == 0);
        CHECK(withinLimits(worst));
    }
}

TEST_CASE("the comparison sees a missing component and a wrong colour") {
    // The limits above must not let through what a broken export would look like.
    const Repertoire& r = repertoire().front();
    REQUIRE(r.name == "default");
    const ExportOptions o = options(r.face);
    auto a = loadLottie(exportLottie(r));
    const Affine view = fitTransform(r.face.width, r.face.height, o.width, o.height);
    ParameterValues v(r.face.profile);
    AnimationSource(r.animation).valuesAt(0, v);
    const RasterCanvas lottie = play(*a, 0, o.width, o.height);
    CHECK(withinLimits(measure(lottie, draw(pose(r.face, v), o.width, o.height, view, o.background))));

    for (const char* id : {"pupil.left", "glint.right", "brow.left", "nose"}) {
        INFO("without " << id);
        Pose p = pose(r.face, v);
        auto it = std::find_if(p.components.begin(), p.components.end(), [&](const PosedComponent& c) { return c.component->id == id; });
        REQUIRE(it != p.components.end());
        REQUIRE(it->visible);
        it->visible = false;
        const Measured m = measure(lottie, draw(p, o.width, o.height, view, o.background));
        INFO(describe(m));
        CHECK_FALSE(withinLimits(m));
    }
    for (const char* id : {"hair", "shirt", "pupil.left"}) {
        INFO("another colour for " << id);
        Pose p = pose(r.face, v);
        auto it = std::find_if(p.components.begin(), p.components.end(), [&](const PosedComponent& c) { return c.component->id == id; });
        REQUIRE(it != p.components.end());
        for (Drawable& d : it->drawables) {
            Colour& c = d.style.fill;
            c.r = static_cast<std::uint8_t>(c.r < 128 ? c.r + 60 : c.r - 60);
        }
        const Measured m = measure(lottie, draw(p, o.width, o.height, view, o.background));
        INFO(describe(m));
        CHECK_FALSE(withinLimits(m));
    }
}

TEST_CASE("the Lottie file has the structure players need") {
    for (const Repertoire& r : repertoire()) {
        INFO(r.name);
        const ExportOptions o = options(r.face);
        const json d = json::parse(test::readFile(exportLottie(r)));
        Counts n = checkDocument(d, o.width, o.height, o.fps, frameCount(0, r.animation.duration(), o.fps));
        CHECK(n.solidLayers == 1); // the background
        CHECK(n.shapeLayers > 5);
        CHECK(n.fills > 5);
        CHECK(n.strokes > 5);
        // Something moves: paths have keyframes.
        CHECK_THAT(d.dump(), Catch::Contains("\"h\":1"));
        if (r.name == "default") {
            CHECK(n.imageLayers == 1); // the flower
            CHECK(d.at("assets").size() == 1);
        }
    }
}

TEST_CASE("paths that change topology, open and closed, with holes, play frame by frame") {
    // One drawable whose path is a triangle, then a square with a square hole (two contours,
    // even-odd), then a circle of cubics, then gone, then the triangle again; a stroke-only
    // open curve beside it that gains a second piece; one half transparent.
    const Colour red{220, 40, 40, 255}, dark{30, 30, 60, 255}, green{40, 160, 80, 255};
    auto frame = [&](int step) {
        Pose p;
        PosedComponent& c = p.components.emplace_back();
        Path fill;
        if (step == 0 || step == 4) fill = polygon({{20, 20}, {90, 30}, {40, 90}});
        if (step == 1) {
            fill = polygon({{15, 15}, {95, 15}, {95, 95}, {15, 95}});
            fill.append(polygon({{35, 35}, {75, 35}, {75, 75}, {35, 75}}));
        }
        if (step == 2) fill = circle({55, 55}, 38);
        if (step != 3) c.drawables.push_back(shape(fill, red, dark, 4));
        PosedComponent& line = p.components.emplace_back();
        Drawable d;
        d.stroke.moveTo({110, 20});
        d.stroke.cubicTo({150, 10 + 10.0 * step}, {170, 80}, {190, 40 + 5.0 * step});
        if (step >= 2) {
            d.stroke.moveTo({110, 90});
            d.stroke.lineTo({190, 90 - 4.0 * step});
        }
        d.style.stroke = green;
        d.style.strokeWidth = 3 + step;
        d.style.opacity = step == 1 ? 0.5 : 1;
        line.drawables.push_back(d);
        return p;
    };
    std::vector<Pose> poses;
    for (int i = 0; i < 5; ++i) poses.push_back(frame(i));
    const Affine view = Affine::translation(10, 5) * Affine::scaling(1.5, 1.5);
    const fs::path file = exportPoses("topology", poses, 320, 180, view, Colour{250, 250, 240, 255});
    auto a = loadLottie(file);
    REQUIRE(a->totalFrame() == poses.size());
    compareFrames("topology", *a, poses, 320, 180, view, Colour{250, 250, 240, 255});
    const json d = json::parse(test::readFile(file));
    Counts n = checkDocument(d, 320, 180, 10, poses.size());
    CHECK(n.paths >= 3 + 2 + 1 + 2); // a look per topology: triangle, square with hole, circle; the line's two
}

TEST_CASE("images that move, stretch and shear play where Cairo draws them") {
    Face face = test::faceFromText(test::faceXml(R"(<parameter id="t" min="0" neutral="0" max="1"/>)", R"(
  <component type="chartoon.polygon" id="card" layer="fg0">
    <style filled="true" fill="#ffe9a8" stroke="#553300" stroke-width="3"/>
    <points>
      <point kind="frozen" x="10" y="10"/><point kind="frozen" x="190" y="10"/>
      <point kind="frozen" x="190" y="190"/><point kind="frozen" x="10" y="190"/>
    </points>
  </component>
  <component type="chartoon.image" id="plain" layer="fg1" src="repertoire/images/flower.png">
    <points>
      <point kind="master" x="20" y="20"><x param="t" at-min="20" at-max="40"/></point>
      <point kind="master" x="80" y="60"><x param="t" at-min="80" at-max="120"/></point>
    </points>
  </component>
  <component type="chartoon.image" id="sheared" layer="fg2" src="repertoire/images/flower.png">
    <style stroke="#0000ff" stroke-width="2" opacity="0.8"/>
    <points>
      <point kind="frozen" x="60" y="100"/>
      <point kind="master" x="160" y="110"><y param="t" at-min="110" at-max="140"/></point>
      <point kind="master" x="80" y="180"><x param="t" at-min="80" at-max="40"/></point>
    </points>
  </component>)"));
    Animation anim;
    anim.channel("t").knots = {{0, 0}, {1, 1}};
    AnimationSource src(anim);
    ExportOptions o;
    o.width = 300;
    o.height = 300;
    o.fps = 4;
    o.background = Colour{255, 255, 255, 255};
    const fs::path dir = test::outputDir() / "lottie";
    fs::create_directories(dir);
    const fs::path file = dir / "images.json";
    exportToFile(test::plugins(), face, src, o, file);
    auto a = loadLottie(file);
    REQUIRE(a->totalFrame() == 5);
    std::vector<Pose> poses;
    for (int i = 0; i < 5; ++i) {
        ParameterValues v(face.profile);
        src.valuesAt(i / o.fps, v);
        poses.push_back(pose(face, v));
    }
    const Affine view = fitTransform(face.width, face.height, o.width, o.height);
    compareFrames("images", *a, poses, o.width, o.height, view, o.background, pictureLimits);
    // Those limits still see a picture that is missing, or a few pixels off.
    for (const char* id : {"plain", "sheared"}) {
        INFO(id);
        Pose p = poses[2];
        auto it = std::find_if(p.components.begin(), p.components.end(), [&](const PosedComponent& c) { return c.component->id == id; });
        REQUIRE(it != p.components.end());
        const RasterCanvas lottie = play(*a, 2, o.width, o.height);
        it->visible = false;
        CHECK_FALSE(withinLimits(measure(lottie, draw(p, o.width, o.height, view, o.background)), pictureLimits));
        it->visible = true;
        it->drawables[0].imageToDrawing = Affine::translation(2, 1) * it->drawables[0].imageToDrawing;
        CHECK_FALSE(withinLimits(measure(lottie, draw(p, o.width, o.height, view, o.background)), pictureLimits));
    }
    const json d = json::parse(test::readFile(file));
    Counts n = checkDocument(d, o.width, o.height, o.fps, 5);
    CHECK(n.imageLayers == 2);
    CHECK(n.nullLayers == 1); // the sheared one's rotation·scale parent
    CHECK(d.at("assets").size() == 1); // one picture, embedded once
}

TEST_CASE("a Lottie target that cannot be written fails at once with a clear message") {
    const Repertoire& r = repertoire().front();
    AnimationSource src(r.animation);
    ExportOptions o = options(r.face);
    const fs::path missing = test::outputDir() / "no-such-folder" / "face.json";
    fs::remove_all(missing.parent_path());
    try {
        exportToFile(test::plugins(), r.face, src, o, missing);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("does not exist"));
        CHECK_THAT(e.what(), Catch::Contains("no-such-folder"));
    }
    CHECK_FALSE(fs::exists(missing.parent_path()));

    const fs::path folder = test::outputDir() / "lottie-folder.json";
    fs::create_directories(folder);
    CHECK_THROWS_WITH(exportToFile(test::plugins(), r.face, src, o, folder), Catch::Contains("is a folder"));
    // Nothing is left beside it.
    for (const auto& e : fs::directory_iterator(test::outputDir()))
        CHECK(e.path().filename().string().rfind(".lottie-folder.json", 0) == std::string::npos);
}
