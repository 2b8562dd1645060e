#include "live_binding.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/player/live_input.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <linux/filter.h>
#include <linux/sock_diag.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>

namespace chartoon::player {

namespace {

constexpr std::size_t keptMessages = 64;
constexpr int pollMilliseconds = 50; // how soon stop() is noticed

struct Sender {
    std::unique_ptr<LiveDecoder> decoder;
    LiveClock::time_point lastSeen{};
    // TCP: the connection and the bytes of a line not yet ended.
    int fd = -1;
    std::string pending;
    bool skipping = false;     // inside an oversized line, until its end
    std::size_t skipped = 0;   // its bytes so far
    // Each sender's own rate limit: one that floods does not silence the others.
    double tokens = 0;
    LiveClock::time_point refilled{};
    std::string who;         // for messages: its address, or its connection's
    std::string floodReason; // made once, told when a flood starts (not for each packet of it)
    bool flooding = false;   // its last packet was over the limit
    std::string peer;        // TCP: the connection's address and port
    std::uint64_t serial = 0; // which sender of the input's this is, in order of arrival
    // UDP: `fd` is the sender's own socket, once tried; the kernel's drops on it seen so far.
    bool ownTried = false;
    std::uint32_t dropsSeen = 0;
    // Its bytes' own rate limit, as for packets: large valid packets cost the most to decode.
    double byteTokens = 0;
    // How useful it is, for choosing whom a newcomer replaces when the input is full: frames
    // decoded, decaying with a time constant of fairnessSeconds.
    LiveClock::time_point firstSeen{}, activityAt{};
    double activity = 0;
    bool named = false; // it sent frames of a performer a face is bound to by name (a scene's subject)
};

constexpr double fairnessSeconds = 2;
// A sender that decodes fewer frames a second than this, once heard for fairnessSeconds, gives
// way to a newcomer when the input is full: a performer sends a frame every video frame, a
// squatter keeping a place one packet a second does not.
constexpr double minFramesPerSecond = 5;

std::string addressText(const sockaddr_in& a) {
    const std::uint32_t ip = ntohl(a.sin_addr.s_addr);
    return std::to_string(ip >> 24) + "." + std::to_string((ip >> 16) & 255) + "." + std::to_string((ip >> 8) & 255) + "." +
           std::to_string(ip & 255) + ":" + std::to_string(ntohs(a.sin_port));
}

std::uint64_t senderKey(const sockaddr_in& a) {
    return (std::uint64_t(ntohl(a.sin_addr.s_addr)) << 16) | ntohs(a.sin_port);
}

} // namespace

struct LiveInput::Impl final : LiveFrameSink {
    const LiveSourceType& type;
    Endpoint endpoint;
    LiveInputOptions options;
    std::vector<std::unique_ptr<LiveBinding>> bindings;
    std::map<std::uint64_t, Sender> senders;
    std::map<std::uint64_t, LiveClock::time_point> evicted; // senders that made room, and when
    std::optional<std::uint64_t> lastTurnedAway;              // the sender told it was turned away last
    int listenFd = -1;
    std::thread thread;
    std::atomic<bool> stopping{false};
    std::atomic<std::uint64_t> packets{0}, frames{0}, malformed{0}, truncated{0}, oversized{0}, flooded{0}, senderCount{0}, kernelDropped{0};
    Sender* current = nullptr; // whose packet is being decoded
    LiveClock::time_point acceptRestUntil{};       // TCP: out of descriptors, accept() waits until then
    std::chrono::milliseconds acceptRest{0};
    std::vector<std::string> subjects; // the performers faces are bound to by name
    std::atomic<LiveClock::rep> lastPacket{0};
    std::uint32_t listenDropsSeen = 0;
    std::uint64_t serials = 0;
    LiveClock::time_point dropsCounted{};
    mutable std::mutex messagesMutex;
    std::vector<std::string> messages;
    std::map<std::string, int> problemCounts;
    std::vector<std::pair<std::string, std::string>> latest; // each kind of drop's last reason, in the order first seen
    std::string problem;

