// The live protocols' decoders and encoders (plugins live-ascii, live-trackers, live-vmc)
// through the registry, as the player uses them: packets written byte by byte from the
// protocols' documented layouts (docs/live-protocol.md), the recorded Live Link Face packets
// of ../shared/realdata, and every kind of broken packet.
#include "test_support.hpp"

#include <chartoon/live_source.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/mapping/mapper.hpp>

#include <catch2/catch.hpp>

#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <map>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

const fs::path recording = fs::path(CHARTOON_REALDATA_DIR) / "livelink-udp-llv/debug-all-blendshapes.gesichter";

using Bytes = std::vector<unsigned char>;

struct Seen {
    std::string subject;
    std::vector<std::string> channels;
    std::uint64_t layout = 0;
    std::vector<double> values;
    double time = 0;
    double operator[](const std::string& c) const {
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (channels[i] == c) return values[i];
        FAIL("no channel " << c);
        return 0;
    }
};

struct Sink final : LiveFrameSink {
    std::vector<Seen> frames;
    void frame(const LiveFrame& f) override {
        frames.push_back({std::string(f.subject), *f.channels, f.layout, {f.values.begin(), f.values.end()}, f.time});
    }
};

const LiveSourceType& protocol(const std::string& name) {
    const LiveSourceType* t = test::plugins().liveSourceFor(name);
    REQUIRE(t != nullptr);
    return *t;
}

Bytes text(const std::string& s) { return Bytes(s.begin(), s.end()); }

LiveDecode decode(LiveDecoder& d, const Bytes& b, Sink& sink, std::string* problem = nullptr) { return d.decode(b, sink, problem); }

void be32(Bytes& b, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<unsigned char>(v >> s));
}
void le32(Bytes& b, std::uint32_t v) {
    for (int s = 0; s <= 24; s += 8) b.push_back(static_cast<unsigned char>(v >> s));
}
void lef(Bytes& b, float f) { le32(b, std::bit_cast<std::uint32_t>(f)); }
void bef(Bytes& b, float f) { be32(b, std::bit_cast<std::uint32_t>(f)); }

Bytes gunzip(const fs::path& file) {
    gzFile in = gzopen(file.c_str(), "rb");
    REQUIRE(in != nullptr);
    Bytes out;
    unsigned char buf[65536];
    for (int n; (n = gzread(in, buf, sizeof buf)) > 0;) out.insert(out.end(), buf, buf + n);
    gzclose(in);
    return out;
}

// The datagrams of an LLV recording, read here from its documented container.
std::vector<Bytes> recordedDatagrams() {
    REQUIRE(fs::exists(recording)); // CI always has ../shared
    const Bytes all = gunzip(recording);
    REQUIRE(all.size() > 5);
    const std::uint32_t count = (std::uint32_t(all[1]) << 24) | (std::uint32_t(all[2]) << 16) | (std::uint32_t(all[3]) << 8) | all[4];
    std::vector<Bytes> out;
    std::size_t at = 5;
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint32_t n = (std::uint32_t(all[at]) << 24) | (std::uint32_t(all[at + 1]) << 16) | (std::uint32_t(all[at + 2]) << 8) | all[at + 3];
        at += 4;
        out.emplace_back(all.begin() + static_cast<long>(at), all.begin() + static_cast<long>(at + n));
        at += n;
    }
    CHECK(at == all.size());
    return out;
}

} // namespace

TEST_CASE("the registry has the four live protocols, with their ports and transports") {
    CHECK(protocol("ascii").defaultPort == 7000);
    CHECK(protocol("ascii").transports == std::vector<std::string>{"udp", "tcp"});
    CHECK(protocol("livelink").defaultPort == 11111);
    CHECK(protocol("openseeface").defaultPort == 11573);
    CHECK(protocol("vmc").defaultPort == 39539);
    CHECK(test::plugins().liveSourceFor("LiveLink") == &protocol("livelink")); // any case
    CHECK(test::plugins().liveSourceFor("osc") == nullptr);
}

