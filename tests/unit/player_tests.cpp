// The Face Player engine: exported videos read back, threads that change nothing, image
// sequences, sound, and live sources under concurrent pushes.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/player/live_mixer.hpp>
#include <chartoon/player/video_probe.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

using namespace chartoon;
using namespace chartoon::player;
namespace fs = std::filesystem;

namespace {

const Face& face() {
    static Face f = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    return f;
}

AnimationSource animation() {
    return AnimationSource(loadAnimation(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim"));
}

// Keeps a digest of every frame, in the order given.
class DigestWriter final : public FrameWriter {
public:
    void write(const ExportFrame& f, std::shared_ptr<void>) override {
        order.push_back(f.index);
        const RasterCanvas* pixels = f.pixels;
        std::uint64_t h = 1469598103934665603ull;
        for (int y = 0; y < pixels->height(); ++y) {
            const unsigned char* row = pixels->data() + static_cast<std::ptrdiff_t>(y) * pixels->stride();
            for (int x = 0; x < pixels->width() * 4; ++x) h = (h ^ row[x]) * 1099511628211ull;
        }
        digests.push_back(h);
    }
    void finish() override { finished = true; }
    std::string describe() const override { return "memory"; }
    std::vector<std::size_t> order;
    std::vector<std::uint64_t> digests;
    bool finished = false;
};

// A mono 16-bit WAV of a tone, written by hand so that the test needs no encoder.
void writeWav(const fs::path& file, double seconds, int rate) {
    const auto n = static_cast<std::uint32_t>(seconds * rate);
    std::ofstream out(file, std::ios::binary);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    out << "RIFF";
    u32(36 + n * 2);
    out << "WAVEfmt ";
    u32(16); u16(1); u16(1); u32(static_cast<std::uint32_t>(rate)); u32(static_cast<std::uint32_t>(rate) * 2); u16(2); u16(16);
    out << "data";
    u32(n * 2);
    for (std::uint32_t i = 0; i < n; ++i) u16(static_cast<std::uint16_t>(static_cast<std::int16_t>(8000 * std::sin(i * 0.05))));
}

} // namespace

TEST_CASE("frame counts and times") {
    CHECK(frameCount(0, 6, 25) == 151);
    CHECK(frameCount(1, 2, 10) == 11);
    CHECK(frameCount(0, 0.999, 1) == 1);
    CHECK(frameCount(2, 1, 25) == 0);
}

TEST_CASE("frames are the same with one thread or many, and come in order") {
    AnimationSource src = animation();
    ExportOptions o;
    o.width = 160;
    o.height = 120;
    o.fps = 10;
    o.background = face().background;
    DigestWriter one, many;
    o.threads = 1;
    exportFrames(face(), src, o, one, false, true);
    o.threads = 4;
    ExportSummary s = exportFrames(face(), src, o, many, false, true);
    CHECK(s.threads == 4);
    CHECK(one.digests == many.digests);
    REQUIRE(many.order.size() == 61);
    for (std::size_t i = 0; i < many.order.size(); ++i) CHECK(many.order[i] == i);
    CHECK(many.finished);
    // And the frames differ: the face moves.
    CHECK(one.digests[0] != one.digests[25]);
}

TEST_CASE("an exported frame is the face posed at that frame's time") {
    AnimationSource src = animation();
    ExportOptions o;
    o.width = 200;
    o.height = 250;
    o.fps = 4;
    o.from = 2;
    o.to = 3;
    o.background = face().background;
    auto dir = test::outputDir() / "sequence";
    fs::remove_all(dir);
    exportToFile(test::plugins(), face(), src, o, dir / "frame_%03d.png");
    REQUIRE(fs::exists(dir / "frame_004.png"));
    CHECK_FALSE(fs::exists(dir / "frame_005.png"));
    // Frame 2 is t = 2.5: render that pose directly and compare.
    ParameterValues v(face().profile);
    src.valuesAt(2.5, v);
    RasterCanvas direct(200, 250);
    renderPose(pose(face(), v), direct, fitTransform(face().width, face().height, 200, 250), face().background);
    RasterCanvas frame = RasterCanvas::readPng(dir / "frame_002.png");
    CHECK(test::compareImages(frame, direct, 1, {}).differing == 0);
}

TEST_CASE("an exporter is told the values posed, and one that fails is named with its plugin") {
    // mouth.open driven to 5, past its max of 1: the face is posed at 1, and the writer told 1.
    Animation a;
    a.channel("mouth.open").knots = {{0, 5}, {1, 5}};
    AnimationSource src(a);
    struct Seen {
        std::vector<double> open;
        bool finished = false;
    };
    auto seen = std::make_shared<Seen>();
    struct Writer : FrameWriter {
        std::shared_ptr<Seen> seen;
        int failAt;
        void write(const ExportFrame& f, std::shared_ptr<void>) override {
            if (static_cast<int>(f.index) == failAt) throw std::runtime_error("the disk is on fire");
            seen->open.push_back(f.values->get("mouth.open"));
        }
        void finish() override { seen->finished = true; }
        std::string describe() const override { return "test"; }
    };
    auto registryWith = [&](int failAt) {
        auto r = std::make_unique<Registry>();
        ExporterType t;
        t.id = "test.values";
        t.pluginId = "org.example.careless";
        t.extensions = {".vals"};
        t.open = [seen, failAt](const fs::path&, const ExportFormat&) {
            auto w = std::make_unique<Writer>();
            w->seen = seen;
            w->failAt = failAt;
            return w;
        };
        r->addExporter(t);
        return r;
    };
    ExportOptions o;
    o.fps = 4;
    o.to = 1;
    const fs::path out = test::outputDir() / "told.vals";
    exportToFile(*registryWith(-1), face(), src, o, out);
    REQUIRE(seen->open.size() == 5);
    for (double v : seen->open) CHECK(v == 1);
    CHECK(seen->finished);
    // A writer that throws at frame 2: the export fails saying whose writer, not finished.
    *seen = {};
    try {
        exportToFile(*registryWith(2), face(), src, o, out);
        FAIL("the failure was not reported");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains("told.vals") && Catch::Contains("exporter 'test.values' (plugin 'org.example.careless') failed: the disk is on fire"));
    }
    CHECK(seen->open.size() == 2);
    CHECK_FALSE(seen->finished);
}

TEST_CASE("SVG sequences hold one document per frame") {
    AnimationSource src = animation();
    ExportOptions o;
    o.fps = 2;
    o.to = 1;
    auto dir = test::outputDir() / "svg-sequence";
    fs::remove_all(dir);
    exportToFile(test::plugins(), face(), src, o, dir / "f%d.svg");
    for (int i = 0; i < 3; ++i) CHECK_THAT(test::readFile(dir / ("f" + std::to_string(i) + ".svg")), Catch::Contains("<svg"));
    CHECK_THROWS_WITH(exportToFile(test::plugins(), face(), src, o, dir / "%d_%d.png"), Catch::Contains("exactly one frame number"));
    CHECK_THROWS_WITH(exportToFile(test::plugins(), face(), src, o, dir / "%04d.bmp"), Catch::Contains("no exporter writes this"));
    CHECK_THROWS_WITH(exportToFile(test::plugins(), face(), src, o, dir / "frame.png"), Catch::Contains("frame number in its name, like frame_%04d.png"));
}

TEST_CASE("MP4, WebM and GIF have the frames and the duration asked for") {
    AnimationSource src = animation();
    struct Case { const char* name; const char* codec; double fps; };
    for (Case c : {Case{"v.mp4", "h264", 25}, Case{"v.webm", "vp9", 25}, Case{"v.gif", "gif", 10}}) {
        INFO(c.name);
        ExportOptions o;
        o.width = 161; // odd: H.264 rounds it up, VP9 and GIF keep it
        o.height = 120;
        o.fps = c.fps;
        o.to = 2;
        o.background = face().background;
        auto file = test::outputDir() / c.name;
        fs::remove(file);
        exportToFile(test::plugins(), face(), src, o, file);
        VideoInfo info = probeVideo(file);
        CHECK(info.videoCodec == c.codec);
        CHECK(info.frames == static_cast<long>(frameCount(0, 2, c.fps)));
        CHECK(info.fps == Approx(c.fps));
        CHECK(info.duration == Approx(static_cast<double>(info.frames) / c.fps).margin(0.11));
        CHECK(info.height == 120);
        CHECK(info.width == (c.codec == std::string("h264") ? 162 : 161));
        // No temporary file is left beside it.
        int others = 0;
        for (const auto& e : fs::directory_iterator(test::outputDir()))
            if (e.path().filename().string().rfind(".v.tmp", 0) == 0) ++others;
        CHECK(others == 0);
    }
}

TEST_CASE("sound is muxed into MP4 and WebM, cut to the video's length") {
    auto wav = test::outputDir() / "tone.wav";
    writeWav(wav, 3.0, 22050);
    AnimationSource src = animation();
    for (const char* name : {"sound.mp4", "sound.webm"}) {
        INFO(name);
        ExportOptions o;
        o.width = 96;
        o.height = 96;
        o.fps = 25;
        o.to = 2;
        auto file = test::outputDir() / name;
        o.audio = wav;
        exportToFile(test::plugins(), face(), src, o, file);
        VideoInfo info = probeVideo(file);
        CHECK(info.frames == 51);
        CHECK_FALSE(info.audioCodec.empty());
        CHECK(info.audioDuration == Approx(51.0 / 25).margin(0.08));
    }
    ExportOptions gif;
    gif.audio = wav;
    CHECK_THROWS_WITH(exportToFile(test::plugins(), face(), src, gif, test::outputDir() / "x.gif"), Catch::Contains("Animated GIF holds no sound"));
}

TEST_CASE("OGG and FLAC sound mux as well as WAV") {
    // The ffmpeg command (a test package) turns the generated tone into the other formats.
    auto wav = test::outputDir() / "tone-src.wav";
    writeWav(wav, 1.5, 44100);
    for (const char* ext : {"ogg", "flac"}) {
        INFO(ext);
        auto sound = test::outputDir() / (std::string("tone.") + ext);
        fs::remove(sound);
        const std::string cmd = "ffmpeg -v error -y -i '" + wav.string() + "' '" + sound.string() + "'";
        REQUIRE(std::system(cmd.c_str()) == 0);
        AnimationSource src = animation();
        ExportOptions o;
        o.width = 64;
        o.height = 64;
        o.fps = 10;
        o.to = 1;
        o.audio = sound;
        auto file = test::outputDir() / (std::string("sound-") + ext + ".webm");
        exportToFile(test::plugins(), face(), src, o, file);
        VideoInfo info = probeVideo(file);
        CHECK(info.audioCodec == "opus");
        CHECK(info.audioDuration == Approx(11.0 / 10).margin(0.08));
    }
}

TEST_CASE("a real WAV from a lip-sync tool muxes too") {
    auto wav = fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo/example1.wav";
    INFO("the real data must be there (CI has ../shared/realdata): " << wav);
    REQUIRE(fs::exists(wav));
    AnimationSource src = animation();
    ExportOptions o;
    o.width = 64;
    o.height = 64;
    o.fps = 12;
    o.to = 1;
    o.audio = wav;
    auto file = test::outputDir() / "papagayo.mp4";
    exportToFile(test::plugins(), face(), src, o, file);
    CHECK(probeVideo(file).audioCodec == "aac");
}

TEST_CASE("a failed export leaves no file behind") {
    AnimationSource src = animation();
    ExportOptions o;
    o.width = 64;
    o.height = 64;
    auto file = test::outputDir() / "broken.mp4";
    fs::remove(file);
    o.audio = test::outputDir() / "no-such-sound.wav";
    CHECK_THROWS_WITH(exportToFile(test::plugins(), face(), src, o, file), Catch::Contains("the sound file does not exist"));
    CHECK_FALSE(fs::exists(file));
}

TEST_CASE("live sources: each owns its parameters, the latest push wins, frames never tear") {
    const Face& f = face();
    LiveMixer mixer(f.profile);
    auto mouth = mixer.addSource("lip-sync", {"mouth.open", "mouth.smile"});
    auto eyes = mixer.addSource("tracker", {"gaze.x", "gaze.y"});
    CHECK_THROWS_WITH(mixer.addSource("other", {"gaze.x"}), Catch::Contains("belongs to another source"));
    CHECK_THROWS_WITH(mixer.addSource("other", {"nose.x"}), Catch::Contains("no parameter 'nose.x'"));
    CHECK_THROWS_WITH(mouth->push({{"gaze.x", 1}}), Catch::Contains("does not own parameter 'gaze.x'"));
    mouth->push({{"mouth.open", 0.25}});
    mouth->push({{"mouth.open", 0.5}});
    CHECK(mixer.snapshot().get("mouth.open") == 0.5);
    CHECK(mixer.snapshot().get("eye.left.open") == 1); // untouched: neutral

    // Each source pushes pairs that belong together; no snapshot may see half a push. The
    // pairs start equal, so any difference the reader sees is a torn frame.
    mouth->push({{"mouth.open", 0}, {"mouth.smile", 0}});
    eyes->push({{"gaze.x", 0}, {"gaze.y", 0}});
    std::atomic<bool> stop{false};
    std::atomic<long> torn{0}, seen{0};
    auto writer = [&](std::shared_ptr<LiveSource> s, std::string a, std::string b) {
        for (int i = 0; i < 20000 && !stop; ++i) s->push({{a, i % 100 / 100.0}, {b, i % 100 / 100.0}});
    };
    std::thread w1(writer, mouth, "mouth.open", "mouth.smile");
    std::thread w2(writer, eyes, "gaze.x", "gaze.y");
    std::thread reader([&] {
        for (int i = 0; i < 5000; ++i) {
            ParameterValues v = mixer.snapshot();
            if (v.get("mouth.open") != v.get("mouth.smile") || v.get("gaze.x") != v.get("gaze.y")) ++torn;
            ++seen;
            // And a frame can be posed from it at once.
            if (i % 500 == 0) (void)pose(f, v);
        }
    });
    reader.join();
    stop = true;
    w1.join();
    w2.join();
    CHECK(seen == 5000);
    CHECK(torn == 0);
    CHECK(mixer.version() > 2);
}

TEST_CASE("a video that starts later in the animation starts as far into its sound") {
    // One second of silence, then a tone: exported from 1 s, the sound is loud from the start.
    const auto wav = test::outputDir() / "late-tone.wav";
    {
        const int rate = 22050;
        std::ofstream out(wav, std::ios::binary);
        auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
        auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
        const std::uint32_t n = 2 * rate;
        out << "RIFF";
        u32(36 + n * 2);
        out << "WAVEfmt ";
        u32(16); u16(1); u16(1); u32(rate); u32(rate * 2); u16(2); u16(16);
        out << "data";
        u32(n * 2);
        for (std::uint32_t i = 0; i < n; ++i)
            u16(static_cast<std::uint16_t>(static_cast<std::int16_t>(i < static_cast<std::uint32_t>(rate) ? 0 : 12000 * std::sin(i * 0.05))));
    }
    AnimationSource src = animation();
    ExportOptions o;
    o.width = 64;
    o.height = 64;
    o.fps = 10;
    o.from = 1;
    o.to = 1.9;
    o.audio = wav;
    const auto file = test::outputDir() / "late-sound.mp4";
    exportToFile(test::plugins(), face(), src, o, file);
    // The first 0.3 s of the muxed sound, decoded by the ffmpeg command (a test package).
    const auto raw = test::outputDir() / "late-sound.raw";
    const std::string cmd = "ffmpeg -v error -y -i '" + file.string() + "' -t 0.3 -f s16le -ac 1 '" + raw.string() + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string pcm = test::readFile(raw);
    REQUIRE(pcm.size() > 1000);
    double sum = 0;
    const std::size_t n = pcm.size() / 2;
    for (std::size_t i = 0; i < n; ++i) {
        std::int16_t v;
        std::memcpy(&v, pcm.data() + 2 * i, 2);
        sum += static_cast<double>(v) * v;
    }
    // A 12000-amplitude sine has an RMS of 8485; the silence before it, 0.
    CHECK(std::sqrt(sum / static_cast<double>(n)) > 4000);
}

TEST_CASE("a GIF without a background is transparent where the face is not") {
    AnimationSource src = animation();
    ExportOptions o;
    o.width = 80;
    o.height = 100;
    o.fps = 5;
    o.to = 1;
    const auto file = test::outputDir() / "clear.gif";
    exportToFile(test::plugins(), face(), src, o, file); // no background: transparent
    const auto png = test::outputDir() / "clear-frame.png";
    const std::string cmd = "ffmpeg -v error -y -i '" + file.string() + "' -vf \"select=eq(n\\,3)\" -vframes 1 '" + png.string() + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    RasterCanvas frame = RasterCanvas::readPng(png);
    CHECK(frame.pixel(1, 1).a == 0);   // a corner, outside the head
    CHECK(frame.pixel(40, 50).a == 255); // the face
}
