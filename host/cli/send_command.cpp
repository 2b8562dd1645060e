// chartoon send FILE --to udp://127.0.0.1:PORT [--protocol P] [--rate R] [--loop]: any
// importable file replayed as live packets at its real rate — the tool for tests and demos
// of the player's live inputs.
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/live_source.hpp>
#include <chartoon/player/endpoint.hpp>
#include <chartoon/xml.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <iostream>
#include <memory>
#include <thread>

namespace chartoon::cli {
namespace {

struct SendOptions {
    std::string file, to, protocol = "ascii";
    double rate = 0, duration = -1;
    bool loop = false, quiet = false;
};

std::atomic<bool> stopSending{false};
void requestStop(int) { stopSending = true; }

// The frames to send: a file of frames at its rate (or the nearest frame at --rate), knots
// sampled at --rate (or the file's own, or 30).
MovieScript framesOf(const ImportedData& data, double rate) {
    if (data.frames && (rate <= 0 || rate == data.frames->fps)) return *data.frames;
    const double r = rate > 0 ? rate : (data.nativeFps() > 0 ? data.nativeFps() : 30);
    if (!data.frames) return sampleAnimation(data.animation, nullptr, r);
    MovieScript m;
    m.fps = r;
    m.columns = data.frames->columns;
    const auto n = static_cast<std::size_t>(std::floor(data.frames->duration() * r + 1e-9)) + 1;
    for (std::size_t k = 0; k < n; ++k) {
        const auto src = std::min(data.frames->frames() - 1, static_cast<std::size_t>(std::lround(static_cast<double>(k) / r * data.frames->fps)));
        m.rows.push_back(data.frames->rows[src]);
    }
    return m;
}

class Connection {
public:
    explicit Connection(const player::Endpoint& e) : tcp_(e.transport == "tcp") {
        fd_ = ::socket(AF_INET, (tcp_ ? SOCK_STREAM : SOCK_DGRAM) | SOCK_CLOEXEC, 0);
        if (fd_ < 0) throw UserError("cannot open a socket: " + std::string(std::strerror(errno)));
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(e.port));
        ::inet_pton(AF_INET, e.host.c_str(), &a.sin_addr);
        if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
            const std::string why = std::strerror(errno);
            ::close(fd_);
            // Nothing listening is not the command line's mistake (exit 1, as a connection lost is).
            throw Error("cannot reach it: " + why + (tcp_ ? " (is the player listening there with tcp://?)" : ""), e.text());
        }
    }
    ~Connection() { ::close(fd_); }
    // Returns false when a UDP datagram was refused (nothing listens: ICMP port unreachable).
    bool send(const std::vector<unsigned char>& p) {
        std::size_t off = 0;
        while (off < p.size() || p.empty()) {
            const ssize_t n = ::send(fd_, p.data() + off, p.size() - off, MSG_NOSIGNAL);
            if (n < 0) {
                if (errno == EINTR) continue;
                if (!tcp_ && errno == ECONNREFUSED) return false;
                // Not the command line's mistake: the other end went (exit 1, not 2).
                if (tcp_ && (errno == EPIPE || errno == ECONNRESET)) throw Error("the player closed the connection");
                throw Error(std::string("sending failed: ") + std::strerror(errno));
            }
            off += static_cast<std::size_t>(n);
            if (!tcp_ || p.empty()) break;
        }
        return true;
    }

private:
    int fd_ = -1;
    bool tcp_;
};

} // namespace

