// Scenes (.ctscene): the file read, written and refused at file:line; the scene player posing
// several faces from files, live inputs and hand-made animations, drawn where the scene puts
// them; the shipped scenes with the recorded Live Link Face packets
// (docs/player.md, "Scenes").
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/player/scene.hpp>
#include <chartoon/player/scene_player.hpp>

#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <zlib.h>

#include <cstring>
#include <thread>

using namespace chartoon;
using namespace chartoon::player;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";

std::string sceneText(const std::string& body, const std::string& root = "") {
    return "<?xml version=\"1.0\"?>\n<chartoon-scene format=\"1\"" + root + ">\n" + body + "</chartoon-scene>\n";
}

std::string errorOf(const std::string& text) {
    try {
        (void)readSceneText(text, "bad.ctscene");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

const std::string oneFace = "  <face id=\"a\" file=\"../faces/default.ctface\"/>\n";

// The mean colour of a box of the canvas, and whether any pixel in it differs from `c`.
bool anyPixelNot(const RasterCanvas& canvas, int x0, int y0, int x1, int y1, Colour c) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (!(canvas.pixel(x, y) == c)) return true;
    return false;
}

} // namespace

TEST_CASE("a scene file round-trips") {
    const std::string text = sceneText(R"(  <input id="performer" protocol="livelink" listen="udp://127.0.0.1:11111" hold="2"/>
  <input id="take" file="take.csv" loop="false"/>
  <face id="a" file="a.ctface" x="10" y="20.5" scale="0.5" layer="2" transparent="true">
    <source input="performer" map="a.ctmap" subject="iPhone"/>
    <source input="take"/>
    <animation file="blink.ctanim" loop="false"/>
  </face>
  <face id="b" file="b.ctface"/>
)", " name=\"Two\" width=\"640\" height=\"360\" fps=\"30\" background=\"#102030\"");
    const Scene s = readSceneText(text, "a.ctscene");
    CHECK(s.name == "Two");
    CHECK(s.width == 640);
    CHECK(s.fps == 30);
    CHECK(s.background == Colour{0x10, 0x20, 0x30, 255});
    REQUIRE(s.inputs.size() == 2);
    CHECK(s.inputs[0].live());
    CHECK(s.inputs[0].hold == 2);
    CHECK_FALSE(s.inputs[1].loop);
    REQUIRE(s.faces.size() == 2);
    CHECK(s.faces[0].scale == 0.5);
    CHECK(s.faces[0].sources[0].subject == "iPhone");
    CHECK(s.faces[0].transparent);
    CHECK(s.drawingOrder().front()->id == "b"); // layer 0 before layer 2
    CHECK(readSceneText(writeSceneText(s), "again.ctscene") == s);
    CHECK(s.resolve("x.ctface") == fs::path("x.ctface"));
    CHECK(readSceneText(text, "/scenes/a.ctscene").resolve("x.ctface") == fs::path("/scenes/x.ctface"));
}

