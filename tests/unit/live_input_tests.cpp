// Live inputs as the player runs them: packets through the limits and a face's map into its
// mixer, over real loopback sockets (UDP and TCP) and through the same path without one;
// silent sources fading; sources that share a face; and `chartoon send` into
// `chartoon play --headless --record` (docs/player.md, "Live sources").
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/player/live_input.hpp>

#include <catch2/catch.hpp>

#include <fstream>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <random>
#include <cmath>
#include <thread>

using namespace chartoon;
using namespace chartoon::player;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const Face& face() {
    static const Face f = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    return f;
}

const LiveSourceType& ascii() { return *test::plugins().liveSourceFor("ascii"); }

std::span<const unsigned char> bytes(const std::string& s) { return {reinterpret_cast<const unsigned char*>(s.data()), s.size()}; }

LiveTarget target(LiveMixer& mixer, std::optional<mapping::MapFile> map = std::nullopt) {
    LiveTarget t;
    t.name = "test";
    t.mixer = &mixer;
    t.profile = &face().profile;
    t.map = std::move(map);
    t.hold = -1;
    return t;
}

using test::eventually;

class Sender {
public:
    Sender(const Endpoint& e) : tcp_(e.transport == "tcp") {
        fd_ = ::socket(AF_INET, tcp_ ? SOCK_STREAM : SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(e.port));
        ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
        REQUIRE(::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    }
    ~Sender() { ::close(fd_); }
    void send(const std::string& s) { REQUIRE(::send(fd_, s.data(), s.size(), 0) == static_cast<ssize_t>(s.size())); }

private:
    int fd_;
    bool tcp_;
};

} // namespace

TEST_CASE("endpoints: what may be left out, and what is refused") {
    CHECK(parseEndpoint("udp://127.0.0.1:11111", 0).text() == "udp://127.0.0.1:11111");
    CHECK(parseEndpoint("", 7000).text() == "udp://127.0.0.1:7000");
    CHECK(parseEndpoint("7001", 7000).text() == "udp://127.0.0.1:7001");
    CHECK(parseEndpoint("tcp://:7002", 7000).text() == "tcp://127.0.0.1:7002");
    CHECK(parseEndpoint("0.0.0.0", 7000).text() == "udp://0.0.0.0:7000");
    CHECK_THROWS_WITH(parseEndpoint("http://x:1", 0), Catch::Contains("udp:// or tcp://"));
    CHECK_THROWS_WITH(parseEndpoint("udp://localhost:1", 0), Catch::Contains("not an IPv4 address"));
    CHECK_THROWS_WITH(parseEndpoint("udp://127.0.0.1:70000", 0), Catch::Contains("0 to 65535"));
}

TEST_CASE("a live input drives the face's parameters by name, clamped to their ranges") {
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    in.addTarget(target(mixer));
    in.receive(bytes("frame time mouth.open gaze.x nose.size\n0 0 0.5 -3 1\n"), LiveClock::now());
    const auto v = mixer.snapshot();
    CHECK(v.get("mouth.open") == 0.5);
    CHECK(v.get("gaze.x") == -1); // clamped to −1…1
    CHECK(v.get("eye.left.open") == 1); // not sent: neutral
    CHECK(in.stats().frames == 1);
    // The face has no nose.size: it is said, once, and the rest plays.
    REQUIRE(in.messages().size() == 1);
    CHECK(in.messages()[0] == "test: ignored, not parameters of the face: 'nose.size'");
    in.receive(bytes("0 0 0.25 0 1\n"), LiveClock::now());
    CHECK(mixer.snapshot().get("mouth.open") == 0.25);
    // Pairs bring new channels, each a new layout: only the new unknown one is named.
    in.receive(bytes("mouth.opne=1 nose.size=2\n"), LiveClock::now());
    REQUIRE(in.messages().size() == 2);
    CHECK(in.messages()[1] == "test: ignored, not parameters of the face: 'mouth.opne'");
}

TEST_CASE("a live input maps its channels through the face's map, calibrating its rests live") {
    const auto map = mapping::readMapText(R"(<chartoon-map format="1" rest="mean:2">
  <parameter id="mouth.open" expr="jaw" gain="2"/>
  <parameter id="gaze.x" expr="look" rest="0"/>
  <parameter id="nose.size" expr="jaw"/>
</chartoon-map>)", "inline.ctmap");
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    in.addTarget(target(mixer, map));
    in.receive(bytes("jaw look\n0.1 0.5\n"), LiveClock::now());
    in.receive(bytes("0.3 0.5\n"), LiveClock::now()); // the jaw's rest: the mean of 0.1 and 0.3
    in.receive(bytes("0.45 -0.25\n"), LiveClock::now());
    const auto v = mixer.snapshot();
    CHECK(v.get("mouth.open") == Approx(2 * (0.45 - 0.2)));
    CHECK(v.get("gaze.x") == -0.25);
    REQUIRE(in.messages().size() == 1);
    CHECK_THAT(in.messages()[0], Catch::Contains("nose.size"));
}

