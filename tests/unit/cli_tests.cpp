// The chartoon command as a user meets it: outputs, messages and exit codes.
#include "test_support.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/animation_file.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/player/video_probe.hpp>

#include <chartoon/plugin.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
const fs::path face = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface";

} // namespace

TEST_CASE("cli: --version and --help") {
    auto v = test::runChartoon("--version");
    CHECK(v.status == 0);
    CHECK_THAT(v.out, Catch::StartsWith("chartoon "));
    for (const char* sub : {"render", "pose", "profile", "validate", "plugins"}) {
        INFO(sub);
        auto h = test::runChartoon(std::string(sub) + " --help");
        CHECK(h.status == 0);
        CHECK_THAT(h.out, Catch::Contains("Usage"));
    }
}

TEST_CASE("cli: misuse gives a message and a non-zero exit") {
    auto none = test::runChartoon("");
    CHECK(none.status != 0);
    CHECK_THAT(none.err, Catch::Contains("subcommand"));
    CHECK(test::runChartoon("dance").status != 0);
    auto missing = test::runChartoon("render /no/such.ctface -o x.png");
    CHECK(missing.status != 0);
    CHECK_THAT(missing.err, Catch::Contains("/no/such.ctface"));
    auto ext = test::runChartoon("render " + q(face) + " -o " + q(test::outputDir() / "x.jpg"));
    CHECK(ext.status != 0);
    CHECK_THAT(ext.err, Catch::Contains(".png or .svg"));
    auto unknown = test::runChartoon("render " + q(face) + " --set nose.length=1 -o " + q(test::outputDir() / "x.png"));
    CHECK(unknown.status != 0);
    CHECK_THAT(unknown.err, Catch::Contains("no parameter 'nose.length'"));
    auto nan = test::runChartoon("pose " + q(face) + " --set mouth.open=wide");
    CHECK(nan.status != 0);
    CHECK_THAT(nan.err, Catch::Contains("'wide' is not a number"));
    auto size = test::runChartoon("render " + q(face) + " --size big -o " + q(test::outputDir() / "x.png"));
    CHECK(size.status != 0);
    CHECK_THAT(size.err, Catch::Contains("WIDTHxHEIGHT"));
    CHECK_FALSE(fs::exists(test::outputDir() / "x.png"));
}

TEST_CASE("cli: render writes PNG and SVG at the asked size") {
    auto png = test::outputDir() / "cli-render.png";
    fs::remove(png);
    auto r = test::runChartoon("render " + q(face) + " --set mouth.open=1 --size 200x250 --background none -o " + q(png));
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("cli-render.png"));
    RasterCanvas c = RasterCanvas::readPng(png);
    CHECK(c.width() == 200);
    CHECK(c.height() == 250);
    CHECK(c.pixel(0, 0).a == 0);      // transparent background
    CHECK(c.pixel(100, 125).a == 255); // the face
    auto svg = test::outputDir() / "cli-render.svg";
    CHECK(test::runChartoon("render " + q(face) + " -o " + q(svg)).status == 0);
    CHECK_THAT(test::readFile(svg), Catch::Contains("<svg"));
}

TEST_CASE("cli: a value outside the range is clamped with a warning") {
    auto r = test::runChartoon("pose " + q(face) + " --set mouth.open=3");
    CHECK(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("outside [0, 1]; clamped to 1"));
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["parameters"]["mouth.open"] == 1);
}

TEST_CASE("cli: pose prints every component in drawing order with posed points") {
    auto r = test::runChartoon("pose " + q(face) + " --set brow.left.inner=1");
    REQUIRE(r.status == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["width"] == 400);
    auto& comps = j["components"];
    REQUIRE(comps.size() == 22);
    CHECK(comps[0]["layer"] == "bg0");
    for (auto& c : comps) {
        if (c["id"] != "brow.left") continue;
        CHECK(c["type"] == "chartoon.polyline");
        CHECK(c["points"][2]["id"] == "inner");
        CHECK(c["points"][2]["kind"] == "master");
        CHECK(c["points"][2]["y"] == 180);
        CHECK(c["visible"] == true);
        CHECK_THAT(c["paths"][0]["stroke"].get<std::string>(), Catch::StartsWith("M 108 200 C"));
    }
    bool hidden = false;
    for (auto& c : comps) hidden = hidden || (c["id"] == "mouth.inside" && c["visible"] == false);
    CHECK(hidden);
}

TEST_CASE("cli: profile to standard output and to a file") {
    auto r = test::runChartoon("profile " + q(face));
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("<chartoon-profile format=\"1\""));
    CHECK_THAT(r.out, Catch::Contains("id=\"mouth.smile\""));
    auto file = test::outputDir() / "cli.ctprofile";
    CHECK(test::runChartoon("profile " + q(face) + " -o " + q(file)).status == 0);
    CHECK(test::runChartoon("validate " + q(file)).status == 0);
}

TEST_CASE("cli: validate reports every bad file with file:line and exits 1") {
    auto bad1 = fs::path(CHARTOON_TEST_DATA_DIR) / "malformed/unknown-type.ctface";
    auto bad2 = fs::path(CHARTOON_TEST_DATA_DIR) / "malformed/animated-in-background.ctface";
    auto r = test::runChartoon("validate " + q(face) + " " + q(bad1) + " " + q(bad2) + " /no/such.ctface");
    CHECK(r.status == 1);
    CHECK_THAT(r.out, Catch::Contains("default.ctface: ok"));
    CHECK_THAT(r.err, Catch::Contains(bad1.string() + ":6: unknown component type 'chartoon.nope'"));
    CHECK_THAT(r.err, Catch::Contains(bad2.string() + ":7: component 'brow' is animated"));
    CHECK_THAT(r.err, Catch::Contains("/no/such.ctface: no such file"));
}

TEST_CASE("cli: plugins lists the four component types") {
    auto r = test::runChartoon("plugins");
    CHECK(r.status == 0);
    for (const char* t : {"chartoon.polyline", "chartoon.polygon", "chartoon.ellipse", "chartoon.image"})
        CHECK_THAT(r.out, Catch::Contains(std::string("component type ") + t + " v1"));
    CHECK_THAT(r.out, Catch::Contains("chartoon-polygon.so"));
}

TEST_CASE("cli: rejected plugins are listed with their reasons") {
    auto r = test::runChartoon("plugins");
    std::string cmd = std::string("CHARTOON_PLUGIN_PATH='") + CHARTOON_BAD_PLUGIN_DIR + "' '" + CHARTOON_CLI + "' plugins";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
    CHECK(::pclose(pipe) == 0);
    CHECK_THAT(out, Catch::Contains("Rejected plugins:"));
    CHECK_THAT(out, Catch::Contains("test-bad-abi.so: built for CharToon ABI " + std::to_string(CHARTOON_ABI_MAJOR + 1) + ".0"));
    CHECK_THAT(out, Catch::Contains("test.star 2.0"));
}

TEST_CASE("cli: plugins lists the skeleton and composite types") {
    auto r = test::runChartoon("plugins");
    for (const char* t : {"chartoon.point-skeleton", "chartoon.edge-skeleton", "chartoon.composite"})
        CHECK_THAT(r.out, Catch::Contains(std::string("component type ") + t + " v1"));
}