TEST_CASE("a broken scene is refused at its line, every problem at once") {
    using Catch::Contains;
    CHECK_THAT(errorOf("<chartoon-scene format=\"2\"/>"), Contains("bad.ctscene:1:"));
    CHECK_THAT(errorOf("<chartoon-face format=\"1\"/>"), Contains("bad.ctscene:1:"));
    CHECK_THAT(errorOf(sceneText("")), Contains("bad.ctscene:2: the scene has no <face>"));
    CHECK_THAT(errorOf(sceneText(oneFace, " width=\"10\"")), Contains("width 10 is outside 16–8192"));
    CHECK_THAT(errorOf(sceneText(oneFace, " width=\"100.5\"")), Contains("whole pixels"));
    CHECK_THAT(errorOf(sceneText(oneFace, " fps=\"0\"")), Contains("fps 0 is outside 1–240"));
    CHECK_THAT(errorOf(sceneText(oneFace, " background=\"bluish\"")), Contains("'bluish' is not a colour"));
    CHECK_THAT(errorOf(sceneText("  <face id=\"a\" file=\"f\" scale=\"0\"/>\n")), Contains("bad.ctscene:3: scale 0 is outside"));
    CHECK_THAT(errorOf(sceneText("  <face id=\"a\"/>\n")), Contains("bad.ctscene:3:"));
    CHECK_THAT(errorOf(sceneText(oneFace + oneFace)), Contains("bad.ctscene:4: a second face with id 'a'"));
    CHECK_THAT(errorOf(sceneText("  <input id=\"i\"/>\n" + oneFace)), Contains("bad.ctscene:3: input 'i' needs either protocol="));
    CHECK_THAT(errorOf(sceneText("  <input id=\"i\" protocol=\"ascii\" file=\"x\"/>\n" + oneFace)), Contains("not both"));
    CHECK_THAT(errorOf(sceneText("  <input id=\"i\" protocol=\"ascii\" listen=\"udp://example.com:1\"/>\n" + oneFace)),
               Contains("bad.ctscene:3: 'udp://example.com:1': 'example.com' is not an IPv4 address"));
    CHECK_THAT(errorOf(sceneText("  <input id=\"i\" file=\"x\" listen=\"7000\"/>\n" + oneFace)), Contains("listen= is for a live input"));
    CHECK_THAT(errorOf(sceneText("  <face id=\"a\" file=\"f\">\n    <source input=\"nobody\"/>\n  </face>\n")),
               Contains("bad.ctscene:4: face 'a': no <input> has id 'nobody'"));
    CHECK_THAT(errorOf(sceneText("  <input id=\"i\" file=\"x\"/>\n  <face id=\"a\" file=\"f\">\n    <source input=\"i\"/>\n    <source input=\"i\"/>\n  </face>\n")),
               Contains("bad.ctscene:6: face 'a' takes input 'i' twice"));
    CHECK_THAT(errorOf(sceneText("  <face id=\"a\" file=\"f\">\n    <animation/>\n  </face>\n")), Contains("bad.ctscene:4:"));
    // Several at once.
    const std::string many = errorOf(sceneText("  <input id=\"i\"/>\n  <face id=\"a\" file=\"f\" x=\"q\"/>\n"));
    CHECK_THAT(many, Contains("bad.ctscene:3:") && Contains("bad.ctscene:4:"));
    // A misspelt attribute is a warning, not an error.
    Diagnostics w;
    (void)readSceneText(sceneText("  <face id=\"a\" file=\"f\" scael=\"2\"/>\n"), "w.ctscene", &w);
    REQUIRE(w.warnings().size() == 1);
    CHECK_THAT(w.warnings()[0].what(), Contains("w.ctscene:3:") && Contains("scael"));
}