    Impl(const LiveSourceType& t, Endpoint e, LiveInputOptions o) : type(t), endpoint(std::move(e)), options(o) {}

    // For messages: a UDP sender's address and port (its key); a TCP connection's are its peer's.
    static std::string senderName(std::uint64_t key) {
        sockaddr_in a{};
        a.sin_addr.s_addr = htonl(static_cast<std::uint32_t>(key >> 16));
        a.sin_port = htons(static_cast<std::uint16_t>(key & 0xffff));
        return addressText(a);
    }

    // What binding and the senders' comings and goings say: half the notes at most, so that
    // the reasons for drops (explain) always have room among them.
    void note(const std::string& m) {
        std::lock_guard lock(messagesMutex);
        if (notes < keptMessages / 2 && std::find(messages.begin(), messages.end(), m) == messages.end()) {
            messages.push_back(m);
            ++notes;
        }
    }
    std::size_t notes = 0;

    void frame(const LiveFrame& given) override {
        // A frame must say (or leave NaN) a value per channel: one with fewer or more was
        // decoded wrong, and reading it would give its values to the wrong channels.
        if (!given.channels || given.values.size() != given.channels->size()) {
            ++malformed;
            explain("malformed", "malformed frame dropped: the decoder gave " + std::to_string(given.values.size()) + " values for " +
                                     std::to_string(given.channels ? given.channels->size() : 0) + " channels" +
                                     (current ? " (from " + current->who + ")" : std::string()));
            return;
        }
        ++frames;
        // A decoder's layouts count from 1, and a new sender's decoder may sit where an evicted
        // one's did: the sender's own number is folded in, so that a face binds anew for it.
        LiveFrame f = given;
        if (current) f.layout = given.layout + (current->serial << 40);
        if (current) {
            current->activity = frameActivity(*current, arrivalNow) + 1;
            current->activityAt = arrivalNow;
            if (!f.subject.empty() && std::find(subjects.begin(), subjects.end(), f.subject) != subjects.end()) current->named = true;
        }
        for (auto& b : bindings) b->frame(f);
    }

    LiveClock::time_point arrivalNow{};

    // Its frames a second lately (decayed to `now`).
    static double frameActivity(const Sender& s, LiveClock::time_point now) {
        if (s.activityAt == LiveClock::time_point{}) return 0;
        const double age = std::max(0.0, std::chrono::duration<double>(now - s.activityAt).count());
        return s.activity * std::exp(-age / fairnessSeconds);
    }

    // Whom a newcomer replaces when the input is full, if anyone: a sender silent for 2 s, else
    // the one decoding the fewest frames a second if that is below minFramesPerSecond and it
    // has been heard long enough to tell. A performer a face is bound to by name is never
    // replaced by a stranger while it sends.
    std::map<std::uint64_t, Sender>::iterator giveWay(LiveClock::time_point now) {
        auto silent = senders.end(), slow = senders.end();
        double slowest = minFramesPerSecond;
        for (auto it = senders.begin(); it != senders.end(); ++it) {
            const Sender& s = it->second;
            if (now - s.lastSeen > std::chrono::seconds(2)) {
                if (silent == senders.end() || s.lastSeen < silent->second.lastSeen) silent = it;
                continue;
            }
            if (s.named || now - s.firstSeen < std::chrono::duration<double>(fairnessSeconds)) continue;
            const double rate = frameActivity(s, now) / fairnessSeconds;
            if (rate < slowest) slowest = rate, slow = it;
        }
        return silent != senders.end() ? silent : slow;
    }