TEST_CASE("cli: insert a part by file or by library name, placed, flipped and prefixed") {
    auto out = test::outputDir() / "cli-insert.ctface";
    auto base = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/bases/round-head.ctface";
    auto part = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eye.ctpart";
    auto r = test::runChartoon("insert " + q(base) + " " + q(part) + " --at 145,235 --prefix left. -o " + q(out));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("inserted eye as left.eye"));
    auto r2 = test::runChartoon("insert " + q(out) + " brow-joint --at 257,180 --scale 1.1 --flip h --prefix right. --layer fg1 -o " + q(out));
    INFO(r2.err);
    REQUIRE(r2.status == 0);
    auto j = nlohmann::json::parse(test::runChartoon("pose " + q(out) + " --set right.brow.inner.y=1").out);
    bool sawBody = false;
    for (auto& c : j["components"]) {
        if (c["id"] == "right.brow") {
            CHECK(c["ancestry"] == nlohmann::json::array({"right.brow-joint", "right.brow"}));
            CHECK(c["layer"] == "fg1");
            auto& body = c["pointSets"]["body"];
            REQUIRE(body.size() == 10);
            CHECK(body[0]["bound"]["to"] == "point");
            CHECK(body[0]["bound"]["point"] == 0); // the joint
            sawBody = true;
        }
        if (c["id"] == "left.white") CHECK(c["points"][0]["x"] == 145);
    }
    CHECK(sawBody);
    CHECK(test::runChartoon("validate " + q(out)).status == 0);
}

TEST_CASE("cli: insert --share-parameters puts a feature in twice on one set of parameters") {
    const auto out = test::outputDir() / "cli-share.ctface";
    const auto base = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/bases/card-pair.ctface";
    const auto eye = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eyes/dot.ctpart";
    REQUIRE(test::runChartoon("insert " + q(base) + " " + q(eye) + " --at 130,95 --prefix left. --share-parameters -o " + q(out)).status == 0);
    REQUIRE(test::runChartoon("insert " + q(out) + " " + q(eye) + " --at 270,95 --flip h --prefix right. --share-parameters -o " + q(out)).status == 0);
    const Face f = loadFace(out, test::plugins());
    CHECK(f.profile.size() == 4); // eye.open, eye.lower, gaze.x, gaze.y: once
    CHECK(f.profile.find("gaze.x"));
    CHECK(f.find("left.dot"));
    CHECK(f.find("right.dot"));
    // One gaze.x moves both dots the same way on screen (the right one is mirrored).
    auto dotX = [&](const std::string& set, const std::string& id) {
        auto j = nlohmann::json::parse(test::runChartoon("pose " + q(out) + " --set " + set).out);
        for (auto& c : j["components"])
            if (c["id"] == id) return c["points"][0]["x"].get<double>();
        return -1.0;
    };
    CHECK(dotX("gaze.x=1", "left.dot") > dotX("gaze.x=0", "left.dot") + 5);
    CHECK(dotX("gaze.x=1", "right.dot") > dotX("gaze.x=0", "right.dot") + 5);
    // A part whose parameter of the same id has another range is refused, and why is said.
    const auto plain = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eye.ctpart"; // eye.open neutral 1
    const auto r = test::runChartoon("insert " + q(out) + " " + q(plain) + " --at 200,95 --prefix middle. --share-parameters -o " + q(out));
    CHECK(r.status != 0);
    CHECK_THAT(r.err, Catch::Contains("the face already has a parameter 'eye.open' with another range"));
    CHECK(loadFace(out, test::plugins()).profile.size() == 4);
}

TEST_CASE("cli: insert refuses bad input and leaves the output alone") {
    auto out = test::outputDir() / "cli-insert-bad.ctface";
    test::writeFile(out, "precious");
    auto base = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface";
    auto bad = fs::path(CHARTOON_TEST_DATA_DIR) / "malformed-parts/unknown-type.ctpart";
    auto a = test::runChartoon("insert " + q(base) + " " + q(bad) + " --at 1,1 -o " + q(out));
    CHECK(a.status == 1);
    CHECK_THAT(a.err, Catch::Contains("unknown-type.ctpart:4: unknown component type 'chartoon.blob'"));
    auto b = test::runChartoon("insert " + q(base) + " no-such-part --at 1,1 -o " + q(out));
    CHECK(b.status != 0);
    CHECK_THAT(b.err, Catch::Contains("no part file or library part named 'no-such-part'"));
    auto c = test::runChartoon("insert " + q(base) + " mouth --at 1 -o " + q(out));
    CHECK(c.status != 0);
    CHECK_THAT(c.err, Catch::Contains("--at takes X,Y"));
    auto once = test::outputDir() / "cli-insert-once.ctface";
    REQUIRE(test::runChartoon("insert " + q(base) + " mouth --at 200,300 -o " + q(once)).status == 0);
    auto d = test::runChartoon("insert " + q(once) + " mouth --at 200,300 -o " + q(out)); // its parts are there already
    CHECK(d.status == 1);
    CHECK_THAT(d.err, Catch::Contains("already has a component 'lips'; insert with another prefix"));
    CHECK(test::readFile(out) == "precious");
}

TEST_CASE("cli: library lists the bundled features") {
    auto r = test::runChartoon("library");
    CHECK(r.status == 0);
    for (const char* name : {"eye", "mouth", "brow-joint", "brow-edge", "brow-updown", "upper-lip-edge"})
        CHECK_THAT(r.out, Catch::Contains(name));
}

TEST_CASE("cli: render an animation to a video, with a summary") {
    auto anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    auto out = test::outputDir() / "cli.mp4";
    auto r = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --size 128x96 --fps 10 --to 2 --threads 2 -o " + q(out));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("21 frames, 128x96 at 10 fps"));
    CHECK_THAT(r.out, Catch::Contains("on 2 threads"));
    CHECK(r.err.find("\r[") == std::string::npos); // no progress bar when stderr is not a terminal
    auto seq = test::outputDir() / "cli-seq";
    fs::remove_all(seq);
    CHECK(test::runChartoon("render " + q(face) + " -a " + q(anim) + " --fps 2 --to 1 -o " + q(seq / "frame_%04d.png")).status == 0);
    CHECK(fs::exists(seq / "frame_0002.png"));
    auto bad = test::runChartoon("render " + q(face) + " -a " + q(anim) + " -o " + q(test::outputDir() / "x.avi"));
    CHECK(bad.status == 2);
    CHECK_THAT(bad.err, Catch::Contains("x.avi: no exporter writes this"));
    CHECK_THAT(bad.err, Catch::Contains("OUT.mp4"));
    CHECK_THAT(bad.err, Catch::Contains("DIR/frame_%04d.png"));
    auto noAnim = test::runChartoon("render " + q(face) + " --audio " + q(anim) + " -o " + q(test::outputDir() / "x.png"));
    CHECK(noAnim.status != 0);
    CHECK_THAT(noAnim.err, Catch::Contains("--audio needs an animation"));
    auto backwards = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --from 3 --to 1 -o " + q(test::outputDir() / "x.mp4"));
    CHECK(backwards.status != 0);
    CHECK_THAT(backwards.err, Catch::Contains("before --from"));
}

TEST_CASE("cli: sample, op and ops") {
    auto anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    auto movie = test::outputDir() / "cli.ctmovie";
    auto r = test::runChartoon("sample " + q(anim) + " --fps 10 --face " + q(face) + " -o " + q(movie));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("61 frames at 10 fps, 13 columns"));
    CHECK_THAT(test::readFile(movie), Catch::StartsWith("# CharToon movie script\n# fps 10\nframe\ttime\teye.left.open"));
    auto out = test::outputDir() / "cli-op.ctanim";
    auto clip = test::outputDir() / "cli-clip.ctanim";
    auto op = test::runChartoon("op cut " + q(anim) + " --from 2 --to 3 --channels mouth.open --clip " + q(clip) + " -o " + q(out));
    INFO(op.err);
    REQUIRE(op.status == 0);
    CHECK_THAT(op.out, Catch::Contains("Cut 2–3 s: wrote"));
    auto paste = test::runChartoon("op paste " + q(out) + " --from 2 --arg from=" + q(clip) + " --arg mode=insert -o " + q(out));
    CHECK(paste.status == 0);
    auto smooth = test::runChartoon("op smooth " + q(movie) + " --arg radius=3 --face " + q(face) + " -o " + q(out));
    CHECK(smooth.status == 0);
    auto unknown = test::runChartoon("op wobble " + q(anim) + " -o " + q(out));
    CHECK(unknown.status != 0);
    CHECK_THAT(unknown.err, Catch::Contains("no operator 'wobble'"));
    auto badArg = test::runChartoon("op smooth " + q(anim) + " --arg radious=3 -o " + q(out));
    CHECK(badArg.status == 2); // a mistake on the command line
    CHECK_THAT(badArg.err, Catch::Contains("has no argument 'radious'"));
    auto ops = test::runChartoon("ops");
    CHECK(ops.status == 0);
    for (const char* id : {"cut", "copy", "paste", "time-scale", "value-scale", "flip-time", "flip-value", "smooth", "tremble", "sharpen",
                           "speed", "exaggerate", "simplify", "combine", "shift"})
        CHECK_THAT(ops.out, Catch::Contains(std::string(id) + "  —  "));
    CHECK(test::runChartoon("bench --help").status == 0);
}