TEST_CASE("a scene's files are checked when it is played: a missing face or protocol is named") {
    const auto dir = test::outputDir() / "scenes";
    fs::create_directories(dir);
    auto play = [&](const std::string& body) {
        test::writeFile(dir / "s.ctscene", sceneText(body));
        try {
            ScenePlayer p(test::plugins(), loadScene(dir / "s.ctscene"));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("(played)");
    };
    CHECK_THAT(play("  <face id=\"a\" file=\"nowhere.ctface\"/>\n"), Catch::Contains("nowhere.ctface"));
    CHECK_THAT(play("  <input id=\"i\" protocol=\"carrier-pigeon\"/>\n  <face id=\"a\" file=\"" + (repertoire / "faces/default.ctface").string() +
                    "\">\n    <source input=\"i\"/>\n  </face>\n"),
               Catch::Contains("s.ctscene:3: input 'i': no live source speaks protocol 'carrier-pigeon'"));
}

TEST_CASE("the scene player: a file source, a hand-made animation over it by the map's combine, faces where the scene puts them") {
    const auto dir = test::outputDir() / "scenes";
    fs::create_directories(dir);
    // A take of one channel, mapped (combine add) onto mouth.smile; the hand-made animation adds
    // to the smile and replaces the left eye, which the map does not drive.
    test::writeFile(dir / "take.ctmovie", "# fps 10\nframe\ttime\tgrin\n0\t0\t0\n1\t0.1\t0.25\n2\t0.2\t0.5\n");
    test::writeFile(dir / "grin.ctmap", R"(<chartoon-map format="1" combine="add" rest="0"><parameter id="mouth.smile" expr="grin"/></chartoon-map>)");
    test::writeFile(dir / "hand.ctanim", R"(<chartoon-animation format="1">
  <channel param="mouth.smile"><knot t="0" v="0"/><knot t="0.2" v="0.25"/></channel>
  <channel param="eye.left.open"><knot t="0" v="0.5"/></channel>
</chartoon-animation>)");
    const std::string face = (repertoire / "faces/default.ctface").string();
    test::writeFile(dir / "play.ctscene", sceneText(R"(  <input id="take" file="take.ctmovie" loop="false"/>
  <face id="left" file=")" + face + R"(" x="0" y="0" scale="0.5">
    <source input="take" map="grin.ctmap"/>
    <animation file="hand.ctanim" loop="false"/>
  </face>
  <face id="right" file=")" + face + R"(" x="200" y="0" scale="0.5" transparent="true"/>
)", " width=\"400\" height=\"250\" background=\"#000000\""));
    ScenePlayer p(test::plugins(), loadScene(dir / "play.ctscene"));
    CHECK(p.duration() == Approx(0.2));
    CHECK_FALSE(p.hasLiveInputs());
    p.update(0.2);
    CHECK(p.values(0).get("mouth.smile") == Approx(0.5 + 0.25));
    CHECK(p.values(0).get("eye.left.open") == 0.5);
    CHECK(p.values(1).get("mouth.smile") == 0); // no sources: neutral
    p.update(0.1);
    CHECK(p.values(0).get("mouth.smile") == Approx(0.25 + 0.125));
    p.update(5); // past the end of a file that does not loop: its last frame holds
    CHECK(p.values(0).get("mouth.smile") == Approx(0.75));

    RasterCanvas canvas(400, 250);
    p.paint(canvas);
    const Colour black{0, 0, 0, 255};
    const Colour card = *loadFace(face, test::plugins()).background;
    CHECK(canvas.pixel(2, 2) == card);      // the left face's card at its place
    CHECK(canvas.pixel(202, 2) == black);   // the right one is transparent: the scene shows through
    CHECK(anyPixelNot(canvas, 200, 0, 400, 250, black)); // but its face is drawn
    CHECK(canvas.pixel(399, 249) == black); // below both cards (500 × 0.5 = 250: just inside) … 
    canvas.writePng(dir / "play.png");
}

