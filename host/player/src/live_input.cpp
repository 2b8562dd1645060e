#include "live_binding.hpp"

#include <chartoon/error.hpp>
#include <chartoon/player/live_input.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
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
    std::string floodReason; // made once, told when a flood starts (not for each packet of it)
    bool flooding = false;   // its last packet was over the limit
    std::string peer;        // TCP: the connection's address and port
};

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
    std::atomic<std::uint64_t> packets{0}, frames{0}, malformed{0}, truncated{0}, oversized{0}, flooded{0}, senderCount{0};
    std::atomic<LiveClock::rep> lastPacket{0};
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

    void note(const std::string& m) {
        std::lock_guard lock(messagesMutex);
        if (messages.size() < keptMessages && std::find(messages.begin(), messages.end(), m) == messages.end()) messages.push_back(m);
    }

    void frame(const LiveFrame& f) override {
        ++frames;
        for (auto& b : bindings) b->frame(f);
    }

    // A token bucket per sender: a steady stream up to the limit passes, a burst of up to a
    // second's worth too.
    bool admit(Sender& s, LiveClock::time_point now) const {
        if (options.maxPacketsPerSecond <= 0) return true;
        if (s.refilled != LiveClock::time_point{}) {
            s.tokens = std::min(options.maxPacketsPerSecond,
                                s.tokens + std::chrono::duration<double>(now - s.refilled).count() * options.maxPacketsPerSecond);
        }
        s.refilled = now;
        if (s.tokens < 1) return false;
        s.tokens -= 1;
        return true;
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
            auto oldest = std::min_element(senders.begin(), senders.end(),
                                           [](const auto& a, const auto& b) { return a.second.lastSeen < b.second.lastSeen; });
            // A sender that made room and comes back is turned away too: making room in its
            // turn, it would take another quiet sender's header, and that one the next's.
            const auto gone = evicted.find(key);
            const bool madeRoom = gone != evicted.end() && now - gone->second < std::chrono::seconds(60);
            if (now - oldest->second.lastSeen <= std::chrono::seconds(2) || madeRoom) {
                // Said when another is turned away, not for each packet of the same one.
                if (key != lastTurnedAway)
                    explain("senders", "the sender " + (peer.empty() ? senderName(key) : peer) + ", beyond the " + std::to_string(options.maxSenders) +
                                           " this input takes, was turned away (counted as flooding) until one is quiet for 2 s");
                lastTurnedAway = key;
                return nullptr;
            }
            if (oldest->second.fd >= 0) ::close(oldest->second.fd);
            if (evicted.size() >= 256) evicted.clear();
            evicted[oldest->first] = now;
            senders.erase(oldest);
        }
        evicted.erase(key);
        Sender s;
        s.decoder = type.createDecoder();
        s.lastSeen = now;
        s.tokens = options.maxPacketsPerSecond;
        s.peer = peer;
        s.floodReason = "packet dropped for flooding: " + (peer.empty() ? senderName(key) : "the connection from " + peer) + " sent more than " +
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
        if (!admit(*sender, now)) {
            ++flooded;
            // Said once a flood, not once a packet: a flood is the path that must stay cheap.
            if (!sender->flooding) explain("flooding", sender->floodReason);
            sender->flooding = true;
            return;
        }
        sender->flooding = false;
        decode(*sender, bytes, now);
    }

    void openSocket() {
        const bool tcp = endpoint.transport == "tcp";
        listenFd = ::socket(AF_INET, (tcp ? SOCK_STREAM : SOCK_DGRAM) | SOCK_CLOEXEC, 0);
        if (listenFd < 0) throw Error("cannot open a socket for " + endpoint.text() + ": " + std::strerror(errno));
        if (tcp) {
            int one = 1;
            ::setsockopt(listenFd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        } else {
            // Room for a burst while the thread is busy: dropped by the kernel is dropped uncounted.
            int bytes = 4 << 20;
            ::setsockopt(listenFd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
        }
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(endpoint.port));
        ::inet_pton(AF_INET, endpoint.host.c_str(), &a.sin_addr);
        if (::bind(listenFd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || (tcp && ::listen(listenFd, 8) != 0)) {
            const std::string why = std::strerror(errno);
            ::close(listenFd);
            listenFd = -1;
            throw Error("cannot listen on " + endpoint.text() + " for " + type.displayName + ": " + why);
        }
        socklen_t len = sizeof a;
        ::getsockname(listenFd, reinterpret_cast<sockaddr*>(&a), &len);
        endpoint.port = ntohs(a.sin_port);
    }

    void runUdp() {
        std::vector<unsigned char> buffer(options.maxPacket + 1);
        pollfd p{listenFd, POLLIN, 0};
        while (!stopping) {
            if (::poll(&p, 1, pollMilliseconds) <= 0) continue;
            sockaddr_in from{};
            socklen_t len = sizeof from;
            // MSG_TRUNC: the datagram's real size, so an oversized one is known as such.
            const ssize_t n = ::recvfrom(listenFd, buffer.data(), buffer.size(), MSG_TRUNC | MSG_DONTWAIT,
                                         reinterpret_cast<sockaddr*>(&from), &len);
            if (n < 0) continue;
            const auto size = static_cast<std::size_t>(n);
            arrive(std::span(buffer.data(), std::min(size, buffer.size())), size, LiveClock::now(), senderKey(from));
        }
    }

    void runTcp() {
        std::vector<unsigned char> buffer(64 * 1024);
        std::vector<pollfd> fds;
        std::vector<std::uint64_t> keys;
        std::uint64_t nextKey = 1;
        while (!stopping) {
            fds.assign(1, pollfd{listenFd, POLLIN, 0});
            keys.assign(1, 0);
            for (auto& [k, s] : senders)
                if (s.fd >= 0) {
                    fds.push_back(pollfd{s.fd, POLLIN, 0});
                    keys.push_back(k);
                }
            if (::poll(fds.data(), fds.size(), pollMilliseconds) <= 0) continue;
            if (fds[0].revents & POLLIN) {
                sockaddr_in from{};
                socklen_t fromLength = sizeof from;
                const int c = ::accept4(listenFd, reinterpret_cast<sockaddr*>(&from), &fromLength, SOCK_CLOEXEC | SOCK_NONBLOCK);
                if (c >= 0) {
                    const std::string peer = addressText(from);
                    const auto now = LiveClock::now();
                    bool full = std::count_if(senders.begin(), senders.end(), [](const auto& s) { return s.second.fd >= 0; }) >=
                                static_cast<long>(std::max<std::size_t>(1, options.maxSenders));
                    if (full) {
                        // A connection that has said nothing for a while gives way to a new one.
                        auto idle = std::min_element(senders.begin(), senders.end(), [](const auto& a, const auto& b) { return a.second.lastSeen < b.second.lastSeen; });
                        if (idle != senders.end() && now - idle->second.lastSeen > std::chrono::seconds(2)) {
                            note("the connection from " + idle->second.peer + ", quiet for over 2 s, was closed to make room for one from " + peer +
                                 " (an input takes " + std::to_string(options.maxSenders) + ")");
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
                                                   " this input takes, was closed (counted as flooding) until one is quiet for 2 s");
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
    impl_->bindings.push_back(std::make_unique<LiveBinding>(std::move(target), [this](const std::string& m) { impl_->note(m); }));
}

void LiveInput::start() {
    if (impl_->thread.joinable()) return;
    impl_->openSocket();
    impl_->stopping = false;
    const bool tcp = impl_->endpoint.transport == "tcp";
    impl_->thread = std::thread([this, tcp] { tcp ? impl_->runTcp() : impl_->runUdp(); });
}

void LiveInput::stop() {
    if (!impl_) return;
    impl_->stopping = true;
    if (impl_->thread.joinable()) impl_->thread.join();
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