    // A token bucket per sender: a steady stream up to the limit passes, a burst of up to a
    // second's worth too.
    enum class Admit { Yes, TooManyPackets, TooManyBytes };
    Admit admit(Sender& s, std::size_t size, LiveClock::time_point now) const {
        if (options.maxPacketsPerSecond <= 0) return Admit::Yes;
        if (s.refilled != LiveClock::time_point{}) {
            const double elapsed = std::chrono::duration<double>(now - s.refilled).count();
            s.tokens = std::min(options.maxPacketsPerSecond, s.tokens + elapsed * options.maxPacketsPerSecond);
            if (options.maxBytesPerSecond > 0)
                s.byteTokens = std::min(options.maxBytesPerSecond, s.byteTokens + elapsed * options.maxBytesPerSecond);
        }
        s.refilled = now;
        if (s.tokens < 1) return Admit::TooManyPackets;
        if (options.maxBytesPerSecond > 0 && s.byteTokens < static_cast<double>(size)) return Admit::TooManyBytes;
        s.tokens -= 1;
        if (options.maxBytesPerSecond > 0) s.byteTokens -= static_cast<double>(size);
        return Admit::Yes;
    }

    // The sender's decoder, made for a new one; nullptr when the input has as many senders as
    // it takes and none has been quiet for 2 s: the newcomer is turned away, not the others
    // (evicting the oldest, 17 senders in turn would each lose its header every time).
    Sender* senderFor(std::uint64_t key, LiveClock::time_point now, const std::string& peer = {}) {
        auto it = senders.find(key);
        if (it != senders.end()) {
            it->second.lastSeen = now;
            return &it->second;
        }
        if (senders.size() >= std::max<std::size_t>(1, options.maxSenders)) {
            // A sender that made room and comes back is turned away too: making room in its
            // turn, it would take another quiet sender's header, and that one the next's.
            const auto gone = evicted.find(key);
            const bool madeRoom = gone != evicted.end() && now - gone->second < std::chrono::seconds(60);
            const auto victim = madeRoom ? senders.end() : giveWay(now);
            if (victim == senders.end()) {
                // Said when another is turned away, not for each packet of the same one.
                if (key != lastTurnedAway)
                    explain("senders", "the sender " + (peer.empty() ? senderName(key) : peer) + ", beyond the " + std::to_string(options.maxSenders) +
                                           " this input takes, was turned away (counted as flooding) until one is quiet for 2 s or sends fewer than " +
                                           std::to_string(static_cast<int>(minFramesPerSecond)) + " frames a second");
                lastTurnedAway = key;
                return nullptr;
            }
            const bool silent = now - victim->second.lastSeen > std::chrono::seconds(2);
            // Told as a kind of its own (three kept, the latest shown): senders cycling their
            // ports would otherwise use up the notes.
            explain("made room", "the sender " + (victim->second.peer.empty() ? senderName(victim->first) : victim->second.peer) +
                 (silent ? ", quiet for over 2 s," : ", sending fewer than " + std::to_string(static_cast<int>(minFramesPerSecond)) + " frames a second,") +
                 " made room for " + (peer.empty() ? senderName(key) : peer) + " (an input takes " + std::to_string(options.maxSenders) + ")");
            if (victim->second.fd >= 0) {
                countKernelDrops(true); // its socket's drops, before it closes
                // UDP: what waits in its own socket arrived, and is counted, as turned away.
                if (endpoint.transport == "udp") {
                    char byte;
                    // Bounded: a flooder's socket fills as fast as it is read.
                    for (int n = 0; n < 4096 && ::recv(victim->second.fd, &byte, 1, MSG_DONTWAIT | MSG_TRUNC) >= 0; ++n) {
                        ++packets;
                        ++flooded;
                    }
                }
                ::close(victim->second.fd);
            }
            if (evicted.size() >= 256) evicted.clear();
            evicted[victim->first] = now;
            senders.erase(victim);
        }
        evicted.erase(key);
        Sender s;
        s.decoder = type.createDecoder();
        s.lastSeen = now;
        s.firstSeen = now;
        s.serial = ++serials;
        s.tokens = options.maxPacketsPerSecond;
        s.byteTokens = options.maxBytesPerSecond;
        s.peer = peer;
        s.who = peer.empty() ? senderName(key) : "the connection from " + peer;
        s.floodReason = "packet dropped for flooding: " + s.who + " sent more than " +
                        std::to_string(static_cast<long long>(options.maxPacketsPerSecond)) + " a second (a burst of up to a second's worth passes)";
        ++senderCount;
        return &senders.emplace(key, std::move(s)).first->second;
    }