TEST_CASE("the shipped scenes load, and the recorded Live Link packets drive three faces at once") {
    for (const char* s : {"three-faces-one-performer.ctscene", "conversation.ctscene"}) {
        INFO(s);
        Diagnostics warnings;
        ScenePlayer p(test::plugins(), loadScene(repertoire / "scenes" / s, &warnings), {}, &warnings);
        CHECK(warnings.warnings().empty());
        CHECK(p.hasLiveInputs());
    }
    ScenePlayerOptions o;
    o.inputEndpoints["performer"] = "udp://127.0.0.1:0";
    ScenePlayer p(test::plugins(), loadScene(repertoire / "scenes/three-faces-one-performer.ctscene"), o);
    REQUIRE(p.faces() == 3);
    p.start();
    const Endpoint at = p.inputs().at(0).input->bound();

    // The recording's datagrams as they were received, up to the end of the JawOpen sweep
    // (value 17: frames 1020 … 1079, ending fully open).
    const fs::path recording = fs::path(CHARTOON_REALDATA_DIR) / "livelink-udp-llv/debug-all-blendshapes.gesichter";
    REQUIRE(fs::exists(recording));
    gzFile in = gzopen(recording.c_str(), "rb");
    REQUIRE(in);
    std::vector<unsigned char> all;
    unsigned char buf[65536];
    for (int n; (n = gzread(in, buf, sizeof buf)) > 0;) all.insert(all.end(), buf, buf + n);
    gzclose(in);
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(at.port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    std::size_t off = 5;
    for (int i = 0; i < 1080; ++i) {
        const std::uint32_t n = (std::uint32_t(all[off]) << 24) | (std::uint32_t(all[off + 1]) << 16) | (std::uint32_t(all[off + 2]) << 8) | all[off + 3];
        ::sendto(fd, all.data() + off + 4, n, 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
        off += 4 + n;
        if (i % 100 == 99) std::this_thread::sleep_for(30ms); // under the flood limit, as a phone at 60 Hz is
    }
    ::close(fd);
    const LiveInput& input = *p.inputs().at(0).input;
    for (int i = 0; i < 300 && input.stats().frames < 1080; ++i) std::this_thread::sleep_for(10ms);
    CHECK(input.stats().frames == 1080);
    CHECK(input.stats().dropped() == 0);
    p.update(0);
    // The jaw is open on every face: each map drives its own mouth.
    CHECK(p.values(0).get("mouth.open") > 0.5);
    CHECK(p.values(1).get("mouth.open") > 0.5);
    CHECK(p.values(2).get("mouth.open") > 0.5);
    // The Long head plays its hand-made brows over the performer's (still at rest: 0 at t = 0).
    CHECK(p.values(1).get("left.brow.outer.y") == 0);
    p.update(1.3);
    CHECK(p.values(1).get("left.brow.outer.y") == Approx(0.8));
    p.stop();
}

TEST_CASE("the scene player drawing only what changed draws the frames it would draw whole") {
    // The Live Link take in the performer's place drives all three faces; the Long head's
    // brows play over it. One player draws change by change into one canvas, the other whole.
    ScenePlayerOptions o;
    o.inputFiles["performer"] = (fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv").string();
    const Scene scene = loadScene(repertoire / "scenes/three-faces-one-performer.ctscene");
    ScenePlayer changing(test::plugins(), scene, o), whole(test::plugins(), scene, o);
    for (double scale : {1.0, 0.55}) {
        INFO("scale " << scale);
        const int w = static_cast<int>(std::lround(scene.width * scale)), h = static_cast<int>(std::lround(scene.height * scale));
        RasterCanvas changes(w, h), full(w, h);
        long frames = 0, smaller = 0;
        for (double t = 0; t < 5.4; t += 1.0 / 30, ++frames) {
            changing.update(t);
            whole.update(t);
            const PixelRect r = changing.paintChanges(changes, scale);
            whole.paint(full, scale);
            smaller += r.area() < static_cast<long>(w) * h ? 1 : 0;
            INFO("t = " << t << ", drawn " << r.x0 << "," << r.y0 << "–" << r.x1 << "," << r.y1);
            REQUIRE(test::compareImages(changes, full, 0, test::outputDir() / "scene-damage-diff.png").differing == 0);
            if (frames == 40) {
                // The window draws its overlay over the frame and says where.
                for (int y = 5; y < 95; ++y)
                    for (int x = 5; x < 205; ++x) std::memcpy(changes.data() + y * changes.stride() + x * 4, "\xff\x00\xff\xff", 4);
                changes.markDirty();
                changing.drawnOver(PixelRect{5, 5, 205, 95});
            }
        }
        CHECK(smaller == frames - 1); // the first frame only is drawn whole
        // Drawn again without a new update: nothing to draw.
        CHECK(changing.paintChanges(changes, scale).empty());
    }
}