TEST_CASE("ascii: a header names the channels, each row is a frame, '-' says nothing") {
    auto d = protocol("ascii").createDecoder();
    Sink s;
    CHECK(decode(*d, text("# fps 30\nframe\ttime\tmouth.open\tgaze.x\n"), s) == LiveDecode::Consumed);
    CHECK(decode(*d, text("0\t0.5\t0.25\t-1\n1 0.5333 - 0.5\r\n"), s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 2);
    CHECK(s.frames[0].channels == std::vector<std::string>{"mouth.open", "gaze.x"});
    CHECK(s.frames[0].time == 0.5);
    CHECK(s.frames[0]["mouth.open"] == 0.25);
    CHECK(s.frames[0]["gaze.x"] == -1);
    CHECK(std::isnan(s.frames[1]["mouth.open"]));
    CHECK(s.frames[1]["gaze.x"] == 0.5);
    CHECK(s.frames[1].time == 0.5333);
    CHECK(s.frames[1].layout == s.frames[0].layout);

    // The same header again (a sender repeats it for late listeners) keeps the layout.
    CHECK(decode(*d, text("frame time mouth.open gaze.x\n2 0.6 1 1\n"), s) == LiveDecode::Frames);
    CHECK(s.frames.back().layout == s.frames[0].layout);
    // A new header is a new layout; a header without frame and time has no time.
    CHECK(decode(*d, text("eye.left.open\n0.5\n"), s) == LiveDecode::Frames);
    CHECK(s.frames.back().layout != s.frames[0].layout);
    CHECK(s.frames.back().channels == std::vector<std::string>{"eye.left.open"});
    CHECK(std::isnan(s.frames.back().time));
}

TEST_CASE("ascii: id=value lines add their channels to the layout") {
    auto d = protocol("ascii").createDecoder();
    Sink s;
    CHECK(decode(*d, text("mouth.open=0.5 time=2\n"), s) == LiveDecode::Frames);
    CHECK(decode(*d, text("gaze.x=-0.25\n"), s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 2);
    CHECK(s.frames[0].channels == std::vector<std::string>{"mouth.open"});
    CHECK(s.frames[0].time == 2);
    CHECK(s.frames[1].channels == std::vector<std::string>{"mouth.open", "gaze.x"});
    CHECK(s.frames[1].layout != s.frames[0].layout);
    CHECK(std::isnan(s.frames[1]["mouth.open"])); // not said again: unchanged
    CHECK(s.frames[1]["gaze.x"] == -0.25);
}

TEST_CASE("ascii: what cannot be read is malformed, says why, and changes nothing") {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"0\t1\t2\n", "before any header"},
        {"frame time a b\n0 0 1\n", "a row of 3 values under a header of 4"},
        {"frame time a b\n0 0 1 x\n", "'x' is not a number"},
        {"frame time a b\n0 0 1 nan\n", "'nan' is not a number"},
        {"frame time a b\n0 0 1 inf\n", "'inf' is not a number"},
        {"a b a\n", "named twice"},
        {"a\x01 b\n", "control character"},
        {"a=1 b\n", "'b' is not id=value"},
        {"=1\n", "'=1' is not id=value"},
        {"a=zz\n", "'zz' is not a number"},
        {std::string("a\0b\n", 4), "control character"},
        // Not UTF-8: a lone continuation byte, a cut sequence, an overlong '/', a surrogate,
        // beyond U+10FFFF, and Latin-1's é.
        {"a\x80 b\n", "not UTF-8"},
        {"a\xc3\n", "not UTF-8"},
        {"a\xc0\xaf b\n", "not UTF-8"},
        {"a\xed\xa0\x80 b\n", "not UTF-8"},
        {"a\xf4\x90\x80\x80 b\n", "not UTF-8"},
        {"caf\xe9 b\n", "not UTF-8"},
        // Rows whose first cell is not a number we read: never headers of numbers, and the
        // reason names that cell and says what is wrong with it.
        {"nan 0.2\n", "'nan' is neither a channel name nor a number: nan and inf are not values"},
        {"-inf 0.2\n", "'-inf' is neither a channel name nor a number: nan and inf are not values"},
        {"0x1p-2 0.2\n", "'0x1p-2' is neither a channel name nor a number: hexadecimal numbers are not values"},
        {"1,5 0.2\n", "'1,5' is neither a channel name nor a number: values are written with a decimal point, not a comma"},
        {"-12,25 0.2\n", "'-12,25' is neither a channel name nor a number: values are written with a decimal point"},
        {"1e400 0\n", "'1e400' is neither a channel name nor a number: it is beyond the range of numbers a value holds"},
        {"1e-400 0\n", "'1e-400' is neither a channel name nor a number: it is beyond the range"},
        // A header cell that is a number after a first cell that is neither.
        {"abc 0.2\n", "'0.2' reads as a number, not a channel name (is it a row of values? its first cell 'abc' is not a number)"},
        {"1,5=2\n", "'1,5' reads as a number, not a channel name"},
        // Values as other programs write them, in a row and in pairs.
        {"a b\n1 1e400\n", "'1e400' is not a number: it is beyond the range"},
        {"a=0,5\n", "'0,5' is not a number: values are written with a decimal point, not a comma (in a=…)"},
        // A channel given twice in pairs, as in a header.
        {"a=1 b=2 a=0\n", "channel 'a' is given twice in the line"},
        // A bare carriage return inside a line (only CRLF's ends one).
        {"mouth.open\rgaze.x\n", "a carriage return inside a line (only \\r\\n ends one) at character 11 of a line"},
        {"a\x07" "b\n", "a control character (0x07) at character 2 of a line"},
        // A long cell is quoted cut between characters, never inside one (39 bytes and a 2-byte é).
        {"a=1 " + std::string(39, 'x') + "\xc3\xa9\n", "'" + std::string(39, 'x') + "…' is not id=value"},
        // A name too long says so.
        {std::string(257, 'n') + " b\n", "a channel name is at most 256 characters, this one 257"},
        {"0.5=1\n", "'0.5' reads as a number, not a channel name"},
    };
    for (const auto& [packet, why] : bad) {
        auto d = protocol("ascii").createDecoder();
        Sink s;
        std::string problem;
        INFO(packet);
        CHECK(decode(*d, text(packet), s, &problem) == LiveDecode::Malformed);
        CHECK_THAT(problem, Catch::Contains(why));
    }
    // A bad row after a good header leaves the header standing.
    auto d = protocol("ascii").createDecoder();
    Sink s;
    // Commas in names that are not numbers stay names.
    CHECK(decode(*d, text("p,1 1,q 1,2,3\n"), s) == LiveDecode::Consumed);
    // A byte order mark before a header is not part of its first name; CRLF ends a line.
    {
        auto bom = protocol("ascii").createDecoder();
        Sink b;
        CHECK(decode(*bom, text("\xEF\xBB\xBFmouth.open gaze.x\r\n0.5 0.25\r\n"), b) == LiveDecode::Frames);
        REQUIRE(b.frames.size() == 1);
        CHECK(b.frames[0].channels == std::vector<std::string>{"mouth.open", "gaze.x"});
        CHECK(b.frames[0]["mouth.open"] == 0.5);
        CHECK(b.frames[0]["gaze.x"] == 0.25);
    }
    CHECK(decode(*d, text("a b\n1 2\n"), s) == LiveDecode::Frames);
    CHECK(decode(*d, text("1 2 3\n"), s) == LiveDecode::Malformed);
    CHECK(decode(*d, text("3 4\n"), s) == LiveDecode::Frames);
    CHECK(s.frames.back()["b"] == 4);
    // Too many channels: in pairs, in a header far too wide, and in a header of one more than
    // the 4096 allowed (frame and time are not channels: 4096 channels with them are fine).
    std::string wide;
    for (int i = 0; i < 5000; ++i) wide += "c" + std::to_string(i) + " ";
    CHECK(decode(*d, text(wide + "\n"), s) == LiveDecode::Malformed);
    std::string header = "frame time";
    for (int i = 0; i < 4096; ++i) header += " c" + std::to_string(i);
    CHECK(decode(*d, text(header + "\n"), s) == LiveDecode::Consumed);
    std::string problem;
    CHECK(decode(*d, text(header.substr(11) + " c4096\n"), s, &problem) == LiveDecode::Malformed);
    CHECK_THAT(problem, Catch::Contains("more than 4096 channels"));
    // Other scripts are fine as names and values' neighbours.
    auto u = protocol("ascii").createDecoder();
    CHECK(decode(*u, text("Mund.öffnen 口 \xf0\x9f\x98\x80\n0.5 1 0\n"), s) == LiveDecode::Frames);
    CHECK(s.frames.back()["Mund.öffnen"] == 0.5);
    CHECK(s.frames.back()["口"] == 1);
}