Action addSendCommand(CLI::App& app) {
    auto o = std::make_shared<SendOptions>();
    CLI::App* cmd = app.add_subcommand("send", "Replay any importable file as live packets at its real rate, to a player's live input (tests and demos)");
    cmd->add_option("FILE", o->file, "Any file an importer reads (`chartoon formats`): a movie script, an animation, a tracker's take …")
        ->required()->check(CLI::ExistingFile);
    cmd->add_option("--to", o->to, "Where: udp://HOST:PORT or tcp://HOST:PORT (default: the protocol's port on 127.0.0.1)");
    cmd->add_option("--protocol", o->protocol, "ascii (default, carries any channel), livelink, openseeface or vmc (`chartoon formats` lists them)");
    cmd->add_option("--rate", o->rate, "Frames per second to send (default: the file's own, else 30)");
    cmd->add_flag("--loop", o->loop, "Start again at the end, until stopped (Ctrl-C) or --duration");
    cmd->add_option("--duration", o->duration, "Stop after this many seconds");
    cmd->add_flag("-q,--quiet", o->quiet, "No summary");
    return [o, cmd] {
        if (cmd->count("--duration") > 0 && !(o->duration >= 0)) throw UserError("--duration is 0 or more seconds");
        // Given, it is checked (0 included: it is not "the default").
        if ((cmd->count("--rate") > 0 || o->rate != 0) && !(o->rate >= 0.001 && o->rate <= 1000))
            throw UserError("--rate must be from 0.001 to 1000 frames a second");
        const LiveSourceType* type = registry().liveSourceFor(o->protocol);
        if (!type) throw UserError("no live source speaks '" + o->protocol + "'; `chartoon formats` lists the protocols");
        if (!type->createEncoder) throw UserError(type->protocol + " can be listened to but not sent");
        const player::Endpoint to = [&] {
            try {
                return player::parseEndpoint(o->to, type->defaultPort);
            } catch (const Error& e) {
                throw UserError(e.message());
            }
        }();
        if (to.port == 0) throw UserError("--to needs a port");
        if (std::find(type->transports.begin(), type->transports.end(), to.transport) == type->transports.end())
            throw UserError(type->protocol + " does not run over " + to.transport);
        Diagnostics warnings;
        const ImportedData data = registry().importFile(o->file, &warnings);
        const MovieScript frames = framesOf(data, o->rate);
        if (frames.rows.empty()) throw UserError(o->file + " has no frames to send");
        // Frames the importer made up where the tracker sent none are not sent either: a
        // player then sees what the tracker's own stream would have shown it.
        const std::vector<bool> made = filledFrames(data.labels, frames.frames(), frames.fps);
        std::size_t skipped = 0;
        auto encoder = type->createEncoder(frames.columns, &warnings);
        for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
        Connection connection(to);

        stopSending = false;
        auto previousInt = std::signal(SIGINT, requestStop);
        auto previousTerm = std::signal(SIGTERM, requestStop);
        std::vector<std::vector<unsigned char>> packets;
        std::size_t sent = 0, packetCount = 0, bytes = 0, refused = 0;
        const auto start = std::chrono::steady_clock::now();
        const auto period = std::chrono::duration<double>(1.0 / frames.fps);
        for (std::size_t k = 0;; ++k) {
            const std::size_t i = o->loop ? k % frames.frames() : k;
            if (i >= frames.frames() || stopSending) break;
            const double elapsed = static_cast<double>(k) / frames.fps;
            if (o->duration >= 0 && elapsed > o->duration) break;
            if (made[i]) {
                ++skipped;
                continue;
            }
            std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period * static_cast<double>(k)));
            encoder->encode(static_cast<double>(i) / frames.fps, frames.rows[i], packets);
            for (const auto& p : packets) {
                bool delivered;
                try {
                    delivered = connection.send(p);
                } catch (const Error& e) {
                    std::signal(SIGINT, previousInt);
                    std::signal(SIGTERM, previousTerm);
                    throw Error(std::string(e.what()) + " after " + std::to_string(sent) + " frames", to.text());
                }
                if (!delivered) ++refused;
                ++packetCount;
                bytes += p.size();
            }
            ++sent;
        }
        std::signal(SIGINT, previousInt);
        std::signal(SIGTERM, previousTerm);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!o->quiet)
            std::cerr << "sent " << sent << (sent == 1 ? " frame (" : " frames (") << packetCount << (packetCount == 1 ? " packet, " : " packets, ") << bytes << " bytes) of " << o->file << " as "
                      << type->protocol << " to " << to.text() << " in " << formatNumber(std::round(seconds * 100) / 100) << " s at "
                      << formatNumber(frames.fps) << " fps"
                      << (skipped ? "; " + std::to_string(skipped) + " frames the importer filled in were not sent, as the tracker sent none there" : "")
                      // The system tells of a datagram nobody took only on a later send, so the
                      // count is of refusals seen, not of packets lost.
                      << (refused ? "; nothing was listening there for some or all of the time (" + std::to_string(refused) + " sends refused)" : "")
                      << "\n";
        return 0;
    };
}

} // namespace chartoon::cli
