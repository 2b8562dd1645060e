// chartoon-netfuzz: the player's network doors under attack on loopback (docs/fuzzing.md,
// "The network"). Each mode starts the real thing — live inputs over UDP or TCP, or the
// WebSocket server — and, for --seconds, throws at it what a hostile program on the same
// machine would: mutated and random packets from many ports, floods of new channel names,
// the largest datagrams, connections opened and dropped, handshakes of every wrong kind, data
// a viewer never sends. Meanwhile a performer (or a viewer) does its ordinary work. A run
// fails when the performer loses more than a few frames, when the door stops answering
// afterwards, or when the process's memory grows beyond a bound; each run prints the counts
// and the resident memory before and after.
#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/player/live_input.hpp>
#include <chartoon/websocket/broadcaster.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace chartoon;
using namespace chartoon::player;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

struct Options {
    std::string mode;
    double seconds = 8;
    std::uint64_t seed = 1;
    std::size_t memoryGrowthMiB = 96; // resident memory the attack may add, at most
    std::size_t clients = 200;        // websocket: connections held open at once at the peak
};

std::size_t residentBytes() {
    std::ifstream in("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    in >> pages >> resident;
    return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

double mib(std::size_t bytes) { return static_cast<double>(bytes) / (1 << 20); }

sockaddr_in loopback(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    return a;
}

// Closed with a reset, as a client that vanishes would: no TIME_WAIT is left on this side, so
// a long run does not use up loopback's ports (and then blame the server).
void abandon(int fd) {
    linger l{1, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &l, sizeof l);
    ::close(fd);
}

int connectTo(int type, int port) {
    const int fd = ::socket(AF_INET, type | SOCK_CLOEXEC, 0);
    if (fd < 0) return -1;
    const sockaddr_in a = loopback(port);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

std::vector<std::string> corpus() {
    std::vector<std::string> packets;
    for (const auto& e : fs::directory_iterator(fs::path(CHARTOON_TEST_DATA_DIR) / "live"))
        if (e.path().extension() == ".packet") {
            std::ifstream in(e.path(), std::ios::binary);
            packets.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
    return packets;
}

// What a hostile sender sends next: mutated real packets, random bytes, floods of new names,
// the largest datagrams.
class Attack {
public:
    explicit Attack(std::uint64_t seed) : random_(seed), corpus_(corpus()) {}

    std::string next(std::size_t largest) {
        std::string p;
        switch (pick(8)) {
        case 0: p = corpus_[pick(corpus_.size())]; break;
        case 1: p = mutate(corpus_[pick(corpus_.size())]); break;
        case 2: // a header of new names and a row: each sender's and each face's tables
            for (int c = 0, n = 1 + static_cast<int>(pick(40)); c < n; ++c) p += (c ? " n" : "n") + std::to_string(random_());
            p += "\n1\n";
            break;
        case 3: // id=value pairs of new names
            for (int c = 0, n = 1 + static_cast<int>(pick(20)); c < n; ++c) p += (c ? " k" : "k") + std::to_string(random_()) + "=0.5";
            p += "\n";
            break;
        case 4: p.assign(pick(2) ? largest : pick(largest + 1), static_cast<char>(pick(256))); break;
        case 5: // a valid header and row of thousands of channels
            for (int c = 0, n = 2000 + static_cast<int>(pick(2000)); c < n; ++c) p += (c ? " c" : "c") + std::to_string(c);
            p += "\n";
            for (int c = 0; c < 2000; ++c) p += c ? " 1" : "1";
            p += "\n";
            p.resize(std::min(p.size(), largest));
            break;
        case 6: p.clear(); break;
        default:
            for (std::size_t i = 0, n = pick(300); i < n; ++i) p += static_cast<char>(pick(256));
        }
        return p;
    }

    std::size_t pick(std::size_t n) { return n ? static_cast<std::size_t>(random_() % n) : 0; }

private:
    std::string mutate(std::string s) {
        for (int m = 0, n = 1 + static_cast<int>(pick(6)); m < n; ++m) {
            if (s.empty()) s = "x";
            const std::size_t at = pick(s.size());
            switch (pick(4)) {
            case 0: s[at] = static_cast<char>(pick(256)); break;
            case 1: s.erase(at, pick(s.size() - at + 1)); break;
            case 2: s.insert(at, s.substr(pick(s.size()), pick(64))); break;
            default: s.insert(at, std::string(pick(16), static_cast<char>(pick(256))));
            }
        }
        return s;
    }

    std::mt19937_64 random_;
    std::vector<std::string> corpus_;
};

const Face& face() {
    static const Face f = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    return f;
}

// The performer drives a face of one parameter of its own, which no hostile packet names: its
// mixer's pushes are the performer's frames, counted exactly.
const Profile& performerProfile() {
    static const Profile p = [] {
        Profile profile;
        Parameter only;
        only.id = "netfuzz.performer";
        profile.add(only);
        return profile;
    }();
    return p;
}

LiveTarget targetOf(LiveMixer& mixer, const Profile& profile) {
    LiveTarget t;
    t.name = "netfuzz";
    t.mixer = &mixer;
    t.profile = &profile;
    t.hold = -1;
    return t;
}

std::string describe(const LiveInputStats& s) {
    return std::to_string(s.packets) + " read, " + std::to_string(s.frames) + " frames, dropped " + std::to_string(s.malformed) + " malformed, " +
           std::to_string(s.truncated) + " truncated, " + std::to_string(s.oversized) + " oversized, " + std::to_string(s.flooded) + " flooding, " +
           std::to_string(s.kernelDropped) + " by the kernel; " + std::to_string(s.senders) + " senders";
}

int findings = 0;
void finding(const std::string& what) {
    ++findings;
    std::cout << "FINDING: " << what << "\n";
}

// A performer sending a frame every 20 ms until told to stop; its frames are counted by the
// pushes they make into the face (the attack's channels are not the face's).
struct Performer {
    std::atomic<bool> done{false};
    std::atomic<long> sent{0};
    std::thread thread;
    void start(int fd) {
        thread = std::thread([this, fd] {
            const std::string header = "netfuzz.performer\n";
            ::send(fd, header.data(), header.size(), MSG_NOSIGNAL);
            for (long i = 0; !done; ++i) {
                const std::string row = (i % 2 ? "0.25" : "0.75") + std::string("\n");
                if (::send(fd, row.data(), row.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(row.size())) ++sent;
                std::this_thread::sleep_for(20ms);
            }
        });
    }
    void stop() {
        done = true;
        if (thread.joinable()) thread.join();
    }
};

// Live inputs over UDP: one per protocol; the performer speaks ascii.
int fuzzUdp(const Options& o) {
    const std::vector<std::string> protocols = {"ascii", "livelink", "openseeface", "vmc"};
    LiveMixer mixer(performerProfile()), faceMixer(face().profile);
    std::vector<std::unique_ptr<LiveInput>> inputs;
    for (const auto& p : protocols) {
        inputs.push_back(std::make_unique<LiveInput>(p, *test::plugins().liveSourceFor(p), parseEndpoint("udp://127.0.0.1:0", 0)));
        // The face too, so that the attack's frames drive one (and its tables fill).
        if (p == "ascii") inputs.back()->addTarget(targetOf(mixer, performerProfile()));
        inputs.back()->addTarget(targetOf(faceMixer, face().profile));
        inputs.back()->start();
    }
    const std::size_t before = residentBytes();
    Performer performer;
    const int performerFd = connectTo(SOCK_DGRAM, inputs[0]->bound().port);
    std::this_thread::sleep_for(50ms);
    const auto pushedBefore = mixer.version();
    performer.start(performerFd);
    // The performer is at work when the attack begins (one that comes later finds the places
    // of an input taken by senders that look like performers: see docs/player.md).
    for (int i = 0; i < 200 && mixer.version() == pushedBefore; ++i) std::this_thread::sleep_for(10ms);

    // 64 hostile sockets (64 senders), round robin over the inputs.
    Attack attack(o.seed);
    std::vector<int> sockets;
    for (int i = 0; i < 64; ++i) sockets.push_back(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    std::vector<sockaddr_in> targets;
    for (const auto& in : inputs) targets.push_back(loopback(in->bound().port));
    long packets = 0;
    std::size_t peak = before;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
    while (std::chrono::steady_clock::now() < until) {
        for (int burst = 0; burst < 256; ++burst) {
            const std::string p = attack.next(65507);
            const auto& to = targets[attack.pick(targets.size())];
            ::sendto(sockets[attack.pick(sockets.size())], p.data(), p.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&to), sizeof to);
            ++packets;
        }
        peak = std::max(peak, residentBytes());
    }
    performer.stop();
    for (int s : sockets) ::close(s);
    std::this_thread::sleep_for(200ms);
    const long performed = static_cast<long>(mixer.version() - pushedBefore);

    // After the attack, quiet for 2 s, a new sender is heard.
    std::this_thread::sleep_for(2100ms);
    const auto pushedLater = mixer.version();
    const int late = connectTo(SOCK_DGRAM, inputs[0]->bound().port);
    const std::string hello = "netfuzz.performer=0.5\n";
    bool heard = false;
    for (int i = 0; i < 50 && !heard; ++i) {
        ::send(late, hello.data(), hello.size(), 0);
        std::this_thread::sleep_for(20ms);
        heard = mixer.version() > pushedLater;
    }
    ::close(late);
    ::close(performerFd);
    const std::size_t after = residentBytes();
    for (std::size_t i = 0; i < inputs.size(); ++i) std::cout << "  " << protocols[i] << ": " << describe(inputs[i]->stats()) << "\n";
    for (auto& in : inputs) in->stop();

    std::cout << "fuzz-net udp: " << packets << " hostile packets in " << o.seconds << " s; resident memory " << mib(before) << " MiB before, "
              << mib(peak) << " MiB at most, " << mib(after) << " MiB after; the performer's frames: " << performed << " of " << performer.sent << "\n";
    if (performed + 2 < performer.sent * 95 / 100) finding("the performer lost more than 5% of its frames");
    if (!heard) finding("a sender after the attack was not heard");
    if (peak > before + (o.memoryGrowthMiB << 20)) finding("resident memory grew by more than " + std::to_string(o.memoryGrowthMiB) + " MiB");
    return findings;
}

// Live input over TCP: connections opened, fed garbage and long lines, dropped mid-line.
int fuzzTcp(const Options& o) {
    LiveMixer mixer(performerProfile()), faceMixer(face().profile);
    LiveInput in("ascii", *test::plugins().liveSourceFor("ascii"), parseEndpoint("tcp://127.0.0.1:0", 0));
    in.addTarget(targetOf(mixer, performerProfile()));
    in.addTarget(targetOf(faceMixer, face().profile));
    in.start();
    const int port = in.bound().port;
    const std::size_t before = residentBytes();
    const int performerFd = connectTo(SOCK_STREAM, port);
    std::this_thread::sleep_for(100ms);
    const auto pushedBefore = mixer.version();
    Performer performer;
    performer.start(performerFd);
    for (int i = 0; i < 200 && mixer.version() == pushedBefore; ++i) std::this_thread::sleep_for(10ms);

    Attack attack(o.seed);
    std::vector<int> open;
    long packets = 0, connections = 0;
    std::size_t peak = before;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
    while (std::chrono::steady_clock::now() < until) {
        if (open.size() < 40 || attack.pick(8) == 0) {
            if (const int fd = connectTo(SOCK_STREAM, port); fd >= 0) {
                ::fcntl(fd, F_SETFL, O_NONBLOCK);
                open.push_back(fd);
                ++connections;
            }
        }
        for (int burst = 0; burst < 64 && !open.empty(); ++burst) {
            std::string p = attack.next(200000);
            if (attack.pick(3)) p += "\n";
            ::send(open[attack.pick(open.size())], p.data(), p.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
            ++packets;
        }
        // Some leave mid-line, some stay quiet.
        if (!open.empty() && attack.pick(4) == 0) {
            const std::size_t k = attack.pick(open.size());
            abandon(open[k]);
            open.erase(open.begin() + static_cast<long>(k));
        }
        peak = std::max(peak, residentBytes());
    }
    performer.stop();
    for (int fd : open) abandon(fd);
    std::this_thread::sleep_for(200ms);
    const long performed = static_cast<long>(mixer.version() - pushedBefore);
    std::this_thread::sleep_for(2100ms);
    const auto pushedLater = mixer.version();
    const int late = connectTo(SOCK_STREAM, port);
    const std::string hello = "netfuzz.performer=0.5\n";
    bool heard = false;
    if (late >= 0) {
        ::send(late, hello.data(), hello.size(), MSG_NOSIGNAL);
        for (int i = 0; i < 100 && !heard; ++i) {
            std::this_thread::sleep_for(20ms);
            heard = mixer.version() > pushedLater;
        }
        ::close(late);
    }
    ::close(performerFd);
    const std::size_t after = residentBytes();
    std::cout << "  ascii over tcp: " << describe(in.stats()) << "\n";
    in.stop();
    std::cout << "fuzz-net tcp: " << packets << " hostile writes on " << connections << " connections in " << o.seconds << " s; resident memory "
              << mib(before) << " MiB before, " << mib(peak) << " MiB at most, " << mib(after) << " MiB after; the performer's frames: " << performed
              << " of " << performer.sent << "\n";
    if (performed + 2 < performer.sent * 95 / 100) finding("the performer lost more than 5% of its frames");
    if (!heard) finding("a connection after the attack was not heard");
    if (peak > before + (o.memoryGrowthMiB << 20)) finding("resident memory grew by more than " + std::to_string(o.memoryGrowthMiB) + " MiB");
    return findings;
}

std::string handshake(const std::string& key = "dGhlIHNhbXBsZSBub25jZQ==", const std::string& extra = {}) {
    return "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: " + key +
           "\r\nSec-WebSocket-Version: 13\r\n" + extra + "\r\n";
}

// What a client got within `wait`, up to `most` bytes.
std::string receive(int fd, std::chrono::milliseconds wait, std::size_t most = 65536) {
    std::string got;
    char buf[4096];
    pollfd p{fd, POLLIN, 0};
    while (got.size() < most && ::poll(&p, 1, static_cast<int>(wait.count())) > 0) {
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n <= 0) break;
        got.append(buf, static_cast<std::size_t>(n));
    }
    return got;
}

// The WebSocket server: handshakes of every wrong kind, data frames, giant headers, clients
// that say half a request and wait, and o.clients connections held at once.
int fuzzWebSocket(const Options& o) {
    websocket::Broadcaster server("127.0.0.1", 0);
    const int port = server.port();
    std::atomic<bool> done{false};
    std::thread frames([&] {
        for (long i = 0; !done; ++i) {
            server.broadcast("mouth.open\n" + std::to_string(i % 2) + "\n");
            std::this_thread::sleep_for(16ms);
        }
    });
    const std::size_t before = residentBytes();
    Attack attack(o.seed);
    std::size_t peak = before;
    long attempts = 0;
    // The peak: o.clients connections at once, each a proper viewer.
    {
        std::vector<int> held;
        for (std::size_t i = 0; i < o.clients; ++i)
            if (const int fd = connectTo(SOCK_STREAM, port); fd >= 0) {
                const std::string h = handshake();
                ::send(fd, h.data(), h.size(), MSG_NOSIGNAL);
                held.push_back(fd);
            }
        std::this_thread::sleep_for(500ms);
        peak = std::max(peak, residentBytes());
        const auto st = server.stats();
        std::cout << "  " << held.size() << " clients at once: " << st.clients << " served, " << st.refused << " refused; resident memory "
                  << mib(residentBytes()) << " MiB\n";
        for (int fd : held) ::close(fd);
    }
    std::vector<int> open;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
    while (std::chrono::steady_clock::now() < until) {
        const int fd = connectTo(SOCK_STREAM, port);
        if (fd < 0) {
            std::this_thread::sleep_for(1ms);
            continue;
        }
        ++attempts;
        std::string say;
        switch (attack.pick(9)) {
        case 0: say = attack.next(4096); break;                                         // not HTTP at all
        case 1: say = handshake("short"); break;                                        // a malformed key
        case 2: say = handshake("dGhlIHNhbXBsZSBub25jZQ==", "Origin: https://evil.example\r\n"); break;
        case 3: say = "GET /../etc/passwd HTTP/1.1\r\nUpgrade: websocket\r\n\r\n"; break;
        case 4: say = handshake("dGhlIHNhbXBsZSBub25jZQ==", "X-Big: " + std::string(20000, 'a') + "\r\n"); break;
        case 5: say = "GET / HTTP/1.1\r\nHost: 127."; break;                             // half a request, then silence
        case 6: {                                                                        // a viewer that sends data
            say = handshake();
            std::string payload = attack.next(3000);
            say += static_cast<char>(0x82);
            say += static_cast<char>(0x80 | 126);
            say += static_cast<char>((payload.size() >> 8) & 255);
            say += static_cast<char>(payload.size() & 255);
            say += std::string("\1\2\3\4") + payload;
            break;
        }
        case 7: { // a frame announcing 16 MiB
            say = handshake();
            say += std::string("\x81\xff\x00\x00\x00\x00\x01\x00\x00\x00\1\2\3\4", 14) + std::string(60000, 'x');
            break;
        }
        default: say = handshake(); // a proper viewer
        }
        ::send(fd, say.data(), say.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        open.push_back(fd);
        if (open.size() > 100 || attack.pick(3) == 0) {
            const std::size_t k = attack.pick(open.size());
            abandon(open[k]);
            open.erase(open.begin() + static_cast<long>(k));
        }
        peak = std::max(peak, residentBytes());
    }
    for (int fd : open) abandon(fd);
    std::this_thread::sleep_for(300ms);
    // After it, a viewer is served and gets frames.
    bool served = false;
    int fd = -1;
    for (int i = 0; i < 100 && fd < 0; ++i)
        if ((fd = connectTo(SOCK_STREAM, port)) < 0) std::this_thread::sleep_for(50ms);
    if (fd >= 0) {
        const std::string h = handshake("dGhlIHNhbXBsZSBub25jZQ==", "Origin: http://127.0.0.1:8000\r\n");
        ::send(fd, h.data(), h.size(), MSG_NOSIGNAL);
        const std::string got = receive(fd, 1000ms, 4096);
        served = got.rfind("HTTP/1.1 101", 0) == 0 && got.find("mouth.open") != std::string::npos;
        ::close(fd);
    }
    done = true;
    frames.join();
    const std::size_t after = residentBytes();
    const auto st = server.stats();
    std::cout << "fuzz-net websocket: " << attempts << " hostile connections in " << o.seconds << " s (" << st.accepted << " accepted, " << st.refused
              << " refused or closed); resident memory " << mib(before) << " MiB before, " << mib(peak) << " MiB at most, " << mib(after)
              << " MiB after\n";
    if (!served) finding("a viewer after the attack was not served");
    if (peak > before + (o.memoryGrowthMiB << 20)) finding("resident memory grew by more than " + std::to_string(o.memoryGrowthMiB) + " MiB");
    return findings;
}

} // namespace

int main(int argc, char** argv) {
    std::signal(SIGPIPE, SIG_IGN);
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "chartoon-netfuzz: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--seconds") o.seconds = std::stod(value());
        else if (a == "--seed") o.seed = std::stoull(value());
        else if (a == "--memory-growth") o.memoryGrowthMiB = std::stoul(value());
        else if (a == "--clients") o.clients = std::stoul(value());
        else if (a == "--help" || a == "-h") {
            std::cout << "usage: chartoon-netfuzz udp|tcp|websocket [--seconds S] [--seed K] [--memory-growth MIB] [--clients N]\n";
            return 0;
        } else if (o.mode.empty()) o.mode = a;
        else {
            std::cerr << "chartoon-netfuzz: unknown argument " << a << "\n";
            return 2;
        }
    }
    int found = 0;
    if (o.mode == "udp") found = fuzzUdp(o);
    else if (o.mode == "tcp") found = fuzzTcp(o);
    else if (o.mode == "websocket") found = fuzzWebSocket(o);
    else {
        std::cerr << "chartoon-netfuzz: the mode is udp, tcp or websocket\n";
        return 2;
    }
    std::cout << "fuzz-net " << o.mode << ": " << found << " findings\n";
    return found ? 1 : 0;
}
