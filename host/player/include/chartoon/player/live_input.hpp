// One live input: a socket listening for a protocol's packets on its own thread, the
// protocol's decoder (a plugin's), and the faces it drives, each through its map (or by
// channel names that are the face's parameter ids). Whatever arrives — malformed, truncated,
// oversized, too many — is counted and dropped; nothing a sender does stalls the player
// (docs/player.md, "Live sources").
#pragma once

#include <chartoon/live_source.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/player/endpoint.hpp>
#include <chartoon/player/live_mixer.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace chartoon::player {

struct LiveInputOptions {
    std::size_t maxPacket = 65507;     // bytes (a UDP datagram's most); longer ones are oversized
    double maxPacketsPerSecond = 4000; // beyond this (a second's burst) packets are flooding (0: no limit at all, on bytes either)
    double maxBytesPerSecond = 8 << 20; // and beyond this many bytes a second (0: no limit on bytes)
    int receiveBuffer = 8 << 20;       // UDP: the socket's receive buffer asked of the kernel (bytes)
    std::size_t maxSenders = 16;       // UDP senders or TCP connections, each with its own decoder
};

struct LiveInputStats {
    std::uint64_t packets = 0;   // everything that arrived
    std::uint64_t frames = 0;    // frames decoded
    std::uint64_t malformed = 0, truncated = 0, oversized = 0, flooded = 0;
    std::uint64_t senders = 0;   // senders (connections) seen
    // UDP datagrams the kernel dropped because the socket's buffer was full: they never
    // arrived, so they are not among `packets`, but they are among the dropped.
    std::uint64_t kernelDropped = 0;
    double sinceLastPacket = -1; // seconds; -1 before the first
    std::uint64_t dropped() const { return malformed + truncated + oversized + flooded + kernelDropped; }
};

// A face an input drives.
struct LiveTarget {
    std::string name;                       // for messages: "ann ← performer"
    LiveMixer* mixer = nullptr;             // the face's
    const Profile* profile = nullptr;       // the face's
    std::optional<mapping::MapFile> map;    // none: channels named as the face's parameters
    std::string subject;                    // only frames of this performer; empty: any
    double hold = 1.0, fade = 0.5;          // silence before fading to neutral, and the fade (seconds); hold < 0: never
};

class LiveInput {
public:
    LiveInput(std::string name, const LiveSourceType& type, Endpoint endpoint, LiveInputOptions options = {});
    ~LiveInput();
    LiveInput(const LiveInput&) = delete;
    LiveInput& operator=(const LiveInput&) = delete;

    const std::string& name() const { return name_; }
    const LiveSourceType& type() const { return type_; }

    // Before start().
    void addTarget(LiveTarget target);
    // Opens the socket and starts the thread; throws chartoon::Error naming the endpoint when
    // it cannot listen (a port in use, a transport the protocol does not have).
    void start();
    void stop();
    // Where it listens (the real port when 0 was asked for).
    Endpoint bound() const;

    LiveInputStats stats() const;
    // What binding found (entries a map left out, parameters another source owns) and the
    // first problems of each kind of dropped packet.
    std::vector<std::string> messages() const;
    // Each kind of drop seen ("malformed", "truncated", "oversized", "flooding", "senders",
    // "connections") with its latest reason, in the order the kinds were first seen.
    std::vector<std::pair<std::string, std::string>> latestProblems() const;

    // Decodes a packet as if it had arrived from `sender`: the socket thread's own path, for
    // tests, fuzzing and benchmarks (not while started).
    void receive(std::span<const unsigned char> packet, LiveClock::time_point arrival, std::uint64_t sender = 0);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string name_;
    const LiveSourceType& type_;
};

} // namespace chartoon::player