TEST_CASE("cli: every mistake on the command line exits 2, with the same message in every command") {
    // A number that is not one, to CLI11 itself, and a rate out of range, to the commands.
    auto word = test::runChartoon("render " + q(face) + " --fps abc -o " + q(test::outputDir() / "x.png"));
    CHECK(word.status == 2);
    CHECK_THAT(word.err, Catch::Contains("--fps = abc"));
    const fs::path anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    auto render = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --fps 0 -o " + q(test::outputDir() / "r%d.png"));
    auto sample = test::runChartoon("sample " + q(anim) + " --fps 0 -o " + q(test::outputDir() / "s.ctmovie"));
    CHECK(render.status == 2);
    CHECK(sample.status == 2);
    CHECK(render.err == "chartoon: --fps must be from 0.001 to 1000\n");
    CHECK(sample.err == render.err);
    CHECK(test::runChartoon("render --no-such-option").status == 2);
    CHECK(test::runChartoon("--help").status == 0);
}

TEST_CASE("cli: an image sequence's summary names its first and last files") {
    const fs::path dir = test::outputDir() / "summary";
    fs::remove_all(dir);
    const fs::path anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    // 0 to 0.2 s at 25 fps: frames 0…5.
    auto r = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --to 0.2 -o " + q(dir / "f%03d.png"));
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("wrote " + (dir / "f000.png").string() + " … f005.png: 6 frames"));
}

TEST_CASE("cli: an image sequence replaces a link where a frame goes, never writing through it") {
    const fs::path dir = test::outputDir() / "sequence-links";
    fs::remove_all(dir);
    fs::create_directories(dir / "frames");
    test::writeFile(dir / "victim.txt", "the user's own file\n");
    fs::create_symlink(dir / "victim.txt", dir / "frames/f001.png");
    const fs::path anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    auto r = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --to 0.2 -o " + q(dir / "frames/f%03d.png"));
    REQUIRE(r.status == 0);
    CHECK(test::readFile(dir / "victim.txt") == "the user's own file\n");
    CHECK_FALSE(fs::is_symlink(fs::symlink_status(dir / "frames/f001.png")));
    CHECK_THAT(r.out, Catch::Contains("(1 link where frames go replaced by the frames; what they pointed to is left alone)"));
}