TEST_CASE("ascii: what the encoder sends reads back exactly, with the header again every second") {
    const std::vector<std::string> channels = {"mouth.open", "bad name", "gaze.x", "time"};
    Diagnostics warnings;
    auto e = protocol("ascii").createEncoder(channels, &warnings);
    CHECK(warnings.warnings().size() == 2); // a name with a space, and "time"
    auto d = protocol("ascii").createDecoder();
    Sink s;
    std::vector<std::vector<unsigned char>> packets;
    int headers = 0;
    for (int k = 0; k < 61; ++k) {
        const double t = k / 30.0;
        const std::vector<double> values = {1.0 / 3 + k, 7, k % 2 ? std::nan("") : -2.5e-7 * k, 0};
        e->encode(t, values, packets);
        REQUIRE(packets.size() == 1);
        const std::string p(packets[0].begin(), packets[0].end());
        headers += p.rfind("frame\ttime\tmouth.open\tgaze.x\n", 0) == 0;
        REQUIRE(decode(*d, packets[0], s) == LiveDecode::Frames);
        const Seen& f = s.frames.back();
        CHECK(f.time == t);
        CHECK(f["mouth.open"] == 1.0 / 3 + k);
        if (k % 2) CHECK(std::isnan(f["gaze.x"]));
        else CHECK(f["gaze.x"] == -2.5e-7 * k);
    }
    CHECK(headers == 3); // at 0 s, 1 s and 2 s
    CHECK_THROWS_WITH(protocol("ascii").createEncoder({"a b"}, nullptr), Catch::Contains("none of the channels"));
}