TEST_CASE("a map none of whose entries fits the source's channels drives nothing, says why, and the input goes on") {
    // A VMC sender whose first frame holds one blendshape: the VRM map's entries each need
    // channels it has not sent. (This once pushed through an empty channel table and crashed.)
    const auto map = mapping::readMapText(R"map(<chartoon-map format="1" combine="add" rest="0">
  <parameter id="mouth.open" expr="max(A, O)"/>
  <parameter id="mouth.smile" expr="Joy"/>
</chartoon-map>)map", "vrm.ctmap");
    LiveMixer mixer(face().profile);
    LiveInput in("vmc", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    in.addTarget(target(mixer, map));
    in.receive(bytes("A\n0.5\n"), LiveClock::now());
    CHECK(in.stats().frames == 1);
    CHECK(mixer.snapshot().get("mouth.open") == 0);
    REQUIRE_FALSE(in.messages().empty());
    CHECK_THAT(in.messages()[0], Catch::Contains("none of the map's 2 entries fits"));
    // Once the channels come, the map binds to the new layout.
    in.receive(bytes("A O Joy\n0.5 0.75 0.25\n"), LiveClock::now());
    CHECK(mixer.snapshot().get("mouth.open") == 0.75);
    CHECK(mixer.snapshot().get("mouth.smile") == 0.25);
}

TEST_CASE("two sources on disjoint parameters share a face; a parameter has one source") {
    LiveMixer mixer(face().profile);
    LiveInput mouth("mouth", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    LiveInput eyes("eyes", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    mouth.addTarget(target(mixer));
    eyes.addTarget(target(mixer));
    mouth.receive(bytes("mouth.open mouth.smile\n0.5 0.25\n"), LiveClock::now());
    eyes.receive(bytes("eye.left.open mouth.smile\n0.125 -1\n"), LiveClock::now());
    const auto v = mixer.snapshot();
    CHECK(v.get("mouth.open") == 0.5);
    CHECK(v.get("mouth.smile") == 0.25); // the mouth source's: it took it first
    CHECK(v.get("eye.left.open") == 0.125);
    REQUIRE(eyes.messages().size() == 1);
    CHECK_THAT(eyes.messages()[0], Catch::Contains("'mouth.smile' is driven by another source"));
}

TEST_CASE("a silent source holds, then fades to neutral") {
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    LiveTarget t = target(mixer);
    t.hold = 1;
    t.fade = 0.5;
    in.addTarget(t);
    const auto t0 = LiveClock::now();
    in.receive(bytes("mouth.open eye.left.open\n1 0\n"), t0);
    ParameterValues v(face().profile);
    auto at = [&](double s) {
        mixer.snapshot(v, t0 + std::chrono::duration_cast<LiveClock::duration>(std::chrono::duration<double>(s)));
        return std::make_pair(v.get("mouth.open"), v.get("eye.left.open"));
    };
    CHECK(at(0.9) == std::make_pair(1.0, 0.0));
    CHECK(at(1.25).first == Approx(0.5)); // half way through the fade
    CHECK(at(1.25).second == Approx(0.5)); // the eye's neutral is open (1)
    CHECK(at(1.5) == std::make_pair(0.0, 1.0));
    CHECK(at(60) == std::make_pair(0.0, 1.0));
    // It speaks again: its values are back at once.
    in.receive(bytes("0.75 0.25\n"), t0 + 61s);
    CHECK(at(61) == std::make_pair(0.75, 0.25));
}

TEST_CASE("100,000 malformed packets are counted exactly and change nothing") {
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacketsPerSecond = 0; // no flood limit here: every packet is decoded
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    in.receive(bytes("mouth.open\n0.5\n"), LiveClock::now());
    const std::string garbage[] = {"1 2\n", "x=\n", std::string("\0\0\0", 3), "a b a\n"};
    for (int i = 0; i < 100000; ++i) in.receive(bytes(garbage[i % 4]), LiveClock::now());
    const auto s = in.stats();
    CHECK(s.packets == 100001);
    CHECK(s.malformed == 100000);
    CHECK(s.frames == 1);
    CHECK(mixer.snapshot().get("mouth.open") == 0.5);
    // The first few problems are kept to be shown, not all of them.
    CHECK(in.messages().size() <= 3);
    CHECK_THAT(in.messages().front(), Catch::Contains("malformed packet dropped: a row of 2 values under a header of 1"));
    // The overlay's line is the latest reason, the last packet's (a header naming 'a' twice).
    const auto latest = in.latestProblems();
    REQUIRE(latest.size() == 1);
    CHECK(latest[0].first == "malformed");
    CHECK(latest[0].second == "malformed packet dropped: channel 'a' is named twice in the header");
}

TEST_CASE("a decoder's frame with fewer or more values than channels is dropped and counted as malformed, with why") {
    // A careless decoder: two channels, and a frame of one value, then of three, then of two.
    struct Careless : LiveDecoder {
        std::vector<std::string> names{"mouth.open", "mouth.smile"};
        int n = 0;
        LiveDecode decode(std::span<const unsigned char>, LiveFrameSink& sink, std::string*) override {
            static const std::vector<std::vector<double>> sent{{0.9}, {0.8, 0.1, 0.5}, {0.4, 0.2}};
            LiveFrame f;
            f.channels = &names;
            f.layout = 1;
            f.values = sent[static_cast<std::size_t>(n++ % 3)];
            sink.frame(f);
            return LiveDecode::Frames;
        }
    };
    LiveSourceType type;
    type.id = "test.careless";
    type.protocol = "careless";
    type.transports = {"udp"};
    type.createDecoder = [] { return std::make_unique<Careless>(); };
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacketsPerSecond = 0;
    LiveInput in("careless", type, parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    for (int i = 0; i < 3; ++i) in.receive(bytes("x"), LiveClock::now());
    const auto s = in.stats();
    CHECK(s.frames == 1);
    CHECK(s.malformed == 2);
    // Only the whole frame reached the face: not 0.9 for the mouth's opening.
    CHECK(mixer.snapshot().get("mouth.open") == 0.4);
    CHECK(mixer.snapshot().get("mouth.smile") == 0.2);
    REQUIRE_FALSE(in.messages().empty());
    CHECK_THAT(in.messages().front(), Catch::Contains("malformed frame dropped: the decoder gave 1 values for 2 channels"));
}

TEST_CASE("a sender of endless new channel names leaves the player's memory flat") {
    // Headers of 20 new random names each, with a row, as a hostile sender without a map sends
    // them: every name noted as not the face's would be kept for ever (600 MB in 30 s).
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacketsPerSecond = 0;
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    std::mt19937_64 random(7);
    auto flood = [&](int packets) {
        std::string packet;
        for (int p = 0; p < packets; ++p) {
            packet.clear();
            for (int c = 0; c < 20; ++c) packet += (c ? " n" : "n") + std::to_string(random()) + "x" + std::to_string(random());
            packet += "\n1";
            for (int c = 1; c < 20; ++c) packet += " 1";
            packet += "\n";
            in.receive(bytes(packet), LiveClock::now());
        }
    };
    flood(5000); // past every table's bound
    const std::size_t before = test::residentBytes();
    flood(40000); // 800,000 names more: about 80 MB if they were kept
    const std::size_t after = test::residentBytes();
    CHECK(in.stats().frames == 45000);
    CHECK(in.stats().malformed == 0);
    INFO("resident memory before " << before / 1024 << " KiB, after " << after / 1024 << " KiB");
    CHECK(after < before + (8u << 20));
    // What was said: names up to the bound, then once that further ones are not named.
    const auto m = in.messages();
    CHECK(std::count_if(m.begin(), m.end(), [](const std::string& x) { return x.find("further ones are not named") != std::string::npos; }) == 1);
    CHECK(std::count_if(m.begin(), m.end(), [](const std::string& x) { return x.find("no channel is named as a parameter of the face") != std::string::npos; }) == 1);
    // The notes it made leave room for the reasons packets are dropped.
    in.receive(bytes(std::string(70000, 'x')), LiveClock::now());
    const auto later = in.messages();
    CHECK(std::count(later.begin(), later.end(), "oversized packet dropped: 70000 bytes, over the 65507 this input takes") == 1);
}

TEST_CASE("a flood beyond the rate limit is dropped and counted; an oversized packet too") {
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacketsPerSecond = 1000;
    o.maxPacket = 100;
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    const auto t0 = LiveClock::now();
    // 3000 packets in the same instant: a second's worth passes, the rest is flooding.
    for (int i = 0; i < 3000; ++i) in.receive(bytes("mouth.open=0.5\n"), t0);
    CHECK(in.stats().frames == 1000);
    CHECK(in.stats().flooded == 2000);
    // Half a second later, half a second's worth more.
    for (int i = 0; i < 1000; ++i) in.receive(bytes("mouth.open=0.25\n"), t0 + 500ms);
    CHECK(in.stats().frames == 1500);
    in.receive(bytes(std::string(101, 'a')), t0 + 2s);
    CHECK(in.stats().oversized == 1);
    CHECK(in.stats().dropped() == 2501);
    // Each kind says why, once among the messages, and is the overlay's line for that kind.
    const auto m = in.messages();
    CHECK(std::count(m.begin(), m.end(), "packet dropped for flooding: 0.0.0.0:0 sent more than 1000 a second (a burst of up to a second's worth passes)") == 1);
    CHECK(std::count(m.begin(), m.end(), "oversized packet dropped: 101 bytes, over the 100 this input takes") == 1);
    const auto latest = in.latestProblems();
    REQUIRE(latest.size() == 2);
    CHECK(latest[0].first == "flooding");
    CHECK(latest[1].first == "oversized");
    CHECK(latest[1].second == "oversized packet dropped: 101 bytes, over the 100 this input takes");
}

TEST_CASE("a sender that floods is held back alone: the other senders' packets all pass") {
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacketsPerSecond = 1000;
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    const auto t0 = LiveClock::now();
    // Over one second: sender 1 sends 5000 packets, sender 2 one every 1/60 s between them.
    const std::uint64_t flooder = (std::uint64_t{0x7f000001} << 16) | 4000, performer = (std::uint64_t{0x7f000001} << 16) | 4001;
    int performed = 0;
    for (int i = 0; i < 5000; ++i) {
        const auto at = t0 + std::chrono::microseconds(i * 200);
        in.receive(bytes("gaze.x=0.5\n"), at, flooder);
        if (i % 83 == 0) {
            in.receive(bytes("mouth.open=" + std::to_string(performed % 10) + "\n"), at, performer);
            ++performed;
        }
    }
    const auto s = in.stats();
    CHECK(s.packets == 5000 + static_cast<std::uint64_t>(performed));
    // The flooder: a second's burst of 1000, and 1000 a second refilled over the 1 s (less one
    // packet's time) it sent for: 1999 pass.
    CHECK(s.flooded == 5000 - 1999);
    CHECK(s.frames == 1999 + static_cast<std::uint64_t>(performed));
    const auto m = in.messages();
    CHECK(std::count(m.begin(), m.end(), "packet dropped for flooding: 127.0.0.1:4000 sent more than 1000 a second (a burst of up to a second's worth passes)") == 1);
}

TEST_CASE("sixteen squatters sending a packet a second give way to performers, and strangers never replace a performer named in a scene") {
    // A tick every 1/30 s for 6 s. Squatters send one frame a second from the start; from 3.5 s
    // on, 20 newcomers send a frame every tick, as performers do. Times are the packets' own
    // (receive()), so the counts are exact.
    const auto t0 = LiveClock::now();
    const auto at = [&](int tick) { return t0 + std::chrono::microseconds(tick * 1000000 / 30); };
    const std::uint64_t squatter = 1000, newcomer = 2000;

    SECTION("by fairness: a sender decoding fewer than 5 frames a second makes room") {
        LiveMixer mixer(face().profile);
        LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
        in.addTarget(target(mixer));
        for (int tick = 0; tick <= 180; ++tick) {
            if (tick % 30 == 0)
                for (std::uint64_t k = 0; k < 16; ++k) in.receive(bytes("mouth.open=0.1\n"), at(tick), squatter + k);
            if (tick >= 105)
                for (std::uint64_t k = 0; k < 20; ++k) in.receive(bytes("gaze.x=0.5\n"), at(tick), newcomer + k);
        }
        // Each newcomer sends 76 frames (ticks 105 to 180). The first 16 replace the 16
        // squatters, whose 3 later packets each are turned away, as are the 4 newcomers that
        // find only newcomers, too new to judge and then too busy to replace.
        const auto st = in.stats();
        CHECK(st.frames == 16 * 4 + 16 * 76);
        CHECK(st.flooded == 16 * 3 + 4 * 76);
        CHECK(st.senders == 32);
        CHECK(mixer.snapshot().get("gaze.x") == 0.5);
        const auto m = in.messages();
        CHECK(std::count_if(m.begin(), m.end(), [](const std::string& x) {
                  return x.find(", sending fewer than 5 frames a second, made room for ") != std::string::npos;
              }) >= 1);
    }

    SECTION("a performer a face is bound to by name is never replaced, however slow") {
        const LiveSourceType& liveLink = *test::plugins().liveSourceFor("livelink");
        auto encoder = liveLink.createEncoder({"JawOpen"}, nullptr);
        std::vector<std::vector<unsigned char>> packets;
        encoder->encode(0, std::vector<double>{0.5}, packets);
        const std::vector<unsigned char> performer = packets.at(0);
        // The same frame from a subject no face is bound to (the encoder names its subject
        // "chartoon"; a stranger's has another name of the same length).
        std::vector<unsigned char> stranger = performer;
        const std::string name = "chartoon";
        auto it = std::search(stranger.begin(), stranger.end(), name.begin(), name.end());
        REQUIRE(it != stranger.end());
        it = std::search(it + 1, stranger.end(), name.begin(), name.end()); // the device id comes first
        if (it == stranger.end()) it = std::search(stranger.begin(), stranger.end(), name.begin(), name.end());
        std::copy_n(std::string("stranger").begin(), 8, it);

        LiveMixer mixer(face().profile);
        LiveInput in("performer", liveLink, parseEndpoint("udp://127.0.0.1:0", 0));
        LiveTarget t = target(mixer);
        t.subject = "chartoon";
        in.addTarget(std::move(t));
        for (int tick = 0; tick <= 180; ++tick) {
            if (tick % 30 == 0) {
                in.receive(performer, at(tick), squatter);
                for (std::uint64_t k = 1; k < 16; ++k) in.receive(stranger, at(tick), squatter + k);
            }
            if (tick >= 105)
                for (std::uint64_t k = 0; k < 20; ++k) in.receive(stranger, at(tick), newcomer + k);
        }
        // The performer's 7 frames all pass; 15 newcomers replace the 15 strangers and 5 stay out.
        const auto st = in.stats();
        CHECK(st.frames == 7 + 15 * 4 + 15 * 76);
        CHECK(st.flooded == 15 * 3 + 5 * 76);
        CHECK(st.senders == 31);
    }
}

TEST_CASE("UDP: what the kernel drops when the input cannot keep up is counted, and every datagram is accounted for") {
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.receiveBuffer = 4096; // a few datagrams: a burst overflows it
    o.maxPacketsPerSecond = 0;
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    in.start();
    const std::string big = "mouth.open=0.5\n# " + std::string(1000, 'x') + "\n"; // a frame and a comment
    {
        Sender s(in.bound());
        for (int i = 0; i < 20000; ++i) s.send(big);
        // Drops are reported with the next datagram the socket receives.
        std::this_thread::sleep_for(200ms);
        s.send("mouth.open=0.75\n");
        REQUIRE(eventually([&] { return in.stats().packets + in.stats().kernelDropped == 20001; }));
    }
    in.stop();
    const auto st = in.stats();
    INFO(st.packets << " read, " << st.kernelDropped << " dropped by the kernel");
    CHECK(st.kernelDropped > 0);
    CHECK(st.dropped() == st.kernelDropped);
    CHECK(mixer.snapshot().get("mouth.open") == 0.75);
    const auto latest = in.latestProblems();
    REQUIRE(latest.size() == 1);
    CHECK(latest[0].first == "kernel");
}

TEST_CASE("UDP: another socket joining the input's port gets none of the senders' datagrams") {
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    in.addTarget(target(mixer));
    in.start();
    // A program of the same user may join the port's group (the input's own sockets are in
    // it); the kernel would share the datagrams out between the two.
    const int squatter = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    int one = 1;
    REQUIRE(::setsockopt(squatter, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one) == 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(in.bound().port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    REQUIRE(::bind(squatter, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    // 100 senders, one datagram each (each a new source port, hashed apart).
    for (int i = 0; i < 100; ++i) {
        Sender s(in.bound());
        s.send("mouth.open=0.5\n");
    }
    REQUIRE(eventually([&] { return in.stats().packets == 100; }));
    char buf[64];
    int stolen = 0;
    while (::recv(squatter, buf, sizeof buf, 0) > 0) ++stolen;
    ::close(squatter);
    in.stop();
    CHECK(stolen == 0);
    CHECK(in.stats().packets == 100);
}

TEST_CASE("UDP: a sender of large valid datagrams does not starve a performer", "[slow]") {
    // The attacker's datagrams are valid: a header of 3000 channels and a row, 22 KB each, sent
    // as fast as one core can for the 2 s the performer sends a frame every 1/50 s.
    // (A performer whose first datagrams wait in the shared queue behind such a flood may lose
    // them, before its own socket is made: docs/player.md.)
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    in.addTarget(target(mixer));
    in.start();
    std::string header, row;
    for (int c = 0; c < 3000; ++c) {
        header += (c ? " c" : "c") + std::to_string(c);
        row += c ? " 1" : "1";
    }
    const std::string attack = header + "\n" + row + "\n";
    // The performer at work first, as when an attack begins during a performance: its header
    // and a first row heard.
    Sender performer(in.bound());
    performer.send("mouth.open\n0.5\n");
    REQUIRE(eventually([&] { return mixer.version() > 0; }));
    std::atomic<bool> done{false};
    std::atomic<long> attacks{0};
    std::thread attacker([&] {
        Sender s(in.bound());
        while (!done) {
            s.send(attack);
            ++attacks;
        }
    });
    const auto pushedBefore = mixer.version();
    for (int i = 0; i < 100; ++i) {
        performer.send(std::to_string(0.25 + 0.5 * (i % 2)) + "\n");
        std::this_thread::sleep_for(20ms);
    }
    done = true;
    attacker.join();
    std::this_thread::sleep_for(200ms);
    in.stop();
    const auto st = in.stats();
    // The performer's rows each push its value into the face (the attacker's channels are not
    // the face's: they push nothing).
    const auto performed = mixer.version() - pushedBefore;
    INFO(attacks << " attacking datagrams sent; " << st.packets << " read, " << st.frames << " frames, " << st.flooded << " flooding, "
                 << st.kernelDropped << " dropped by the kernel; the performer's values: " << performed << " of 100");
    // Before the input drained its socket in batches and limited bytes, a third came through.
    CHECK(performed >= 98);
    CHECK(st.flooded + st.kernelDropped > 0); // the attacker is counted, not invisible
}

TEST_CASE("TCP: out of file descriptors the input waits instead of spinning, and accepts again afterwards") {
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("tcp://127.0.0.1:0", 0));
    in.addTarget(target(mixer));
    in.start();
    // Clients' sockets made before the limit and connected after it: the kernel completes their
    // handshakes, the input's accept() cannot.
    std::vector<int> clients;
    for (int i = 0; i < 4; ++i) clients.push_back(::socket(AF_INET, SOCK_STREAM, 0));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(in.bound().port));
    ::inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
    const double spent = test::cpuSecondsWithoutDescriptors([&] {
        for (int c : clients) CHECK(::connect(c, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
    });
    INFO("CPU time over 1 s without descriptors: " << spent << " s");
    CHECK(spent < 0.2); // it spun a whole core before
    // Descriptors back, the waiting connections are taken and heard.
    const std::string line = "mouth.open=0.75\n";
    CHECK(::send(clients[0], line.data(), line.size(), 0) == static_cast<ssize_t>(line.size()));
    CHECK(eventually([&] { return in.stats().frames == 1; }));
    for (int c : clients) ::close(c);
    CHECK(mixer.snapshot().get("mouth.open") == 0.75);
    in.stop();
    bool said = false;
    for (const auto& m : in.messages()) said = said || m.find("a connection could not be accepted (Too many open files); trying again in") != std::string::npos;
    CHECK(said);
}

TEST_CASE("over loopback UDP and TCP, each sender with its own header") {
    for (const std::string transport : {"udp", "tcp"}) {
        INFO(transport);
        LiveMixer mixer(face().profile);
        LiveInputOptions o;
        o.maxPacket = 1000;
        LiveInput in("ascii", ascii(), parseEndpoint(transport + "://127.0.0.1:0", 0), o);
        in.addTarget(target(mixer));
        in.start();
        const Endpoint at = in.bound();
        CHECK(at.port != 0);
        {
            Sender a(at), b(at);
            if (transport == "udp") {
                a.send("mouth.open gaze.x\n0.5 0.25\n");
                b.send("gaze.y\n-0.5\n"); // another sender: its header does not change a's
                a.send("0.75 0.125\n");
                a.send(std::string(1500, '7')); // past maxPacket: oversized
            } else {
                // A line may come in pieces, and several lines in one piece.
                a.send("mouth.open gaze.x\n0.5 ");
                a.send("0.25\n0.75 0.125\n");
                b.send("gaze.y=-0.5\n");
                a.send(std::string(1500, '7') + "\n0.75 0.125\n");
            }
            REQUIRE(eventually([&] { return in.stats().frames >= 3 && in.stats().oversized == 1; }));
        }
        in.stop();
        const auto v = mixer.snapshot();
        CHECK(v.get("mouth.open") == 0.75);
        CHECK(v.get("gaze.x") == 0.125);
        CHECK(v.get("gaze.y") == -0.5);
        CHECK(in.stats().malformed == 0);
        CHECK(in.stats().senders == 2);
    }
}

TEST_CASE("TCP: a line too long is oversized by its whole length and a last line without its newline counts and a connection beyond the limit is a packet dropped") {
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacket = 1000;
    o.maxSenders = 2;
    LiveInput in("ascii", ascii(), parseEndpoint("tcp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    in.start();
    const Endpoint at = in.bound();
    {
        auto a = std::make_unique<Sender>(at);
        Sender b(at);
        // A line of 5000 characters and its newline: 5001 bytes, told as such.
        a->send("mouth.open\n" + std::string(5000, '7') + "\n0.5\n");
        b.send("gaze.x=0.25\n");
        REQUIRE(eventually([&] { return in.stats().frames == 2 && in.stats().oversized == 1; }));
        {
            // A third connection while both are heard: closed, and one packet dropped as flooding.
            Sender c(at);
            REQUIRE(eventually([&] { return in.stats().flooded == 1; }));
        }
        CHECK(in.stats().packets == 5);
        // The last line without its newline, then the connection closes: the line counts.
        a->send("0.75");
        a.reset();
        REQUIRE(eventually([&] { return in.stats().frames == 3; }));
    }
    in.stop();
    CHECK(mixer.snapshot().get("mouth.open") == 0.75);
    CHECK(in.stats().packets == 6);
    CHECK(in.stats().malformed == 0);
    const auto m = in.messages();
    CHECK(std::count(m.begin(), m.end(), "oversized packet dropped: 5001 bytes, over the 1000 this input takes") == 1);
    // Named by its peer's address, as a UDP sender is.
    CHECK(std::count_if(m.begin(), m.end(), [](const std::string& x) {
              return x.rfind("the connection from 127.0.0.1:", 0) == 0 &&
                     x.find(", beyond the 2 this input takes, was closed (counted as flooding) until one is quiet for 2 s") != std::string::npos;
          }) == 1);
}

TEST_CASE("a UDP sender beyond the limit is turned away; the senders already heard keep their headers") {
    LiveMixer mixer(face().profile);
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    in.addTarget(target(mixer));
    in.start();
    const Endpoint at = in.bound();
    {
        // 17 senders, one more than an input takes, each a header and a row, then a row each.
        std::vector<std::unique_ptr<Sender>> senders;
        for (int i = 0; i < 17; ++i) senders.push_back(std::make_unique<Sender>(at));
        for (auto& s : senders) {
            s->send("mouth.open\n0.5\n");
            std::this_thread::sleep_for(1ms); // in order
        }
        for (auto& s : senders) {
            s->send("0.25\n");
            std::this_thread::sleep_for(1ms);
        }
        REQUIRE(eventually([&] { return in.stats().packets == 34; }));
        // The first 16 are heard twice each; the 17th's two datagrams are dropped as flooding.
        CHECK(in.stats().frames == 32);
        CHECK(in.stats().malformed == 0);
        CHECK(in.stats().flooded == 2);
        CHECK(in.stats().senders == 16);
        // All quiet for over 2 s, a newcomer takes the room of the one heard from longest ago;
        // that one, coming back, is turned away, and the other 15 still have their headers.
        std::this_thread::sleep_for(2100ms);
        Sender late(at);
        late.send("mouth.open\n0.75\n");
        REQUIRE(eventually([&] { return in.stats().packets == 35; }));
        for (int i = 0; i < 16; ++i) {
            senders[static_cast<std::size_t>(i)]->send("0.25\n");
            std::this_thread::sleep_for(1ms);
        }
        REQUIRE(eventually([&] { return in.stats().packets == 51; }));
    }
    in.stop();
    CHECK(in.stats().frames == 32 + 1 + 15);
    CHECK(in.stats().malformed == 0);
    CHECK(in.stats().flooded == 3);
    CHECK(in.stats().senders == 17);
    bool said = false;
    for (const auto& m : in.messages())
        said = said || (m.rfind("the sender 127.0.0.1:", 0) == 0 && m.find(", beyond the 16 this input takes, was turned away") != std::string::npos);
    CHECK(said);
    // The overlay's lines: who was turned away, and who made room (quiet for over 2 s).
    const auto latest = in.latestProblems();
    REQUIRE(latest.size() == 2);
    CHECK(latest[0].first == "senders");
    CHECK(latest[1].first == "made room");
    CHECK_THAT(latest[1].second, Catch::Contains(", quiet for over 2 s, made room for 127.0.0.1:"));
}

TEST_CASE("a sender that takes an evicted one's place is bound anew, whatever its decoder's layout says") {
    // One place; A is heard, falls quiet, and B takes its place with the same channels in
    // another order. B's decoder counts its layouts from 1 as A's did (and may sit where A's
    // was): the face must still bind B's header, not route B's values by A's.
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxSenders = 1;
    LiveInput in("ascii", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    in.addTarget(target(mixer));
    const auto t0 = LiveClock::now();
    in.receive(bytes("mouth.open gaze.x\n0.25 -0.5\n"), t0, 1);
    CHECK(mixer.snapshot().get("mouth.open") == 0.25);
    in.receive(bytes("gaze.x mouth.open\n0.125 0.75\n"), t0 + 3s, 2);
    CHECK(mixer.snapshot().get("mouth.open") == 0.75);
    CHECK(mixer.snapshot().get("gaze.x") == 0.125);
}

TEST_CASE("a port already taken is refused with the endpoint named") {
    LiveInput first("a", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
    first.start();
    LiveInput second("b", ascii(), first.bound());
    CHECK_THROWS_WITH(second.start(), Catch::Contains("cannot listen on " + first.bound().text()));
    CHECK_THROWS_WITH(LiveInput("c", *test::plugins().liveSourceFor("livelink"), parseEndpoint("tcp://127.0.0.1:0", 0)),
                      Catch::Contains("livelink does not run over tcp"));
}

TEST_CASE("frames never tear: two inputs push pairs into one face while frames are taken") {
    LiveMixer mixer(face().profile);
    LiveInputOptions o;
    o.maxPacketsPerSecond = 0;
    LiveInput mouth("mouth", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    LiveInput eyes("eyes", ascii(), parseEndpoint("udp://127.0.0.1:0", 0), o);
    mouth.addTarget(target(mixer));
    eyes.addTarget(target(mixer));
    mouth.receive(bytes("mouth.open cheeks.blush\n0 0\n"), LiveClock::now());
    eyes.receive(bytes("eye.left.open eye.right.open\n0 0\n"), LiveClock::now());
    std::atomic<bool> done{false};
    auto push = [&](LiveInput& in) {
        for (int i = 0; i < 20000; ++i) {
            const std::string v = std::to_string((i % 100) / 100.0);
            in.receive(bytes(v + " " + v + "\n"), LiveClock::now());
        }
    };
    std::thread a(push, std::ref(mouth)), b(push, std::ref(eyes));
    long torn = 0, seen = 0;
    ParameterValues v(face().profile);
    while (!done) {
        mixer.snapshot(v, LiveClock::now());
        torn += v.get("mouth.open") != v.get("cheeks.blush") || v.get("eye.left.open") != v.get("eye.right.open");
        ++seen;
        if (mouth.stats().frames == 20001 && eyes.stats().frames == 20001) done = true;
    }
    a.join();
    b.join();
    CHECK(seen > 0);
    CHECK(torn == 0);
}

TEST_CASE("chartoon send into chartoon play --headless --record: the recorded movie is the sent one, within a frame", "[slow]") {
    // A free port for the player.
    int port = 0;
    {
        LiveInput probe("probe", ascii(), parseEndpoint("udp://127.0.0.1:0", 0));
        probe.start();
        port = probe.bound().port;
    }
    const fs::path dir = test::outputDir() / "send-play";
    fs::create_directories(dir);
    const fs::path sent = dir / "sent.ctmovie", recorded = dir / "recorded.ctmovie";
    const std::string src = CHARTOON_SOURCE_DIR;
    REQUIRE(test::runChartoon("sample " + src + "/repertoire/animations/default.ctanim --fps 30 -o " + sent.string()).status == 0);
    test::CommandResult played;
    std::thread player([&] {
        played = test::runChartoon("play " + src + "/repertoire/faces/default.ctface --live ascii --listen udp://127.0.0.1:" + std::to_string(port) +
                                   " --headless --fps 30 --duration 7.5 --hold -1 --record " + recorded.string() + " --stats");
    });
    std::this_thread::sleep_for(1s);
    const auto send = test::runChartoon("send " + sent.string() + " --to udp://127.0.0.1:" + std::to_string(port));
    player.join();
    INFO(played.err << played.out << send.err);
    REQUIRE(send.status == 0);
    REQUIRE(played.status == 0);
    CHECK_THAT(played.out, Catch::Contains("181 packets, 181 frames, dropped 0 malformed"));

    const MovieScript a = loadMovieScript(sent), b = loadMovieScript(recorded);
    REQUIRE(b.fps == 30);
    // Each recorded frame shows a sent frame; after the first, the lag between them stays
    // within one frame of time.
    auto rowOf = [](const MovieScript& m, std::size_t i, const std::vector<std::string>& columns) {
        std::vector<double> r;
        for (const auto& c : columns) r.push_back(m.rows[i][static_cast<std::size_t>(m.column(c))]);
        return r;
    };
    const std::vector<std::string> columns = a.columns;
    std::optional<long> lag;
    std::size_t checked = 0;
    for (std::size_t k = 0; k < b.frames(); ++k) {
        const auto row = rowOf(b, k, columns);
        std::vector<long> candidates;
        for (std::size_t j = 0; j < a.frames(); ++j)
            if (rowOf(a, j, columns) == row) candidates.push_back(static_cast<long>(k) - static_cast<long>(j));
        if (!lag) {
            // The first frame that can only be one sent frame fixes the lag.
            if (candidates.size() == 1) lag = candidates.front();
            continue;
        }
        if (static_cast<long>(k) - *lag >= static_cast<long>(a.frames())) break; // the stream has ended
        bool near = false;
        for (long c : candidates) near = near || std::abs(c - *lag) <= 1;
        INFO("recorded frame " << k << ", lag " << *lag);
        CHECK(near);
        ++checked;
    }
    REQUIRE(lag);
    CHECK(checked > 150);
}

TEST_CASE("play and send: a protocol, a listening address, an input or a rate the command line gets wrong exits 2, saying which", "[slow]") {
    const std::string src = CHARTOON_SOURCE_DIR;
    const std::string face = src + "/repertoire/faces/default.ctface", scene = src + "/repertoire/scenes/conversation.ctscene";
    struct Case {
        std::string args, says;
    };
    const std::vector<Case> cases = {
        {"play " + face + " --live osc --headless --duration 0", "--live: no live source speaks protocol 'osc' (loaded: ascii, livelink, openseeface, vmc)"},
        {"play " + face + " --live livelink --listen tcp://127.0.0.1:0 --headless --duration 0", "--listen: livelink does not run over tcp"},
        {"play " + face + " --live ascii --listen udp://localhost:7000 --headless --duration 0", "not an IPv4 address"},
        {"play " + face + " --live ascii --listen udp://127.0.0.1:70000 --headless --duration 0", "70000"},
        {"play " + scene + " --input nobody=udp://127.0.0.1:0 --headless --duration 0", "nobody"},
        // Options that do not go together, or are not for what is played.
        {"play " + scene + " --size 640x360 --headless --duration 0", "a scene has its own size"},
        {"play " + face + " --listen udp://127.0.0.1:7000 --headless --duration 0", "--listen says where a --live source listens; give --live with it"},
        {"play " + face + " --input a=b.csv --headless --duration 0", "--input replaces a scene's inputs"},
        {"play " + scene + " " + src + "/repertoire/animations/default.ctanim --headless --duration 0", "a scene names its own sources"},
        {"play " + face + " --size 10x10 --headless --duration 0", "--size is WIDTHxHEIGHT, 16 to 8192 pixels a side, not '10x10'"},
        {"play " + face + " --size 640x360 --listen udp://127.0.0.1:7000", "give --live with it"},
        {"play " + face + " --headless --overlay --duration 0", "--overlay and --full-screen are the window's"},
        {"play " + face + " --headless --full-screen --duration 0", "--overlay and --full-screen are the window's"},
        {"play " + face + " --headless --duration -1", "--duration is 0 or more seconds"},
        {"play " + face + " --live ascii --headless --duration 0 --hold -2", "--hold is seconds from 0 to 3600, or -1 for never, not -2"},
        {"play " + scene + " --input a=udp://127.0.0.1:0 --input a=udp://127.0.0.1:0 --headless --duration 0", "--input a is given twice"},
        {"play " + scene + " --input ann=tcp://127.0.0.1:0 --headless --duration 0", "--input ann: livelink does not run over tcp"},
        {"send " + src + "/repertoire/animations/default.ctanim --to udp://127.0.0.1:9 --duration -1", "--duration is 0 or more seconds"},
        {"play " + scene + " --listen udp://0.0.0.0:5000 --headless --duration 0", "for a scene, --listen is an address for all its inputs (0.0.0.0)"},
        // Origins as browsers send them, or nothing a browser's could ever match.
        {"play " + face + " --headless --duration 0 --ws-origin https://studio.example", "--ws-origin says which pages may read what --serve-ws sends"},
        {"play " + face + " --headless --duration 0 --serve-ws 0 --ws-origin https://studio.example/", "an origin has no path, query or '/' at its end ('/')"},
        {"play " + face + " --headless --duration 0 --serve-ws 0 --ws-origin https://studio.example/app", "an origin has no path, query or '/' at its end ('/app')"},
        {"play " + face + " --headless --duration 0 --serve-ws 0 --ws-origin http://a:99999", "its port is not a number from 1 to 65535"},
        {"play " + face + " --headless --duration 0 --serve-ws 0 --ws-origin 'https://a b'", "its host has a ' '"},
        {"play " + face + " --headless --duration 0 --serve-ws 0 --ws-origin studio.example", "it starts with neither http:// nor https://"},
        // A recording that could not be kept is refused before the performance, not after it.
        {"play " + face + " " + src + "/repertoire/animations/default.ctanim --headless --record /nonexistent-folder/x.mp4", "--record: the folder /nonexistent-folder does not exist"},
        {"play " + face + " " + src + "/repertoire/animations/default.ctanim --headless --record /nonexistent-folder/x.ctmovie", "--record: the folder /nonexistent-folder does not exist"},
        // A rate of 0 is a rate asked for, not the default: refused.
        {"play " + face + " --live ascii --headless --duration 0 --fps 0", "--fps must be from 0.001 to 1000"},
        {"send " + src + "/repertoire/animations/default.ctanim --to udp://127.0.0.1:9 --rate 0", "--rate must be from 0.001 to 1000 frames a second"},
        // Web pages: a port that is none, an address that is not this machine's.
        {"play " + face + " --headless --duration 0 --serve-ws 70000", "--serve-ws: '70000' is not a port (0 to 65535)"},
        {"play " + face + " --headless --duration 0 --serve-ws 192.0.2.1:9000", "--serve-ws: cannot listen for web pages on 192.0.2.1:9000"},
        {"play " + face + " --headless --duration 0 --serve-ws ws://127.0.0.1:x/", "--serve-ws: 'x' is not a port"},
    };
    for (const auto& c : cases) {
        INFO(c.args);
        const auto r = test::runChartoon(c.args);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.says));
        CHECK(r.err.find("listening for") == std::string::npos); // refused before anything listens
    }
}

TEST_CASE("play and send: what is not the command line's fault exits 1, saying what") {
    const std::string src = CHARTOON_SOURCE_DIR;
    // Nothing listening on a TCP port (an ephemeral one taken and let go: nobody has it).
    int port = 0;
    {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
        REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
        socklen_t len = sizeof a;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
        port = ntohs(a.sin_port);
        ::close(fd);
    }
    const auto r = test::runChartoon("send " + src + "/repertoire/animations/default.ctanim --to tcp://127.0.0.1:" + std::to_string(port));
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("tcp://127.0.0.1:" + std::to_string(port) + ": cannot reach it: Connection refused"));
    // No display for the window.
    std::vector<std::pair<std::string, std::string>> kept;
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
        if (const char* v = std::getenv(name)) kept.emplace_back(name, v);
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    const auto w = test::runChartoon("play " + src + "/repertoire/faces/default.ctface");
    for (const auto& [name, v] : kept) ::setenv(name.c_str(), v.c_str(), 1);
    CHECK(w.status == 1);
    CHECK_THAT(w.err, Catch::Contains("no display to open the player window on (DISPLAY is not set); --headless plays without a window"));
}

TEST_CASE("play --headless --loop plays its files again from the start until its --duration", "[slow]") {
    // A ramp of one second: 0 at the start, 1 at its end, held there when it is not looped.
    const fs::path dir = test::outputDir() / "play-loop";
    fs::create_directories(dir);
    const fs::path ramp = dir / "ramp.ctmovie", recorded = dir / "recorded.ctmovie";
    std::string text = "# fps 10\nframe\ttime\tmouth.open\n";
    for (int i = 0; i <= 10; ++i) text += std::to_string(i) + "\t" + std::to_string(i / 10.0) + "\t" + std::to_string(i / 10.0) + "\n";
    { std::ofstream(ramp) << text; }
    const std::string face = std::string(CHARTOON_SOURCE_DIR) + "/repertoire/faces/default.ctface";
    const auto r = test::runChartoon("play " + face + " " + ramp.string() + " --headless --loop --fps 10 --duration 2.5 --record " + recorded.string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    const MovieScript m = loadMovieScript(recorded);
    const int c = m.column("mouth.open");
    REQUIRE(c >= 0);
    REQUIRE(m.frames() >= 20);
    // Past the first second, the ramp has started again: a low value after a high one.
    bool restarted = false;
    for (std::size_t i = 12; i < m.frames(); ++i)
        restarted = restarted || (m.rows[i][static_cast<std::size_t>(c)] < 0.5 && m.rows[i - 1][static_cast<std::size_t>(c)] > 0.5);
    CHECK(restarted);
    // Each pass shows every frame, the last one too, for its tenth of a second: a pass lasts
    // 1.1 s (11 frames), so in 2.5 s the top of the ramp is shown twice (at 1.0 and 2.1 s).
    int tops = 0;
    for (const auto& row : m.rows) tops += row[static_cast<std::size_t>(c)] == 1 ? 1 : 0;
    CHECK(tops == 2);
    // Without --loop it ends with the file.
    const auto once = test::runChartoon("play " + face + " " + ramp.string() + " --headless --fps 10 --record " + recorded.string());
    REQUIRE(once.status == 0);
    CHECK(loadMovieScript(recorded).frames() <= 12);
}