TEST_CASE("cli: a face whose image is missing opens with a warning and draws a placeholder") {
    const fs::path dir = test::outputDir() / "missing-image";
    fs::create_directories(dir);
    const fs::path f = dir / "moved.ctface";
    test::writeFile(f, test::faceXml("", R"(<component type="chartoon.image" id="photo" src="gone.png"><points>
      <point kind="frozen" x="10" y="10"/><point kind="frozen" x="60" y="40"/></points></component>)"));
    auto v = test::runChartoon("validate " + q(f));
    CHECK(v.status == 0);
    CHECK_THAT(v.out, Catch::Contains("ok (with warnings)"));
    CHECK_THAT(v.err, Catch::Contains(f.string() + ":"));
    CHECK_THAT(v.err, Catch::Contains("warning: component 'photo': image 'gone.png' is missing (looked for " + (dir / "gone.png").string()));
    auto r = test::runChartoon("render " + q(f) + " -o " + q(dir / "moved.png") + " --size 200x200 --background '#ffffff'");
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("image 'gone.png' is missing"));
    // faceXml's canvas is 200 × 200 units: pixels are units. Inside the rectangle, off its
    // diagonals, the placeholder's light grey #eeeeee; outside, the background.
    RasterCanvas png = RasterCanvas::readPng(dir / "moved.png");
    auto at = [&](int x, int y) { return png.data() + y * png.stride() + x * 4; };
    CHECK(int(at(45, 15)[0]) == 0xee);
    CHECK(int(at(45, 15)[1]) == 0xee);
    CHECK(int(at(80, 80)[0]) == 0xff);
    // Saved again, the reference is kept for when the file is back.
    auto again = test::runChartoon("insert " + q(f) + " " + q(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eye.ctpart") +
                                   " --at 80,80 --scale 0.2 -o " + q(dir / "kept.ctface"));
    REQUIRE(again.status == 0);
    CHECK_THAT(test::readFile(dir / "kept.ctface"), Catch::Contains("src=\"gone.png\""));
}

TEST_CASE("cli: profile lists a part's parameters too") {
    auto r = test::runChartoon("profile " + q(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features/eye.ctpart"));
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("<chartoon-profile"));
    CHECK_THAT(r.out, Catch::Contains("id=\"gaze.x\""));
}

TEST_CASE("cli: formats lists the importers, and a source with a rate of its own plays at it") {
    auto f = test::runChartoon("formats");
    REQUIRE(f.status == 0);
    CHECK_THAT(f.out, Catch::Contains("chartoon.ctanim  .ctanim  CharToon animation  (plugin chartoon.formats-native)"));
    CHECK_THAT(f.out, Catch::Contains("chartoon.ctmovie  .ctmovie"));
    const fs::path dir = test::outputDir() / "native-rate";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    REQUIRE(test::runChartoon("sample " + q(anim) + " --fps 30 -o " + q(dir / "m.ctmovie")).status == 0);
    // 0 to 0.5 s at the movie's 30 fps: frames 0…15; with --fps 10: 0…5.
    auto own = test::runChartoon("render " + q(face) + " -a " + q(dir / "m.ctmovie") + " --to 0.5 -o " + q(dir / "a%03d.png"));
    REQUIRE(own.status == 0);
    CHECK_THAT(own.out, Catch::Contains(": 16 frames, 400x500 at 30 fps"));
    auto told = test::runChartoon("render " + q(face) + " -a " + q(dir / "m.ctmovie") + " --fps 10 --to 0.5 -o " + q(dir / "b%03d.png"));
    REQUIRE(told.status == 0);
    CHECK_THAT(told.out, Catch::Contains(": 6 frames, 400x500 at 10 fps"));
    // validate takes what an importer reads, found by content when renamed; nothing else.
    fs::copy_file(anim, dir / "renamed.xml");
    auto renamed = test::runChartoon("validate " + q(dir / "renamed.xml"));
    CHECK(renamed.status == 0);
    auto text = test::runChartoon("validate " + q(fs::path(CHARTOON_SOURCE_DIR) / "README.md"));
    CHECK(text.status == 1);
    CHECK_THAT(text.err, Catch::Contains("README.md: no importer reads this file"));
    // op writes animations only; a movie script is sample's.
    auto wrong = test::runChartoon("op smooth " + q(anim) + " -o " + q(dir / "x.ctmovie"));
    CHECK(wrong.status == 2);
    CHECK_THAT(wrong.err, Catch::Contains("op writes animations (.ctanim), not"));
    // A movie script renamed is known by its content; an animation named .ctmovie is read as one.
    fs::copy_file(dir / "m.ctmovie", dir / "m.txt");
    CHECK(test::runChartoon("validate " + q(dir / "m.txt")).status == 0);
    fs::copy_file(anim, dir / "anim.ctmovie");
    CHECK(test::runChartoon("validate " + q(dir / "anim.ctmovie")).status == 0);
    // A source whose channels the face has none of says so once.
    auto none = test::runChartoon("render " + q(face) + " -a " + q(fs::path(CHARTOON_SOURCE_DIR) / "tests/data/formats/live-link-take.csv") +
                                  " -o " + q(dir / "n%03d.png"));
    REQUIRE(none.status == 0);
    CHECK_THAT(none.err, Catch::Contains("none of its 9 channels is a parameter of the face, which stays at its neutral"));
}

TEST_CASE("cli: channels says what a file holds") {
    auto r = test::runChartoon("channels " + q(fs::path(CHARTOON_SOURCE_DIR) / "tests/data/formats/rhubarb-cues.tsv"));
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("read by rhubarb.tsv (Rhubarb Lip Sync mouth cues (TSV))"));
    CHECK_THAT(r.out, Catch::Contains("knots (no frame rate of its own), 0.6 s"));
    CHECK_THAT(r.out, Catch::Contains("9 channels: viseme.A viseme.B"));
    CHECK_THAT(r.out, Catch::Contains("label track 'mouth': 6 labels — X 0–0.12, B 0.12–0.3, E 0.3–0.41, F 0.41–0.52, A 0.52–0.6, X 0.6–0.6"));
    auto take = test::runChartoon("channels " + q(fs::path(CHARTOON_SOURCE_DIR) / "tests/data/formats/live-link-take.csv"));
    REQUIRE(take.status == 0);
    // 01:02:03:58.5 … 01:02:04:03.5 at 60 fps: frames 0…5, one (4) missing and filled.
    CHECK_THAT(take.out, Catch::Contains("6 frames at 60 fps, 0.083 s"));
    CHECK_THAT(take.err, Catch::Contains("1 frame missing from the take filled"));
}

TEST_CASE("cli: map turns a tracker's take into a face's animation, and render plays it through a map") {
    const fs::path dir = test::outputDir() / "cli-map";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path maps = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/maps";
    const fs::path take = fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";
    REQUIRE(fs::exists(take)); // CI always has ../shared
    // The map names its face: no --face needed. 328 frames at the take's 60 fps.
    auto movie = test::runChartoon("map " + q(take) + " --map " + q(maps / "arkit-default.ctmap") + " -o " + q(dir / "take.ctmovie"));
    REQUIRE(movie.status == 0);
    CHECK_THAT(movie.out, Catch::Contains("take.ctmovie: 10 parameters of"));
    CHECK_THAT(movie.out, Catch::Contains("328 frames at 60 fps"));
    const std::string text = test::readFile(dir / "take.ctmovie");
    CHECK_THAT(text, Catch::Contains("# fps 60"));
    CHECK_THAT(text, Catch::Contains("eye.left.open"));
    auto anim = test::runChartoon("map " + q(take) + " --map " + q(maps / "arkit-round.ctmap") + " -o " + q(dir / "take.ctanim"));
    REQUIRE(anim.status == 0);
    CHECK(test::runChartoon("validate " + q(dir / "take.ctanim")).status == 0);
    // render through the map, at the take's rate.
    auto video = test::runChartoon("render " + q(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/round.ctface") + " -a " + q(take) + " --map " +
                                   q(maps / "arkit-round.ctmap") + " --size 80x100 --to 1 -o " + q(dir / "take.mp4"));
    REQUIRE(video.status == 0);
    CHECK_THAT(video.out, Catch::Contains("61 frames, 80x100 at 60 fps"));
    CHECK(video.err.find("warning") == std::string::npos);

    // Mistakes are the user's to fix (exit 2) and say what to do.
    auto ext = test::runChartoon("map " + q(take) + " --map " + q(maps / "arkit-default.ctmap") + " -o " + q(dir / "take.mp4"));
    CHECK(ext.status == 2);
    CHECK_THAT(ext.err, Catch::Contains("map writes an animation (.ctanim) or a movie script (.ctmovie)"));
    test::writeFile(dir / "faceless.ctmap", "<chartoon-map format=\"1\"><parameter id=\"mouth.open\" expr=\"JawOpen\"/></chartoon-map>\n");
    auto faceless = test::runChartoon("map " + q(take) + " --map " + q(dir / "faceless.ctmap") + " -o " + q(dir / "x.ctanim"));
    CHECK(faceless.status == 2);
    CHECK_THAT(faceless.err, Catch::Contains("names no face"));
    auto withFace = test::runChartoon("map " + q(take) + " --map " + q(dir / "faceless.ctmap") + " --face " + q(face) + " -o " + q(dir / "x.ctanim"));
    CHECK(withFace.status == 0);
    auto with = test::runChartoon("render " + q(face) + " -a " + q(take) + " --with " + q(dir / "x.ctanim") + " -o " + q(dir / "y.mp4"));
    CHECK(with.status == 2);
    CHECK_THAT(with.err, Catch::Contains("--with plays a hand-made animation over a mapped source: it needs --map"));
    // A map that fits neither the source nor the face is a problem with the file (exit 1).
    auto misfit = test::runChartoon("map " + q(take) + " --map " + q(maps / "visemes-default.ctmap") + " -o " + q(dir / "z.ctanim"));
    CHECK(misfit.status == 1);
    CHECK_THAT(misfit.err, Catch::Contains("none of the map's 3 entries fits this source and face"));
    CHECK_FALSE(fs::exists(dir / "z.ctanim"));
    // validate reads maps and checks the parameters they name against their face.
    test::writeFile(dir / "typo.ctmap", "<chartoon-map format=\"1\" face=\"" + face.string() +
                                            "\">\n<parameter id=\"mouth.smiel\" expr=\"a\"/>\n</chartoon-map>\n");
    auto typo = test::runChartoon("validate " + q(dir / "typo.ctmap"));
    CHECK(typo.status == 0);
    CHECK_THAT(typo.err, Catch::Contains("typo.ctmap:2: warning: its face"));
    CHECK_THAT(typo.err, Catch::Contains("has no parameter 'mouth.smiel'"));
}

TEST_CASE("cli: formats lists at least 10 importers and 7 exporters, every one from a plugin") {
    auto f = test::runChartoon("formats");
    REQUIRE(f.status == 0);
    const auto exportersAt = f.out.find("Exporters");
    REQUIRE(exportersAt != std::string::npos);
    auto count = [](const std::string& s) {
        int n = 0;
        for (std::size_t at = s.find("(plugin "); at != std::string::npos; at = s.find("(plugin ", at + 1)) ++n;
        return n;
    };
    CHECK(count(f.out.substr(0, exportersAt)) >= 10);
    CHECK(count(f.out.substr(exportersAt)) >= 7);
    for (const char* id : {"mediapipe.pbtxt", "mpeg4.fap", "papagayo.pgo", "audacity.labels", "live2d.motion3", "video.mp4", "images.png-sequence"})
        CHECK_THAT(f.out, Catch::Contains(id));
}

TEST_CASE("cli: --format writes its format whatever the name, a map for another face says so, and a sequence names frames left from before") {
    const fs::path dir = test::outputDir() / "cli-export-notes";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path anim = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim";
    auto gif = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --format video.gif --fps 10 --to 1 --size 64x80 -o " + q(dir / "a.mp4"));
    REQUIRE(gif.status == 0);
    CHECK_THAT(gif.err, Catch::Contains("is written as Animated GIF (.gif), as --format says"));
    CHECK(test::readFile(dir / "a.mp4").substr(0, 3) == "GIF");
    // Rendered with the long face's map, the default face lacks most of its parameters.
    const fs::path take = fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";
    auto other = test::runChartoon("render " + q(face) + " -a " + q(take) + " --map " + q(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/maps/arkit-long.ctmap") +
                                   " --to 0.2 --size 64x80 -o " + q(dir / "b.mp4"));
    REQUIRE(other.status == 0);
    CHECK_THAT(other.err, Catch::Contains("this map was made for"));
    CHECK_THAT(other.err, Catch::Contains("long.ctface"));
    // A shorter sequence over a longer one: the summary names what is left.
    REQUIRE(test::runChartoon("render " + q(face) + " -a " + q(anim) + " --fps 10 --to 1 --size 32x40 -o " + q(dir / "f_%03d.png")).status == 0);
    auto shorter = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --fps 10 --to 0.5 --size 32x40 -o " + q(dir / "f_%03d.png"));
    REQUIRE(shorter.status == 0);
    CHECK_THAT(shorter.out, Catch::Contains("(f_006.png and on are left from an earlier export)"));
    // An odd size for H.264 is rounded up, and the summary says so.
    auto odd = test::runChartoon("render " + q(face) + " -a " + q(anim) + " --fps 10 --to 0.2 --size 33x41 -o " + q(dir / "odd.mp4"));
    REQUIRE(odd.status == 0);
    CHECK_THAT(odd.out, Catch::Contains("(34x42, the picture extended: H.264 needs even sizes)"));
    // Papagayo's document is made at 24 fps: played at that rate unless told otherwise.
    auto pgo = test::runChartoon("render " + q(face) + " -a " + q(fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.pgo") + " --map " +
                                 q(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/maps/visemes-default.ctmap") + " --size 32x40 -o " + q(dir / "p_%03d.png"));
    REQUIRE(pgo.status == 0);
    CHECK_THAT(pgo.out, Catch::Contains("at 24 fps"));
}

TEST_CASE("render: an animation made to a sound is rendered with it, and op keeps its label tracks and sound") {
    const fs::path wav = (fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.wav").lexically_normal();
    REQUIRE(fs::exists(wav)); // CI always has ../shared
    const fs::path dir = test::outputDir() / "made-to-sound";
    fs::create_directories(dir);
    AnimationFile f;
    f.animation = loadAnimation(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim");
    f.audio = wav;
    f.labels.push_back({"words", {{0.5, 1, "hello"}}});
    saveAnimationFile(f, dir / "spoken.ctanim");
    const std::string face = std::string(CHARTOON_SOURCE_DIR) + "/repertoire/faces/default.ctface";
    const auto r = test::runChartoon("render " + q(face) + " -a " + q(dir / "spoken.ctanim") + " --to 1 --size 160x120 -o " + q(dir / "spoken.mp4"));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("with sound from " + wav.string()));
    CHECK(player::probeVideo(dir / "spoken.mp4").audioDuration > 0.5);
    // An animation that stops moving before its sentence ends still lasts as long as the sentence.
    AnimationFile brief;
    brief.animation.channels.push_back({"mouth.open", {{0, 0}, {0.5, 1}, {1, 0}}});
    brief.audio = wav;
    saveAnimationFile(brief, dir / "brief.ctanim");
    const auto b = test::runChartoon("render " + q(face) + " -a " + q(dir / "brief.ctanim") + " --size 160x120 -o " + q(dir / "brief.mp4"));
    REQUIRE(b.status == 0);
    CHECK(b.err.find("past the end") == std::string::npos);
    const auto info = player::probeVideo(dir / "brief.mp4");
    CHECK(info.duration > 2.5); // example1.wav is about 2.9 s
    CHECK(info.audioDuration == Approx(info.duration).margin(0.1));
    // Frames alone take no sound and say nothing of it.
    const auto png = test::runChartoon("render " + q(face) + " -a " + q(dir / "spoken.ctanim") + " --to 0.2 --size 160x120 -o " + q(dir / "f_%02d.png"));
    CHECK(png.status == 0);
    CHECK(png.out.find("with sound") == std::string::npos);

    const auto op = test::runChartoon("op smooth " + q(dir / "spoken.ctanim") + " -o " + q(dir / "sub-smoothed.ctanim"));
    INFO(op.err);
    REQUIRE(op.status == 0);
    const AnimationFile back = loadAnimationFile(dir / "sub-smoothed.ctanim");
    CHECK(back.audio == wav);
    CHECK(back.labels == f.labels);
    CHECK(back.animation != f.animation);

    // Any importer's label tracks are kept too: Rhubarb's mouth track, from its TSV.
    const fs::path rhubarb = fs::path(CHARTOON_REALDATA_DIR) / "rhubarb-official-readme-examples/hi.tsv";
    const auto cues = test::runChartoon("op smooth " + q(rhubarb) + " -o " + q(dir / "cues-smoothed.ctanim"));
    INFO(cues.err);
    REQUIRE(cues.status == 0);
    const AnimationFile smoothed = loadAnimationFile(dir / "cues-smoothed.ctanim");
    REQUIRE(smoothed.labels.size() == 1);
    CHECK(smoothed.labels[0].name == "mouth");
    CHECK(smoothed.labels[0].labels == std::vector<Label>{{0, 0.05, "X"}, {0.05, 0.27, "D"}, {0.27, 0.31, "C"}, {0.31, 0.43, "B"}, {0.43, 0.47, "X"}});
    // An operator that changes nothing says so, rather than an empty description.
    const auto nothing = test::runChartoon("op smooth " + q(dir / "spoken.ctanim") + " --channels no.such.channel -o " + q(dir / "unchanged.ctanim"));
    CHECK_THAT(nothing.out, Catch::StartsWith("smooth changed nothing: wrote "));
}

TEST_CASE("lipsync: the Papagayo example's mouth shapes become a mouth's motion, with its words and sound, merged into an animation") {
    const std::string src = CHARTOON_SOURCE_DIR;
    const fs::path pgo = fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.pgo", wav = fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.wav";
    INFO("the real data must be there (CI has ../shared/realdata): " << pgo);
    REQUIRE(fs::exists(pgo));
    const std::string card = q(src + "/repertoire/faces/cards/mouths-lips.ctface");
    const fs::path out = test::outputDir() / "lipsync.ctanim";
    const auto r = test::runChartoon("lipsync " + card + " " + q(pgo) + " --audio " + q(wav) + " -o " + q(out));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("mouth shapes on 3 channels"));
    const AnimationFile f = loadAnimationFile(out);
    CHECK(f.audio == fs::absolute(wav).lexically_normal());
    const auto track = [&](const std::string& name) { return std::find_if(f.labels.begin(), f.labels.end(), [&](const LabelTrack& t) { return t.name == name; }); };
    REQUIRE(track("mouth") != f.labels.end());
    REQUIRE(track("words") != f.labels.end());
    // Where the file says C (open: 0.42 in the repertoire's C.ctexpr), the mouth is C, held
    // between the blends; where it says rest, closed.
    for (const Label& l : track("mouth")->labels) {
        if (l.end - l.start < 0.1) continue;
        const double mid = (l.start + l.end) / 2, open = f.animation.find("mouth.open")->valueAt(mid, 0);
        INFO(l.text << " at " << mid);
        if (l.text == "C") CHECK(open == Approx(0.42));
        if (l.text == "D") CHECK(open == Approx(0.85));
        if (l.text == "X" || l.text == "A") CHECK(open == 0);
    }
    // It renders, with the sound.
    CHECK(test::runChartoon("render " + card + " -a " + q(out) + " --size 120x90 -o " + q(test::outputDir() / "lipsync.mp4")).status == 0);

    // Merged: the mouth replaced, the rest of the animation kept.
    Animation base;
    base.name = "base";
    base.channel("mouth.open").knots = {{0, 1}};
    base.channel("mouth.smile").knots = {{0, 0}, {2, 0.6}};
    const fs::path basePath = test::outputDir() / "lipsync-base.ctanim";
    // The user's own label tracks: notes of their own, and a "mouth" track of their own making.
    AnimationFile baseFile;
    baseFile.animation = base;
    baseFile.labels = {{"notes", {{0.5, 1, "smile here"}}}, {"mouth", {{0, 0.2, "X"}}}};
    saveAnimationFile(baseFile, basePath);
    const fs::path merged = test::outputDir() / "lipsync-merged.ctanim";
    const auto mergedRun = test::runChartoon("lipsync " + card + " " + q(pgo) + " --merge " + q(basePath) + " -o " + q(merged));
    REQUIRE(mergedRun.status == 0);
    CHECK_THAT(mergedRun.err, Catch::Contains("lipsync-base.ctanim: its label track 'mouth' is kept as 'mouth (before)'"));
    const AnimationFile m = loadAnimationFile(merged);
    auto trackOf = [&](const AnimationFile& a, const std::string& name) -> const LabelTrack* {
        for (const auto& t : a.labels)
            if (t.name == name) return &t;
        return nullptr;
    };
    REQUIRE(trackOf(m, "notes"));
    CHECK(trackOf(m, "notes")->labels == baseFile.labels[0].labels);
    REQUIRE(trackOf(m, "mouth (before)"));
    CHECK(trackOf(m, "mouth (before)")->labels == baseFile.labels[1].labels);
    REQUIRE(trackOf(m, "mouth"));
    CHECK(trackOf(m, "mouth")->labels == track("mouth")->labels);
    // Merged again into its own output, nothing is doubled: the same tracks are kept once.
    const fs::path again = test::outputDir() / "lipsync-merged-again.ctanim";
    REQUIRE(test::runChartoon("lipsync " + card + " " + q(pgo) + " --merge " + q(merged) + " -o " + q(again)).status == 0);
    CHECK(loadAnimationFile(again).labels.size() == m.labels.size());
    CHECK(m.animation.name == "base");
    CHECK(m.animation.find("mouth.smile")->knots == base.find("mouth.smile")->knots);
    // While the speech lasts, the speech's mouth; after it, the animation's own again.
    for (const Label& l : track("mouth")->labels)
        if (l.text == "C" && l.end - l.start >= 0.1) CHECK(m.animation.find("mouth.open")->valueAt((l.start + l.end) / 2, 0) == Approx(0.42));
    CHECK(m.animation.find("mouth.open")->valueAt(f.animation.duration() + 0.5, 0) == 1);

    // Mistakes: not an animation to write, a file without mouth shapes, a prefix the face lacks.
    CHECK(test::runChartoon("lipsync " + card + " " + q(pgo) + " -o " + q(test::outputDir() / "x.mp4")).status == 2);
    const auto none = test::runChartoon("lipsync " + card + " " + q(src + "/repertoire/animations/default.ctanim") + " -o " + q(test::outputDir() / "n.ctanim"));
    CHECK(none.status == 1);
    CHECK_THAT(none.err, Catch::Contains("no mouth shapes in it"));
    const auto prefix = test::runChartoon("lipsync " + card + " " + q(pgo) + " --prefix left. -o " + q(test::outputDir() / "n.ctanim"));
    CHECK(prefix.status == 1);
    CHECK_THAT(prefix.err, Catch::Contains("under the prefix 'left.'"));
    CHECK_FALSE(fs::exists(test::outputDir() / "n.ctanim"));
    // Checked before anything is heard or written: --merge of what is no animation, a comparison
    // with a file of no mouth shapes, two transcripts or an empty one.
    const auto merge = test::runChartoon("lipsync " + card + " " + q(pgo) + " --merge " + q(pgo) + " -o " + q(test::outputDir() / "n.ctanim"));
    CHECK(merge.status == 2);
    CHECK_THAT(merge.err, Catch::Contains("--merge takes an animation (.ctanim)"));
    const auto compare = test::runChartoon("lipsync " + card + " " + q(wav) + " --compare " + q(src + "/repertoire/animations/default.ctanim") + " -o " + q(test::outputDir() / "n.ctanim"));
    CHECK(compare.status == 1);
    CHECK_THAT(compare.err, Catch::Contains("no mouth shapes in it to compare with"));
    CHECK(test::runChartoon("lipsync " + card + " " + q(wav) + " --transcript hi --transcript-file " + q(src + "/README.md") + " -o " + q(test::outputDir() / "n.ctanim")).status == 2);
    CHECK_THAT(test::runChartoon("lipsync " + card + " " + q(wav) + " --transcript \"\" -o " + q(test::outputDir() / "n.ctanim")).err, Catch::Contains("--transcript is empty"));
    CHECK_FALSE(fs::exists(test::outputDir() / "n.ctanim"));
}

TEST_CASE("contact-sheet: faces in rows, expressions in columns, at the size asked; mistakes refused") {
    const std::string src = CHARTOON_SOURCE_DIR;
    const std::string cards = q(src + "/repertoire/faces/cards/eyes-round.ctface") + " " + q(src + "/repertoire/faces/cards/eyes-dot.ctface");
    const std::string x = q(src + "/repertoire/expressions/eyes/happiness.ctexpr") + " " + q(src + "/repertoire/expressions/eyes/blink.ctexpr");
    const fs::path out = test::outputDir() / "sheet.png";
    const auto r = test::runChartoon("contact-sheet " + cards + " -x " + x + " --cell 100x50 -o " + q(out));
    INFO(r.err);
    REQUIRE(r.status == 0);
    // 150 px of names, then 3 columns (at rest and the two) of 100 + 2; 30 px of names, 2 rows of 50 + 2.
    const RasterCanvas sheet = RasterCanvas::readPng(out);
    CHECK(sheet.width() == 150 + 3 * 102);
    CHECK(sheet.height() == 30 + 2 * 52);
    CHECK(test::runChartoon("contact-sheet " + cards + " -x " + x + " --cell 10x10 -o " + q(out)).err.find("--cell takes WIDTHxHEIGHT in whole pixels from 16 to 4096") != std::string::npos);
    CHECK(test::runChartoon("contact-sheet " + cards + " -x " + x + " -o " + q(test::outputDir() / "sheet.jpg")).status == 2);
    const auto huge = test::runChartoon("contact-sheet " + cards + " -x " + q(src + "/repertoire/expressions") + " --cell 4096x4096 -o " + q(out));
    CHECK(huge.status == 1);
    CHECK_THAT(huge.err, Catch::Contains("over 16384 pixels a side"));
}

TEST_CASE("express and expressions: a timeline becomes an animation chartoon renders; what fits a face is listed") {
    const std::string src = CHARTOON_SOURCE_DIR;
    const std::string round = q(src + "/repertoire/faces/round.ctface"), def = q(src + "/repertoire/faces/default.ctface");
    const fs::path out = test::outputDir() / "greeting.ctanim";
    const auto r = test::runChartoon("express " + round + " " + q(src + "/repertoire/expressions/timelines/greeting.cttimeline") + " -o " + q(out));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("6 channels, 3.02 s"));
    const Animation a = loadAnimation(out);
    CHECK(a.find("right.eye.open")->valueAt(2.8, 1) == 0);
    CHECK(test::runChartoon("render " + round + " -a " + q(out) + " --to 1 --size 100x100 -o " + q(test::outputDir() / "greeting_%02d.png")).status == 0);
    // One expression at a time, varied: two seeds, two smiles.
    const std::string smile = q(src + "/repertoire/expressions/mouths/smile.ctexpr");
    CHECK(test::runChartoon("express " + round + " " + smile + " --at 0.5 --intensity 0.5 --vary 1 -o " + q(test::outputDir() / "s1.ctanim")).status == 0);
    CHECK(test::runChartoon("express " + round + " " + smile + " --at 0.5 --intensity 0.5 --vary 2 -o " + q(test::outputDir() / "s2.ctanim")).status == 0);
    CHECK_FALSE(loadAnimation(test::outputDir() / "s1.ctanim") == loadAnimation(test::outputDir() / "s2.ctanim"));
    // Mistakes on the command line, and an expression that fits nothing.
    CHECK(test::runChartoon("express " + round + " " + smile + " -o " + q(test::outputDir() / "x.ctmovie")).status == 2);
    CHECK(test::runChartoon("express " + round + " " + q(src + "/repertoire/expressions/timelines/greeting.cttimeline") + " --at 2 -o " + q(out)).status == 2);
    const auto none = test::runChartoon("express " + def + " " + q(src + "/repertoire/expressions/eyes/blink.ctexpr") + " -o " + q(test::outputDir() / "n.ctanim"));
    CHECK(none.status == 1);
    CHECK_THAT(none.err, Catch::Contains("'blink' fits no part of the face"));

    // Options checked one by one, and saying which.
    const auto seed = test::runChartoon("express " + round + " " + smile + " --vary 99999999999999999999 -o " + q(test::outputDir() / "v.ctanim"));
    CHECK(seed.status == 2);
    CHECK_THAT(seed.err, Catch::Contains("--vary takes a whole number from 0 to 18446744073709551615"));
    CHECK_THAT(test::runChartoon("express " + round + " " + smile + " --hold -1 -o " + q(test::outputDir() / "v.ctanim")).err, Catch::Contains("--hold is 0 s or more"));
    CHECK_THAT(test::runChartoon("express " + round + " " + smile + " --intensity 2 -o " + q(test::outputDir() / "v.ctanim")).err, Catch::Contains("--intensity is from 0 to 1"));
    const auto render = test::runChartoon("render " + round + " -a " + q(src + "/repertoire/expressions/timelines/greeting.cttimeline") + " -o " + q(test::outputDir() / "g.mp4"));
    CHECK(render.status == 2);
    CHECK_THAT(render.err, Catch::Contains("expressions become an animation first: `chartoon express"));
    CHECK_THAT(test::runChartoon("expressions " + round + " " + smile).out, Catch::Contains("smile (mouth)"));

    const auto list = test::runChartoon("expressions " + round);
    CHECK(list.status == 0);
    CHECK_THAT(list.out, Catch::Contains("eyes/blink.ctexpr  blink (eye)  overwrite, 0.2 s  fits left., right."));
    CHECK_THAT(list.out, Catch::Contains("mouths/smile.ctexpr  smile (mouth)  add, 2.1 s  fits as it is"));
    const auto lacking = test::runChartoon("expressions " + def + " --all");
    CHECK_THAT(lacking.out, Catch::Contains("eyes/blink.ctexpr  blink (eye)  overwrite, 0.2 s  does not fit: the face has none of eye.open under any prefix"));

    // validate reads expressions and timelines (and every expression a timeline names), and
    // says of an animation's sound that is not there.
    const auto ok = test::runChartoon("validate " + q(src + "/repertoire/expressions/timelines/greeting.cttimeline") + " " + smile);
    CHECK(ok.status == 0);
    const fs::path bad = test::outputDir() / "bad.cttimeline";
    test::writeFile(bad, "<chartoon-timeline format=\"1\">\n<expression file=\"nowhere.ctexpr\"/>\n</chartoon-timeline>\n");
    const auto broken = test::runChartoon("validate " + q(bad));
    CHECK(broken.status == 1);
    CHECK_THAT(broken.err, Catch::Contains("bad.cttimeline:2: the expression of this entry cannot be read"));
    const auto spoken = test::runChartoon("validate " + q(src + "/tests/data/animations/spoken.ctanim"));
    CHECK(spoken.status == 0);
    CHECK_THAT(spoken.err, Catch::Contains("no-such-sound.wav is not there"));
}

TEST_CASE("export-web copies into a site only what it should: a sound that decodes, pictures written anew, nothing through links") {
    namespace fs = std::filesystem;
    const std::string src = CHARTOON_SOURCE_DIR;
    const fs::path dir = test::outputDir() / "export-web-hostile";
    fs::remove_all(dir);
    fs::create_directories(dir / "faces");
    fs::create_directories(dir / "images");
    const std::string face = src + "/repertoire/faces/default.ctface";
    auto read = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };

    // An animation naming /etc/passwd as its sound: refused, saying which file named it where,
    // before anything is written; validate gives the same verdict.
    const fs::path passwd = dir / "passwd.ctanim";
    std::ofstream(passwd) << "<chartoon-animation format=\"2\">\n  <audio file=\"/etc/passwd\"/>\n"
                             "  <channel param=\"mouth.open\"><knot t=\"0\" v=\"0\"/><knot t=\"1\" v=\"1\"/></channel>\n</chartoon-animation>\n";
    const auto refused = test::runChartoon("export-web " + q(face) + " " + q(passwd) + " -o " + q(dir / "site-a"));
    CHECK(refused.status == 1);
    CHECK_THAT(refused.err, Catch::Contains("/etc/passwd: is not a sound"));
    CHECK_THAT(refused.err, Catch::Contains("passwd.ctanim:2 names it as its sound"));
    CHECK_FALSE(fs::exists(dir / "site-a"));
    const auto validated = test::runChartoon("validate " + q(passwd));
    CHECK(validated.status == 1);
    CHECK_THAT(validated.err, Catch::Contains("passwd.ctanim:2: its sound /etc/passwd is not a sound"));
    // So is --audio naming a file that is not one.
    const auto given = test::runChartoon("export-web " + q(face) + " " + q(passwd) + " --audio " + q(passwd) + " -o " + q(dir / "site-a"));
    CHECK(given.status == 1);
    CHECK_THAT(given.err, Catch::Contains("passwd.ctanim: is not a sound"));

    // A picture with bytes after it: only the decoded picture is written into the site.
    fs::copy_file(face, dir / "faces/default.ctface");
    {
        std::ofstream png(dir / "images/flower.png", std::ios::binary);
        png << read(src + "/repertoire/images/flower.png") << "SECRET-AFTER-THE-PICTURE";
    }
    // A real sound it keeps: Papagayo's example recording.
    const fs::path wav = fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.wav";
    REQUIRE(fs::exists(wav));
    const fs::path spoken = dir / "spoken.ctanim";
    std::ofstream(spoken) << "<chartoon-animation format=\"2\">\n  <audio file=\"" << wav.string()
                          << "\"/>\n  <channel param=\"mouth.open\"><knot t=\"0\" v=\"0\"/><knot t=\"1\" v=\"1\"/></channel>\n</chartoon-animation>\n";

    // Links in the folder it fills: a linked face/ is refused (the face would land outside the
    // site); a linked index.html is replaced, its target left alone.
    const fs::path site = dir / "site";
    fs::create_directories(site);
    fs::create_directories(dir / "elsewhere");
    std::ofstream(dir / "victim.txt") << "the user's own file\n";
    fs::create_symlink(dir / "elsewhere", site / "face");
    fs::create_symlink(dir / "victim.txt", site / "index.html");
    const auto linked = test::runChartoon("export-web " + q(dir / "faces/default.ctface") + " " + q(spoken) + " -o " + q(site));
    CHECK(linked.status == 1);
    CHECK_THAT(linked.err, Catch::Contains((site / "face").string() + ": is a link (to " + (dir / "elsewhere").string() +
                                           "): export-web writes only inside its folder; remove the link"));
    CHECK(fs::is_empty(dir / "elsewhere"));
    fs::remove(site / "face");
    const auto r = test::runChartoon("export-web " + q(dir / "faces/default.ctface") + " " + q(spoken) + " -o " + q(site));
    INFO(r.err << r.out);
    REQUIRE(r.status == 0);
    CHECK(read(dir / "victim.txt") == "the user's own file\n");
    CHECK_FALSE(fs::is_symlink(fs::symlink_status(site / "index.html")));
    CHECK_THAT(read(site / "index.html"), Catch::Contains("<chartoon-player"));
    CHECK_THAT(r.err, Catch::Contains((site / "index.html").string() + " was a link (to " + (dir / "victim.txt").string() +
                                      "); it is replaced by the exported file, and what it pointed to is left alone"));
    // The picture, decoded and written anew: the bytes after it stayed behind.
    const std::string picture = read(site / "face/images/flower.png");
    CHECK(picture.substr(1, 3) == "PNG");
    CHECK(picture.find("SECRET") == std::string::npos);
    // Where each file came from is said.
    CHECK_THAT(r.out, Catch::Contains("face/images/flower.png: the picture of " + (dir / "images/flower.png").string() + " (96x96, written anew as PNG)"));
    CHECK_THAT(r.out, Catch::Contains("example1.wav: a copy of " + fs::absolute(wav).lexically_normal().string()));
    CHECK(read(site / "example1.wav") == read(wav));

    // A sound is named for what it is: one called index.html (or face, or the motion's name)
    // does not take the page's place.
    fs::copy_file(wav, dir / "index.html");
    const auto renamed = test::runChartoon("export-web " + q(face) + " " + q(spoken) + " --audio " + q(dir / "index.html") + " -o " + q(dir / "site-b"));
    INFO(renamed.err);
    REQUIRE(renamed.status == 0);
    CHECK_THAT(read(dir / "site-b/index.html"), Catch::Contains("audio=\"index.wav\""));
    CHECK(read(dir / "site-b/index.wav") == read(wav));
    // A linked face/ is refused before anything is written.
    fs::create_directories(dir / "site-c");
    fs::create_symlink(dir / "elsewhere", dir / "site-c/face");
    CHECK(test::runChartoon("export-web " + q(face) + " -o " + q(dir / "site-c")).status == 1);
    CHECK_FALSE(fs::exists(dir / "site-c/chartoon-player.js"));
}

TEST_CASE("export-web: the title is put in the page as given, once, and must be UTF-8") {
    namespace fs = std::filesystem;
    const std::string face = std::string(CHARTOON_SOURCE_DIR) + "/repertoire/faces/default.ctface";
    const fs::path dir = test::outputDir() / "export-web-title";
    fs::remove_all(dir);
    const auto r = test::runChartoon("export-web " + q(face) + " -o " + q(dir / "a") + " --title 'Ann {{FACE}} & co'");
    REQUIRE(r.status == 0);
    std::ifstream in(dir / "a/index.html");
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(html, Catch::Contains("<title>Ann {{FACE}} &amp; co — CharToon</title>"));
    CHECK(html.find("Ann face/default.ctface") == std::string::npos);
    const auto latin1 = test::runChartoon("export-web " + q(face) + " -o " + q(dir / "b") + " --title \"$(printf 'caf\\351')\"");
    CHECK(latin1.status == 2);
    CHECK_THAT(latin1.err, Catch::Contains("--title is not UTF-8 text"));
    CHECK_FALSE(fs::exists(dir / "b"));
}

TEST_CASE("export-web on a full disk says the disk is full and leaves no temporary file") {
    namespace fs = std::filesystem;
    const std::string face = std::string(CHARTOON_SOURCE_DIR) + "/repertoire/faces/default.ctface";
    const fs::path disk = test::outputDir() / "full-disk";
    fs::create_directories(disk);
    // A 256 KiB file system (the web player's module alone is larger); the tests run as root.
    ::system(("umount " + q(disk) + " 2>/dev/null").c_str());
    REQUIRE(::system(("mount -t tmpfs -o size=256k tmpfs " + q(disk)).c_str()) == 0);
    const auto r = test::runChartoon("export-web " + q(face) + " -o " + q(disk / "site"));
    std::vector<std::string> left;
    for (const auto& e : fs::recursive_directory_iterator(disk))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) left.push_back(e.path().string());
    ::system(("umount " + q(disk)).c_str());
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("No space left on device"));
    CHECK(left.empty());
}

TEST_CASE("export-web writes a folder that holds the page, the player, the face with its pictures and the motion") {
    // The browser's side is tested in chromium (web-* tests); here, the folder and the mistakes.
    namespace fs = std::filesystem;
    const std::string src = CHARTOON_SOURCE_DIR;
    const fs::path dir = test::outputDir() / "export-web";
    fs::remove_all(dir);
    // The face's picture is named from elsewhere: the export copies it beside the face.
    const auto r = test::runChartoon("export-web " + src + "/repertoire/faces/default.ctface " + src + "/repertoire/animations/default.ctanim -o " +
                                     (dir / "site/").string());
    INFO(r.err << r.out);
    REQUIRE(r.status == 0);
    for (const char* f : {"index.html", "chartoon-engine.mjs", "chartoon-engine.wasm", "chartoon-player.js", "canvas-replay.js",
                          "default.ctanim", "face/default.ctface", "face/images/flower.png"})
        CHECK(fs::is_regular_file(dir / "site" / f));
    CHECK_THAT(r.out, Catch::StartsWith("wrote " + (dir / "site").string() + "/: "));
    // The saved face reads back, its picture named beside it.
    std::ifstream in(dir / "site/face/default.ctface");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, Catch::Contains("src=\"images/flower.png\""));
    CHECK(test::runChartoon("validate " + (dir / "site/face/default.ctface").string()).status == 0);
    std::ifstream page(dir / "site/index.html");
    const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
    CHECK_THAT(html, Catch::Contains("face=\"face/default.ctface\" animation=\"default.ctanim\""));
    CHECK(html.find("{{") == std::string::npos);

    struct Case {
        std::string args;
        int status;
        std::string says;
    };
    const std::string face = src + "/repertoire/faces/default.ctface", anim = src + "/repertoire/animations/default.ctanim";
    { std::ofstream(dir / "a-file") << "x"; }
    { std::ofstream(dir / "broken.ctanim") << "<chartoon-animation format=\"1\"><channel param=\"mouth.open\"><knot t=\"x\" v=\"1\"/></channel></chartoon-animation>\n"; }
    const std::vector<Case> cases = {
        {"export-web " + face + " -o " + (dir / "a-file").string(), 2, "is a file, not a folder"},
        {"export-web " + face + " " + (dir / "broken.ctanim").string() + " -o " + (dir / "b").string(), 1, "broken.ctanim:1: <knot> attribute 't' must be a number"},
        {"export-web " + face + " " + anim + " --audio " + anim + " --no-audio -o " + (dir / "c").string(), 2, "--audio and --no-audio say opposite things"},
        {"export-web " + face + " --audio " + anim + " -o " + (dir / "d").string(), 2, "--audio plays along an animation: give MOTION too"},
        {"export-web " + face + " -o " + (dir / "e").string() + " --web-dir " + dir.string(), 2, "does not hold the web player"},
    };
    for (const auto& c : cases) {
        INFO(c.args);
        const auto x = test::runChartoon(c.args);
        CHECK(x.status == c.status);
        CHECK_THAT(x.err, Catch::Contains(c.says));
    }
    // Refused before anything was written.
    CHECK_FALSE(fs::exists(dir / "b"));
    CHECK_FALSE(fs::exists(dir / "c"));
}

TEST_CASE("render: a file of values reports frames and rate, not a picture size it does not have") {
    const auto out = test::outputDir() / "values-summary.ctmovie";
    const auto r = test::runChartoon("render " + q(face) + " -a " + q(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim") +
                                     " --fps 5 -o " + q(out));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains(": 31 frames at 5 fps"));
    CHECK_THAT(r.out, !Catch::Contains("400x500"));
}