TEST_CASE("Live Link Face: the recorded packets decode in ARKit's order, each blendshape swept in turn") {
    const auto packets = recordedDatagrams();
    REQUIRE(packets.size() == 3660);
    auto d = protocol("livelink").createDecoder();
    Sink s;
    for (const auto& p : packets) REQUIRE(decode(*d, p, s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 3660);
    const Seen& first = s.frames.front();
    CHECK(first.subject == "LLV Default Device");
    REQUIRE(first.channels.size() == 61);
    CHECK(first.channels[15] == "JawLeft");
    CHECK(first.channels[21] == "MouthLeft");
    CHECK(first.channels[60] == "RightEyeRoll");
    // Frame 1337 at 60/1, its sub-frame 0.121: the time is within that frame.
    CHECK(first.time >= 1337 / 60.0);
    CHECK(first.time < 1338 / 60.0);
    // Value k sweeps from −1 to +1 over frames 60k … 60k+59; every other value is 0.
    for (std::size_t k : {std::size_t(0), std::size_t(15), std::size_t(17), std::size_t(52), std::size_t(60)}) {
        INFO("value " << k << " " << first.channels[k]);
        CHECK(s.frames[60 * k].values[k] == -1);
        CHECK(s.frames[60 * k + 59].values[k] == 1);
        CHECK(s.frames[60 * k + 30].values[k] == Approx(-1 + 60.0 / 59).margin(1e-6));
        for (std::size_t j = 0; j < 61; ++j)
            if (j != k) CHECK(s.frames[60 * k + 30].values[j] == 0);
    }
}

TEST_CASE("Live Link Face: broken packets are truncated or malformed, a header alone is no face") {
    const Bytes good = recordedDatagrams().front();
    auto d = protocol("livelink").createDecoder();
    Sink s;
    std::size_t truncated = 0, consumed = 0;
    for (std::size_t n = 0; n < good.size(); ++n) {
        const auto r = d->decode(std::span(good.data(), n), s, nullptr);
        truncated += r == LiveDecode::Truncated;
        consumed += r == LiveDecode::Consumed;
        INFO(n);
        CHECK((r == LiveDecode::Truncated || r == LiveDecode::Consumed));
    }
    CHECK(consumed == 1); // 75 bytes: the version, the two names and the frame time
    CHECK(truncated == good.size() - 1);
    CHECK(s.frames.empty());
    auto variant = [&](auto change) {
        Bytes b = good;
        change(b);
        std::string problem;
        const auto r = d->decode(b, s, &problem);
        return std::make_pair(r, problem);
    };
    CHECK(variant([](Bytes& b) { b[0] = 5; }).first == LiveDecode::Malformed);
    CHECK(variant([](Bytes& b) { b.push_back(0); }).second == "bytes after the blendshapes");
    CHECK(variant([](Bytes& b) { b[75] = 62; }).first == LiveDecode::Malformed);
    CHECK(variant([](Bytes& b) { b[1] = 0x7f; }).second == "a device id of more than 1024 bytes");
    CHECK(variant([](Bytes& b) { b[76] = 0x7f, b[77] = 0xc0, b[78] = 0, b[79] = 0; }).second == "a blendshape that is not a number");
    // An older app's 52 values: the rotations are not said.
    Bytes short52(good.begin(), good.begin() + 76 + 52 * 4);
    short52[75] = 52;
    CHECK(d->decode(short52, s, nullptr) == LiveDecode::Frames);
    CHECK(std::isnan(s.frames.back()["HeadYaw"]));
    // Any other count is no packet the app sends: the values would be taken for the wrong shapes.
    Bytes short30(good.begin(), good.begin() + 76 + 30 * 4);
    short30[75] = 30;
    std::string problem;
    CHECK(d->decode(short30, s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "a Live Link Face packet holds 61 values (52 without the rotations), not 30");
}

TEST_CASE("Live Link Face: the encoder's packets have the app's layout and read back") {
    const std::vector<std::string> channels = {"jawOpen", "HeadYaw", "EyeBlinkLeft", "NotAShape"};
    Diagnostics warnings;
    auto e = protocol("livelink").createEncoder(channels, &warnings);
    CHECK(warnings.warnings().size() == 1);
    std::vector<std::vector<unsigned char>> packets;
    e->encode(2.5, std::vector<double>{0.75, -0.125, 0.5, 9}, packets);
    REQUIRE(packets.size() == 1);
    CHECK(packets[0].size() == 1 + 4 + 13 + 4 + 8 + 16 + 1 + 61 * 4);
    CHECK(packets[0][0] == 6);
    auto d = protocol("livelink").createDecoder();
    Sink s;
    REQUIRE(decode(*d, packets[0], s) == LiveDecode::Frames);
    CHECK(s.frames[0]["JawOpen"] == 0.75);
    CHECK(s.frames[0]["HeadYaw"] == -0.125);
    CHECK(s.frames[0]["EyeBlinkLeft"] == 0.5);
    CHECK(s.frames[0]["TongueOut"] == 0);
    CHECK(s.frames[0].time == Approx(2.5));
    CHECK(s.frames[0].subject == "chartoon");
}

namespace {
// One OpenSeeFace face record as facetracker.py packs it (little-endian, no padding).
Bytes openSeeFaceRecord(int id, std::uint8_t success, float eulerX, float eulerY, float eulerZ) {
    Bytes b;
    const double time = 12.5;
    const auto t = std::bit_cast<std::uint64_t>(time);
    for (int s = 0; s < 64; s += 8) b.push_back(static_cast<unsigned char>(t >> s));
    le32(b, static_cast<std::uint32_t>(id));
    lef(b, 640), lef(b, 480);
    lef(b, 0.9f), lef(b, 0.2f); // right eye open, left eye half
    b.push_back(success);
    lef(b, 0.01f);
    for (float q : {0.f, 0.f, 0.f, 1.f}) lef(b, q);
    lef(b, eulerX), lef(b, eulerY), lef(b, eulerZ);
    for (float x : {1.f, 2.f, 30.f}) lef(b, x);
    for (int i = 0; i < 68; ++i) lef(b, i < 34 ? 0.25f : 0.75f);
    for (int i = 0; i < 68 * 2 + 70 * 3; ++i) lef(b, 0.5f);
    for (int i = 0; i < 14; ++i) lef(b, static_cast<float>(i) / 16);
    return b;
}
} // namespace

TEST_CASE("OpenSeeFace: a face record's fields, and the head's angles turned to the face") {
    Bytes p = openSeeFaceRecord(3, 1, -170, 10, 95);
    REQUIRE(p.size() == 1785);
    const Bytes second = openSeeFaceRecord(4, 0, 0, 0, 0);
    p.insert(p.end(), second.begin(), second.end());
    auto d = protocol("openseeface").createDecoder();
    Sink s;
    REQUIRE(decode(*d, p, s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 2);
    const Seen& f = s.frames[0];
    CHECK(f.subject == "3");
    CHECK(f.time == 12.5);
    CHECK(f["width"] == 640);
    CHECK(f["eye_open_r"] == Approx(0.9));
    CHECK(f["eye_open_l"] == Approx(0.2));
    CHECK(f["success"] == 1);
    CHECK(f["confidence"] == Approx(0.5)); // the mean of 34 × 0.25 and 34 × 0.75
    CHECK(f["translation_z"] == 30);
    // Raw (x, y, z) = (−170, 10, 95): pitch −(x + 180) = −10, yaw −y = −10, roll z − 90 = 5.
    CHECK(f["head_pitch"] == Approx(-10));
    CHECK(f["head_yaw"] == Approx(-10));
    CHECK(f["head_roll"] == Approx(5));
    CHECK(f["eye_l"] == 0);
    CHECK(f["eyebrow_steepness_l"] == 2.0 / 16); // the third feature
    CHECK(f["mouth_wide"] == 13.0 / 16);
    // No pose found: the head is not said; the eyes and features still are.
    CHECK(s.frames[1].subject == "4");
    CHECK(std::isnan(s.frames[1]["head_yaw"]));
    CHECK(std::isnan(s.frames[1]["quaternion_w"]));
    CHECK(s.frames[1]["eye_open_r"] == Approx(0.9));
}

TEST_CASE("OpenSeeFace: a datagram is whole records or nothing") {
    const Bytes good = openSeeFaceRecord(0, 1, -180, 0, 90);
    auto d = protocol("openseeface").createDecoder();
    Sink s;
    std::string why;
    CHECK(d->decode(std::span(good.data(), 1784), s, &why) == LiveDecode::Truncated);
    CHECK(why == "its last face record is cut short: 1784 of 1785 bytes (after 0 whole)");
    // One record and a byte more: cut short too, the same kind of drop (not malformed).
    Bytes longer = good;
    longer.push_back(0);
    CHECK(d->decode(longer, s, &why) == LiveDecode::Truncated);
    CHECK(why == "its last face record is cut short: 1 of 1785 bytes (after 1 whole)");
    Bytes flag = good;
    flag[28] = 2;
    CHECK(decode(*d, flag, s) == LiveDecode::Malformed);
    // A NaN in the second record refuses the first too.
    Bytes two = good;
    Bytes bad = good;
    lef(bad, 0);
    bad.resize(1785);
    std::memcpy(bad.data() + 33, "\x00\x00\xc0\x7f", 4);
    two.insert(two.end(), bad.begin(), bad.end());
    std::string problem;
    CHECK(decode(*d, two, s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "a face record with a value that is not a number");
    CHECK(s.frames.empty());
    CHECK(decode(*d, {}, s) == LiveDecode::Truncated);
}

TEST_CASE("OpenSeeFace: the encoder's records read back") {
    auto e = protocol("openseeface").createEncoder({"mouth_open", "head_yaw", "eye_open_l"}, nullptr);
    std::vector<std::vector<unsigned char>> packets;
    e->encode(1.5, std::vector<double>{0.5, 20, 0.25}, packets);
    REQUIRE(packets[0].size() == 1785);
    auto d = protocol("openseeface").createDecoder();
    Sink s;
    REQUIRE(decode(*d, packets[0], s) == LiveDecode::Frames);
    CHECK(s.frames[0]["mouth_open"] == 0.5);
    CHECK(s.frames[0]["head_yaw"] == Approx(20));
    CHECK(s.frames[0]["head_pitch"] == Approx(0).margin(1e-4));
    CHECK(s.frames[0]["eye_open_l"] == 0.25);
    CHECK(s.frames[0]["eye_open_r"] == 1);
    CHECK(s.frames[0].time == 1.5);
}

namespace {
// OSC by hand (OSC 1.0): strings NUL-padded to 4 bytes, big-endian arguments.
void oscString(Bytes& b, const std::string& s) {
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
    while (b.size() % 4) b.push_back(0);
}
Bytes oscMessage(const std::string& path, const std::string& types, const std::vector<std::string>& strings, const std::vector<float>& floats) {
    Bytes b;
    oscString(b, path);
    oscString(b, "," + types);
    std::size_t si = 0, fi = 0;
    for (char t : types) {
        if (t == 's') oscString(b, strings[si++]);
        else if (t == 'f') bef(b, floats[fi++]);
        else if (t == 'i') be32(b, static_cast<std::uint32_t>(static_cast<int>(floats[fi++])));
    }
    return b;
}
Bytes oscBundle(const std::vector<Bytes>& elements) {
    Bytes b;
    oscString(b, "#bundle");
    be32(b, 0), be32(b, 1);
    for (const auto& e : elements) {
        be32(b, static_cast<std::uint32_t>(e.size()));
        b.insert(b.end(), e.begin(), e.end());
    }
    return b;
}
} // namespace

TEST_CASE("VMC: blendshape values become a frame at Apply, in bundles nested or not") {
    auto d = protocol("vmc").createDecoder();
    Sink s;
    CHECK(decode(*d, oscMessage("/VMC/Ext/Blend/Val", "sf", {"Blink_L"}, {0.5f}), s) == LiveDecode::Consumed);
    CHECK(decode(*d, oscMessage("/VMC/Ext/Blend/Val", "si", {"A"}, {1}), s) == LiveDecode::Consumed);
    CHECK(decode(*d, oscMessage("/VMC/Ext/Blend/Apply", "", {}, {}), s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 1);
    CHECK(s.frames[0].channels == std::vector<std::string>{"Blink_L", "A"});
    CHECK(s.frames[0]["Blink_L"] == 0.5);
    CHECK(s.frames[0]["A"] == 1);

    // A bundle in a bundle, with the time and a bone; values not sent again are not said.
    const Bytes inner = oscBundle({oscMessage("/VMC/Ext/Blend/Val", "sf", {"A"}, {0.25f}), oscMessage("/VMC/Ext/OK", "i", {}, {1})});
    const float s15 = static_cast<float>(std::sin(M_PI / 12)), c15 = static_cast<float>(std::cos(M_PI / 12));
    const Bytes outer = oscBundle({oscMessage("/VMC/Ext/T", "f", {}, {3.5f}), inner,
                                   oscMessage("/VMC/Ext/Bone/Pos", "sfffffff", {"Head"}, {0, 0, 0, 0, s15, 0, c15}),
                                   oscMessage("/VMC/Ext/Bone/Pos", "sfffffff", {"Hips"}, {0, 1, 0, 0, 0, 0, 1}),
                                   oscMessage("/VMC/Ext/Blend/Apply", "", {}, {})});
    CHECK(decode(*d, outer, s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 2);
    const Seen& f = s.frames[1];
    CHECK(f.time == 3.5);
    CHECK(std::isnan(f["Blink_L"]));
    CHECK(f["A"] == 0.25);
    // A quaternion turning 30° about y (up) is a yaw of 30°.
    CHECK(f["Head.yaw"] == Approx(30).margin(1e-4));
    CHECK(f["Head.pitch"] == Approx(0).margin(1e-4));
    CHECK(f["Head.roll"] == Approx(0).margin(1e-4));
    CHECK(std::find(f.channels.begin(), f.channels.end(), "Hips.yaw") == f.channels.end()); // not a face bone
    CHECK(f.layout != s.frames[0].layout);
}

TEST_CASE("VMC: what is not OSC, or not VMC's arguments, is malformed") {
    auto d = protocol("vmc").createDecoder();
    Sink s;
    std::string problem;
    CHECK(decode(*d, text("hello"), s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "not an OSC message or bundle");
    Bytes cut = oscBundle({oscMessage("/VMC/Ext/Blend/Apply", "", {}, {})});
    cut.pop_back();
    CHECK(decode(*d, cut, s, &problem) == LiveDecode::Malformed);
    // What liblo refuses is said in words, not its error number.
    CHECK(decode(*d, text(std::string("/a\0\0ff\0\0", 8)), s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "an OSC message liblo cannot read: a type tag string that does not start with ','");
    Bytes longer = oscMessage("/VMC/Ext/Blend/Apply", "", {}, {});
    longer.insert(longer.end(), 4, 0);
    CHECK(decode(*d, longer, s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "an OSC message liblo cannot read: its arguments do not fill the message (bytes left over, or too few for the type tags)");
    Bytes huge = oscBundle({});
    be32(huge, 0x7ffffff0);
    CHECK(decode(*d, huge, s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "an OSC bundle element of a size that does not fit the packet");
    CHECK(decode(*d, oscMessage("/VMC/Ext/Blend/Val", "ff", {}, {1, 2}), s, &problem) == LiveDecode::Malformed);
    CHECK(decode(*d, oscMessage("/VMC/Ext/Bone/Pos", "sf", {"Head"}, {1}), s, &problem) == LiveDecode::Malformed);
    Bytes deep = oscMessage("/VMC/Ext/Blend/Apply", "", {}, {});
    for (int i = 0; i < 12; ++i) deep = oscBundle({deep});
    CHECK(decode(*d, deep, s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "OSC bundles nested deeper than 8");
    Bytes bad = oscMessage("/VMC/Ext/Blend/Val", "sf", {"A"}, {0});
    std::memcpy(bad.data() + bad.size() - 4, "\x7f\xc0\x00\x00", 4);
    CHECK(decode(*d, bad, s, &problem) == LiveDecode::Malformed);
    CHECK(problem == "a blendshape value that is not a finite number (NaN or infinite)");
    CHECK(s.frames.empty());
    // Other addresses are VMC too, and ignored.
    CHECK(decode(*d, oscMessage("/VMC/Ext/Root/Pos", "sfffffff", {"root"}, {0, 0, 0, 0, 0, 0, 1}), s) == LiveDecode::Consumed);
}

TEST_CASE("VMC: the encoder's bundles read back, head angles through a quaternion") {
    auto e = protocol("vmc").createEncoder({"Blink", "Head.yaw", "Head.pitch", "Head.roll", "Joy"}, nullptr);
    std::vector<std::vector<unsigned char>> packets;
    e->encode(0.75, std::vector<double>{0.5, 20, -10, 5, std::nan("")}, packets);
    auto d = protocol("vmc").createDecoder();
    Sink s;
    REQUIRE(decode(*d, packets[0], s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 1);
    CHECK(s.frames[0].time == 0.75);
    CHECK(s.frames[0]["Blink"] == 0.5);
    CHECK(s.frames[0]["Head.yaw"] == Approx(20).margin(1e-3));
    CHECK(s.frames[0]["Head.pitch"] == Approx(-10).margin(1e-3));
    CHECK(s.frames[0]["Head.roll"] == Approx(5).margin(1e-3));
    CHECK(std::find(s.frames[0].channels.begin(), s.frames[0].channels.end(), "Joy") == s.frames[0].channels.end());
}

TEST_CASE("LLV recordings import as Live Link frames at the stream's rate, gaps held") {
    Diagnostics warnings;
    const ImportedData d = test::plugins().importFile(recording, &warnings);
    REQUIRE(d.frames);
    CHECK(d.frames->fps == 60);
    CHECK(d.frames->columns.size() == 61);
    // 61 sweeps of 60 frames, numbered 61 apart: one frame skipped between sweeps, held.
    CHECK(d.frames->frames() == 61 * 61 - 1);
    CHECK(d.frames->rows[0][0] == -1);
    CHECK(d.frames->rows[59][0] == 1);
    CHECK(d.frames->rows[60] == d.frames->rows[59]); // the skipped frame holds
    CHECK(d.frames->rows[61][1] == -1);
    CHECK(warnings.warnings().empty());

    // A container cut short is refused with what is wrong.
    const Bytes all = gunzip(recording);
    const auto cut = test::outputDir() / "cut.gesichter";
    gzFile out = gzopen(cut.c_str(), "wb");
    gzwrite(out, all.data(), 5 + 10 * 324 + 100);
    gzclose(out);
    CHECK_THAT(test::importError(cut), Catch::Contains("cut.gesichter: the recording ends in frame 11 of 3660"));
}

namespace {

// One frame through a protocol's encoder and decoder, as a sender and the player would see it.
Seen sentAndRead(const std::string& name, const std::vector<std::string>& channels, const std::vector<double>& values) {
    Diagnostics warnings;
    auto e = protocol(name).createEncoder(channels, &warnings);
    std::vector<std::vector<unsigned char>> packets;
    e->encode(0, values, packets);
    auto d = protocol(name).createDecoder();
    Sink s;
    for (const auto& p : packets) REQUIRE(decode(*d, p, s) == LiveDecode::Frames);
    REQUIRE(s.frames.size() == 1);
    return s.frames.back();
}

// The face's values for one decoded frame, through a shipped map; `calibration` frames of
// `rest` come first, for maps whose rests are a take's opening mean.
ParameterValues throughMap(const std::string& mapName, const Face& face, const Seen& rest, const Seen& frame, int calibration) {
    const mapping::MapFile m = mapping::loadMap(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/maps" / mapName);
    Diagnostics bindWarnings;
    mapping::Mapper mapper(m, frame.channels, face.profile, &bindWarnings);
    for (const auto& w : bindWarnings.warnings()) UNSCOPED_INFO(w.what());
    CHECK(bindWarnings.warnings().empty());
    CHECK(mapper.parameters().size() == m.entries.size());
    ParameterValues v(face.profile);
    for (int i = 0; i < calibration; ++i) {
        std::copy(rest.values.begin(), rest.values.end(), mapper.inputs().begin());
        mapper.observe();
        mapper.map(v);
    }
    std::copy(frame.values.begin(), frame.values.end(), mapper.inputs().begin());
    mapper.observe();
    mapper.map(v);
    return v;
}

Face bundledFace(const std::string& name) {
    return loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces" / (name + ".ctface"), test::plugins());
}

} // namespace

TEST_CASE("OpenSeeFace: the shipped maps bind on every bundled face, and on the default face move what they say") {
    const std::vector<std::string> all = {"eye_open_l", "eye_open_r", "eyebrow_updown_l", "eyebrow_updown_r",
                                          "mouth_corner_updown_l", "mouth_corner_updown_r", "mouth_open"};
    // At rest: eyes 0.8 open (the tracker rarely says 1), features at the performer's median (0).
    const Seen rest = sentAndRead("openseeface", all, {0.8, 0.8, 0, 0, 0, 0, 0});
    for (const char* name : {"long", "round"}) {
        INFO(name);
        (void)throughMap(std::string("openseeface-") + name + ".ctmap", bundledFace(name), rest, rest, 10);
    }
    const Face face = bundledFace("default");
    // Left eye shut (1 + 1.4 × (−0.8 + 0.03 dead zone) < 0: shut), right eye half open (0.4:
    // 1 + 1.4 × (−0.4 + 0.03) = 0.482), left brow up 0.5, the corners up 0.25 and 0.75 (smile
    // 0.5), the mouth open 0.5; each less the 0.05 dead zone, the mouth's times 1.2.
    const Seen f = sentAndRead("openseeface", all, {0, 0.4, 0.5, 0, 0.25, 0.75, 0.5});
    const ParameterValues v = throughMap("openseeface-default.ctmap", face, rest, f, 10);
    CHECK(v.at(*face.profile.indexOf("eye.left.open")) == Approx(0));
    CHECK(v.at(*face.profile.indexOf("eye.right.open")) == Approx(0.482));
    CHECK(v.at(*face.profile.indexOf("brow.left.y")) == Approx(0.45));
    CHECK(v.at(*face.profile.indexOf("brow.right.y")) == Approx(0));
    CHECK(v.at(*face.profile.indexOf("mouth.smile")) == Approx(0.45));
    CHECK(v.at(*face.profile.indexOf("mouth.open")) == Approx(1.2 * 0.45));
}

TEST_CASE("VMC: the shipped VRM maps bind on every bundled face, and on the default face show what the avatar shows") {
    const std::vector<std::string> presets = {"Blink", "Blink_L", "Blink_R", "A", "I", "U", "E", "O", "Joy", "Angry",
                                              "Sorrow", "Fun", "LookUp", "LookDown", "LookLeft", "LookRight"};
    const Seen rest = sentAndRead("vmc", presets, std::vector<double>(presets.size(), 0.0));
    for (const char* name : {"long", "round"}) {
        INFO(name);
        (void)throughMap(std::string("vrm-") + name + ".ctmap", bundledFace(name), rest, rest, 0);
    }
    const Face face = bundledFace("default");
    auto value = [&](std::map<std::string, double> set, const std::string& parameter) {
        std::vector<double> values;
        for (const auto& p : presets) values.push_back(set.count(p) ? set[p] : 0.0);
        const ParameterValues v = throughMap("vrm-default.ctmap", face, rest, sentAndRead("vmc", presets, values), 0);
        return v.at(*face.profile.indexOf(parameter));
    };
    // The avatar winks its own left eye: on the screen that is the right one.
    CHECK(value({{"Blink_L", 1}}, "eye.right.open") == Approx(0));
    CHECK(value({{"Blink_L", 1}}, "eye.left.open") == Approx(1));
    CHECK(value({{"Blink", 0.75}}, "eye.left.open") == Approx(0.25));
    // It looks to its left, the screen's right.
    CHECK(value({{"LookLeft", 0.5}}, "gaze.x") == Approx(0.5));
    CHECK(value({{"A", 0.25}, {"O", 0.5}}, "mouth.open") == Approx(0.5));
    CHECK(value({{"Joy", 0.5}, {"Fun", 0.5}}, "mouth.smile") == Approx(0.75));
    CHECK(value({{"Angry", 1}}, "brow.left.y") == Approx(-0.8));
    CHECK(value({{"Sorrow", 1}}, "brow.left.inner") == Approx(0.8));
}