    void count(LiveDecode d, const std::string& why) {
        const char* kind = d == LiveDecode::Truncated ? "truncated" : "malformed";
        (d == LiveDecode::Truncated ? truncated : malformed)++;
        explain(kind, std::string(kind) + " packet dropped: " + why);
    }

    // Why packets were dropped: the first few different reasons of each kind kept among the
    // messages, and each kind's latest for the overlay (the counts alone do not say why).
    void explain(const char* kind, const std::string& why) {
        std::lock_guard lock(messagesMutex);
        if (problemCounts[kind] < 3 && messages.size() < keptMessages && std::find(messages.begin(), messages.end(), why) == messages.end()) {
            messages.push_back(why);
            ++problemCounts[kind];
        }
        auto it = std::find_if(latest.begin(), latest.end(), [&](const auto& k) { return k.first == kind; });
        if (it == latest.end()) latest.emplace_back(kind, why);
        else if (it->second != why) it->second = why;
    }

    void decode(Sender& s, std::span<const unsigned char> bytes, LiveClock::time_point arrival) {
        for (auto& b : bindings) b->setArrival(arrival);
        current = &s;
        arrivalNow = arrival;
        problem.clear();
        LiveDecode d;
        try {
            d = s.decoder->decode(bytes, *this, &problem);
        } catch (const std::exception& e) {
            d = LiveDecode::Malformed;
            problem = std::string("the decoder failed: ") + e.what();
        } catch (...) {
            d = LiveDecode::Malformed;
            problem = "the decoder failed";
        }
        current = nullptr;
        if (d == LiveDecode::Malformed || d == LiveDecode::Truncated) count(d, problem);
    }

    // One packet from the network (or a test), through the limits to the decoder.
    void arrive(std::span<const unsigned char> bytes, std::size_t realSize, LiveClock::time_point now, std::uint64_t key) {
        ++packets;
        lastPacket = now.time_since_epoch().count();
        if (realSize > options.maxPacket) {
            ++oversized;
            explain("oversized", "oversized packet dropped: " + std::to_string(realSize) + " bytes, over the " + std::to_string(options.maxPacket) +
                                     " this input takes");
            return;
        }
        Sender* sender = senderFor(key, now);
        if (!sender) {
            ++flooded;
            return;
        }
        if (const Admit a = admit(*sender, realSize, now); a != Admit::Yes) {
            ++flooded;
            // Said once a flood, not once a packet: a flood is the path that must stay cheap.
            if (!sender->flooding) {
                if (a == Admit::TooManyPackets) explain("flooding", sender->floodReason);
                else
                    explain("flooding", "packet dropped for flooding: " + sender->who + " sent more than " + formatBytes(static_cast<std::uintmax_t>(options.maxBytesPerSecond)) +
                                            " a second (a burst of up to a second's worth passes)");
            }
            sender->flooding = true;
            return;
        }
        sender->flooding = false;
        decode(*sender, bytes, now);
    }

