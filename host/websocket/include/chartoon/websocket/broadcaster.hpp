// Sends text messages to every WebSocket client connected, from a thread of its own, so that
// whoever broadcasts (the player's frame loop) never waits for the network: a client that
// cannot keep up loses its oldest unsent messages, never the player's time (docs/web.md,
// "Live mode").
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace chartoon::websocket {

struct BroadcastStats {
    std::size_t clients = 0;   // connected now
    std::size_t accepted = 0;  // ever
    std::size_t sent = 0;      // messages written, all clients together
    std::size_t dropped = 0;   // messages a slow client never got
};

class Broadcaster {
public:
    // Listens on host:port (port 0: one the system picks). Throws chartoon::Error when it
    // cannot (the port is taken, the address is not this machine's).
    Broadcaster(const std::string& host, unsigned short port);
    ~Broadcaster(); // closes every connection and stops the thread
    Broadcaster(const Broadcaster&) = delete;
    Broadcaster& operator=(const Broadcaster&) = delete;

    unsigned short port() const;
    // Sent first to each client that connects from now on (the ascii protocol's header and
    // latest row, so a page that joins late shows the face at once).
    void setGreeting(std::string text);
    // To every client connected now. Thread-safe; returns at once.
    void broadcast(std::string text);
    BroadcastStats stats() const;

private:
    class Impl;
    std::shared_ptr<Impl> impl_;
};

} // namespace chartoon::websocket