    // Room for a burst while the thread is busy. The kernel caps SO_RCVBUF at
    // net.core.rmem_max (208 KiB by default); SO_RCVBUFFORCE passes it where the process may
    // (root). What the kernel still drops is counted (countKernelDrops).
    int sizeReceiveBuffer(int fd, int bytes) {
        if (bytes > 0 && ::setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) != 0)
            ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
        int got = 0;
        socklen_t gotLength = sizeof got;
        ::getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &got, &gotLength);
        return got / 2; // the kernel reports twice what it grants (its bookkeeping's share included)
    }

    sockaddr_in listenAddress() const {
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(endpoint.port));
        ::inet_pton(AF_INET, endpoint.host.c_str(), &a.sin_addr);
        return a;
    }

    void openSocket() {
        const bool tcp = endpoint.transport == "tcp";
        sockaddr_in a = listenAddress();
        if (!tcp && endpoint.port != 0) {
            // The listening socket shares its port with each sender's own (SO_REUSEPORT), so a
            // second player asking for the same port would share it too, silently: a plain
            // bind first tells that the port is taken.
            const int probe = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
            const bool taken = probe >= 0 && ::bind(probe, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0;
            const std::string why = std::strerror(errno);
            if (probe >= 0) ::close(probe);
            if (taken) throw Error("cannot listen on " + endpoint.text() + " for " + type.displayName + ": " + why);
        }
        listenFd = ::socket(AF_INET, (tcp ? SOCK_STREAM : SOCK_DGRAM) | SOCK_CLOEXEC, 0);
        if (listenFd < 0) throw Error("cannot open a socket for " + endpoint.text() + ": " + std::strerror(errno));
        int one = 1;
        if (tcp) {
            ::setsockopt(listenFd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        } else {
            ::setsockopt(listenFd, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
            const int bytes = options.receiveBuffer;
            if (const int got = sizeReceiveBuffer(listenFd, bytes); bytes > 0 && got < bytes / 2)
                note("the kernel gave the socket " + formatBytes(static_cast<std::uintmax_t>(got)) + " of the " +
                     formatBytes(static_cast<std::uintmax_t>(bytes)) + " of receive buffer asked for (net.core.rmem_max): bursts may be dropped by the kernel, and are counted");
        }
        if (::bind(listenFd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || (tcp && ::listen(listenFd, 8) != 0)) {
            const std::string why = std::strerror(errno);
            ::close(listenFd);
            listenFd = -1;
            throw Error("cannot listen on " + endpoint.text() + " for " + type.displayName + ": " + why);
        }
        socklen_t len = sizeof a;
        ::getsockname(listenFd, reinterpret_cast<sockaddr*>(&a), &len);
        endpoint.port = ntohs(a.sin_port);
        if (!tcp) {
            // The port's group of sockets sends what is not a connected socket's to its first
            // member, this listening socket, always: another program of the same user joining
            // the group (SO_REUSEPORT) gets none of the performers' datagrams.
            sock_filter first[] = {{BPF_RET | BPF_K, 0, 0, 0}};
            sock_fprog program{1, first};
            ::setsockopt(listenFd, SOL_SOCKET, SO_ATTACH_REUSEPORT_CBPF, &program, sizeof program);
        }
    }

    // A UDP sender heard gets a socket of its own, connected to it and bound to the input's
    // port: the kernel gives a connected socket its peer's datagrams before the listening
    // socket, so a sender that floods fills its own buffer, not the one every newcomer and
    // every other performer's datagrams wait in. Without one (out of descriptors), the
    // sender's datagrams keep arriving on the listening socket.
    void openOwnSocket(Sender& s, const sockaddr_in& peer) {
        s.ownTried = true;
        const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
        if (fd < 0) return;
        int one = 1;
        sockaddr_in a = listenAddress();
        ::setsockopt(fd, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
        sizeReceiveBuffer(fd, std::min(options.receiveBuffer, 2 << 20));
        if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::connect(fd, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) != 0) {
            ::close(fd);
            return;
        }
        s.fd = fd;
    }

    struct Batch {
        static constexpr unsigned size = 32;
        std::size_t slot;
        std::vector<unsigned char> buffer;
        std::array<mmsghdr, size> headers{};
        std::array<iovec, size> vectors{};
        std::array<sockaddr_in, size> from{};
        explicit Batch(std::size_t maxPacket) : slot(maxPacket + 1), buffer(size * slot) {}
    };

    // Reads up to `rounds` batches of 32 datagrams from one socket, fewer when it runs dry.
    void drain(Batch& b, int fd, int rounds) {
        for (int round = 0; round < rounds && !stopping; ++round) {
            for (unsigned i = 0; i < Batch::size; ++i) {
                b.vectors[i] = iovec{b.buffer.data() + i * b.slot, b.slot};
                b.headers[i].msg_hdr = msghdr{};
                b.headers[i].msg_hdr.msg_name = &b.from[i];
                b.headers[i].msg_hdr.msg_namelen = sizeof b.from[i];
                b.headers[i].msg_hdr.msg_iov = &b.vectors[i];
                b.headers[i].msg_hdr.msg_iovlen = 1;
            }
            // MSG_TRUNC: each datagram's real size, so an oversized one is known as such.
            const int n = ::recvmmsg(fd, b.headers.data(), Batch::size, MSG_TRUNC | MSG_DONTWAIT, nullptr);
            if (n <= 0) return;
            const auto now = LiveClock::now();
            for (int i = 0; i < n; ++i) {
                const auto k = static_cast<std::size_t>(i);
                const std::size_t size = b.headers[k].msg_len;
                const std::uint64_t key = senderKey(b.from[k]);
                arrive(std::span(b.buffer.data() + k * b.slot, std::min(size, b.slot)), size, now, key);
                if (fd == listenFd)
                    if (auto it = senders.find(key); it != senders.end() && it->second.fd < 0 && !it->second.ownTried) openOwnSocket(it->second, b.from[k]);
            }
            if (static_cast<unsigned>(n) < Batch::size) return;
        }
    }

    // What the thread waits on: the listening socket first (-1: not now), then each sender's own
    // (a UDP sender's socket, a TCP connection), with the senders' keys beside them.
    void pollSet(int listening, std::vector<pollfd>& fds, std::vector<std::uint64_t>& keys) const {
        fds.assign(1, pollfd{listening, POLLIN, 0});
        keys.assign(1, 0);
        for (const auto& [k, s] : senders)
            if (s.fd >= 0) {
                fds.push_back(pollfd{s.fd, POLLIN, 0});
                keys.push_back(k);
            }
    }

    // Every socket is drained in turn, a few batches each, until none has datagrams waiting:
    // one sender's flood cannot hold the thread from the others' sockets.
    void runUdp() {
        Batch batch(options.maxPacket);
        std::vector<pollfd> fds;
        std::vector<std::uint64_t> keys;
        while (!stopping) {
            countKernelDrops();
            pollSet(listenFd, fds, keys);
            if (::poll(fds.data(), fds.size(), pollMilliseconds) <= 0) continue;
            // One round over the sockets, a few batches each, then back to poll: a sender's
            // socket made during the round joins the next, and drops are counted between.
            for (std::size_t i = 0; i < fds.size() && !stopping; ++i) {
                if (!(fds[i].revents & (POLLIN | POLLERR))) continue;
                if (i == 0) {
                    drain(batch, listenFd, 4);
                    continue;
                }
                // A sender evicted meanwhile has its socket closed with it.
                auto it = senders.find(keys[i]);
                if (it == senders.end() || it->second.fd != fds[i].fd) continue;
                drain(batch, it->second.fd, 4);
            }
        }
    }

    // What the kernel dropped on each socket (its receive buffer full), read from the socket's
    // counters (SO_MEMINFO) at most every 20 ms: drops are told even when nothing arrives after.
    void countKernelDrops(bool now = false) {
        if (endpoint.transport != "udp") return;
        const auto t = LiveClock::now();
        if (!now && t - dropsCounted < std::chrono::milliseconds(20)) return;
        dropsCounted = t;
        auto read = [&](int fd, std::uint32_t& seen) {
            std::uint32_t info[SK_MEMINFO_VARS] = {};
            socklen_t length = sizeof info;
            if (fd < 0 || ::getsockopt(fd, SOL_SOCKET, SO_MEMINFO, info, &length) != 0 || length < sizeof(std::uint32_t) * (SK_MEMINFO_DROPS + 1)) return;
            const std::uint32_t total = info[SK_MEMINFO_DROPS];
            if (total == seen) return;
            const bool first = kernelDropped == 0;
            kernelDropped += static_cast<std::uint32_t>(total - seen);
            seen = total;
            if (first) explain("kernel", "datagrams dropped by the kernel: they came faster than the input read them (its receive buffer was full)");
        };
        read(listenFd, listenDropsSeen);
        for (auto& [k, snd] : senders) read(snd.fd, snd.dropsSeen);
    }


    void runTcp() {
        std::vector<unsigned char> buffer(64 * 1024);
        std::vector<pollfd> fds;
        std::vector<std::uint64_t> keys;
        std::uint64_t nextKey = 1;
        while (!stopping) {
            // Out of descriptors, the listening socket stays readable and accept() fails at
            // once: it is left out of the poll for a while instead of spinning.
            const bool resting = LiveClock::now() < acceptRestUntil;
            pollSet(resting ? -1 : listenFd, fds, keys);
            if (::poll(fds.data(), fds.size(), pollMilliseconds) <= 0) continue;
            if (fds[0].revents & POLLIN) {
                sockaddr_in from{};
                socklen_t fromLength = sizeof from;
                const int c = ::accept4(listenFd, reinterpret_cast<sockaddr*>(&from), &fromLength, SOCK_CLOEXEC | SOCK_NONBLOCK);
                if (c < 0 && (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM)) {
                    const std::string why = std::strerror(errno);
                    acceptRest = std::clamp(acceptRest * 2, std::chrono::milliseconds(50), std::chrono::milliseconds(1000));
                    acceptRestUntil = LiveClock::now() + acceptRest;
                    explain("connections", "a connection could not be accepted (" + why + "); trying again in " + std::to_string(acceptRest.count()) + " ms");
                } else if (c >= 0) {
                    acceptRest = std::chrono::milliseconds(0);
                    const std::string peer = addressText(from);
                    const auto now = LiveClock::now();
                    bool full = std::count_if(senders.begin(), senders.end(), [](const auto& s) { return s.second.fd >= 0; }) >=
                                static_cast<long>(std::max<std::size_t>(1, options.maxSenders));
                    if (full) {
                        // A connection quiet for a while, or sending too few frames to be a
                        // performer, gives way to a new one.
                        if (auto idle = giveWay(now); idle != senders.end()) {
                            const bool silent = now - idle->second.lastSeen > std::chrono::seconds(2);
                            explain("made room", "the connection from " + idle->second.peer +
                                                     (silent ? ", quiet for over 2 s," : ", sending fewer than " + std::to_string(static_cast<int>(minFramesPerSecond)) + " frames a second,") +
                                                     " was closed to make room for one from " + peer + " (an input takes " + std::to_string(options.maxSenders) + ")");
                            ::close(idle->second.fd);
                            senders.erase(idle);
                            full = false;
                        }
                    }
                    if (full) {
                        // Counted as a packet too, so that the drops stay part of the total.
                        ::close(c);
                        ++packets;
                        lastPacket = now.time_since_epoch().count();
                        ++flooded;
                        explain("connections", "the connection from " + peer + ", beyond the " + std::to_string(options.maxSenders) +
                                                   " this input takes, was closed (counted as flooding) until one is quiet for 2 s or sends fewer than " +
                                                   std::to_string(static_cast<int>(minFramesPerSecond)) + " frames a second");
                    } else {
                        // Room was made above: a connection always gets its decoder.
                        if (Sender* s = senderFor(nextKey++, now, peer)) s->fd = c;
                        else ::close(c);
                    }
                }
            }
            for (std::size_t i = 1; i < fds.size(); ++i) {
                if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
                auto it = senders.find(keys[i]);
                if (it == senders.end()) continue;
                const ssize_t n = ::recv(it->second.fd, buffer.data(), buffer.size(), 0);
                if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
                    endStream(it->second, keys[i]);
                    ::close(it->second.fd);
                    senders.erase(it);
                    continue;
                }
                if (n > 0) readStream(it->second, std::span(buffer.data(), static_cast<std::size_t>(n)), keys[i]);
            }
        }
    }

    // A stream is split into lines; each line is one packet. A line too long is skipped to its
    // end and then counted oversized with its whole length.
    void readStream(Sender& s, std::span<const unsigned char> bytes, std::uint64_t key) {
        const auto now = LiveClock::now();
        for (unsigned char c : bytes) {
            if (c != '\n') {
                if (s.skipping) {
                    ++s.skipped;
                    continue;
                }
                if (s.pending.size() >= options.maxPacket) {
                    s.skipped = s.pending.size() + 1;
                    s.pending.clear();
                    s.skipping = true;
                    continue;
                }
                s.pending.push_back(static_cast<char>(c));
                continue;
            }
            if (s.skipping) {
                s.skipping = false;
                arrive({}, s.skipped + 1, now, key);
                continue;
            }
            s.pending.push_back('\n');
            arrive(std::span(reinterpret_cast<const unsigned char*>(s.pending.data()), s.pending.size()), s.pending.size(), now, key);
            s.pending.clear();
        }
    }

    // A connection that closes: its last line counts even without its newline.
    void endStream(Sender& s, std::uint64_t key) {
        if (s.skipping) arrive({}, s.skipped, LiveClock::now(), key);
        else if (!s.pending.empty()) readStream(s, std::span(reinterpret_cast<const unsigned char*>("\n"), 1), key);
        s.skipping = false;
        s.pending.clear();
    }
};

LiveInput::LiveInput(std::string name, const LiveSourceType& type, Endpoint endpoint, LiveInputOptions options)
    : impl_(std::make_unique<Impl>(type, std::move(endpoint), options)), name_(std::move(name)), type_(type) {
    const auto& t = type.transports;
    if (std::find(t.begin(), t.end(), impl_->endpoint.transport) == t.end())
        throw Error("live input '" + name_ + "': " + type.protocol + " does not run over " + impl_->endpoint.transport);
}

LiveInput::~LiveInput() { stop(); }

void LiveInput::addTarget(LiveTarget target) {
    if (impl_->thread.joinable()) throw Error("live input '" + name_ + "': faces are added before it starts");
    if (!target.mixer || !target.profile) throw Error("live input '" + name_ + "': a target needs a face's mixer and profile");
    if (!target.subject.empty()) impl_->subjects.push_back(target.subject);
    impl_->bindings.push_back(std::make_unique<LiveBinding>(std::move(target), [this](const std::string& m) { impl_->note(m); }));
}

void LiveInput::start() {
    if (impl_->thread.joinable()) return;
    impl_->listenDropsSeen = 0; // a new socket's count starts again
    impl_->openSocket();
    impl_->stopping = false;
    const bool tcp = impl_->endpoint.transport == "tcp";
    impl_->thread = std::thread([this, tcp] { tcp ? impl_->runTcp() : impl_->runUdp(); });
}

void LiveInput::stop() {
    if (!impl_) return;
    impl_->stopping = true;
    if (impl_->thread.joinable()) impl_->thread.join();
    impl_->countKernelDrops(true);
    for (auto& [k, s] : impl_->senders)
        if (s.fd >= 0) ::close(s.fd);
    impl_->senders.clear();
    if (impl_->listenFd >= 0) ::close(impl_->listenFd);
    impl_->listenFd = -1;
}

Endpoint LiveInput::bound() const { return impl_->endpoint; }

LiveInputStats LiveInput::stats() const {
    LiveInputStats s;
    s.packets = impl_->packets;
    s.frames = impl_->frames;
    s.malformed = impl_->malformed;
    s.truncated = impl_->truncated;
    s.oversized = impl_->oversized;
    s.flooded = impl_->flooded;
    s.senders = impl_->senderCount;
    s.kernelDropped = impl_->kernelDropped;
    if (const auto last = impl_->lastPacket.load(); last != 0)
        s.sinceLastPacket = std::chrono::duration<double>(LiveClock::now().time_since_epoch() - LiveClock::duration(last)).count();
    return s;
}

std::vector<std::string> LiveInput::messages() const {
    std::lock_guard lock(impl_->messagesMutex);
    return impl_->messages;
}

std::vector<std::pair<std::string, std::string>> LiveInput::latestProblems() const {
    std::lock_guard lock(impl_->messagesMutex);
    return impl_->latest;
}

void LiveInput::receive(std::span<const unsigned char> packet, LiveClock::time_point arrival, std::uint64_t sender) {
    impl_->arrive(packet, packet.size(), arrival, sender);
}

} // namespace chartoon::player
