// Sends text messages to every WebSocket client connected, from a thread of its own, so that
// whoever broadcasts (the player's frame loop) never waits for the network: a client that
// cannot keep up loses its oldest unsent messages, never the player's time (docs/web.md,
// "Live mode").
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace chartoon::websocket {

struct BroadcastStats {
    std::size_t clients = 0;   // connected now
    std::size_t accepted = 0;  // ever
    std::size_t sent = 0;      // messages written, all clients together
    std::size_t dropped = 0;   // messages a slow client never got
    // Refused or closed: handshakes refused (another origin or path, malformed, too many
    // clients), connections that could not be accepted or were closed unanswered, and clients
    // closed for sending data (also counted in `closed`).
    std::size_t refused = 0;
    std::size_t closed = 0;    // clients closed for sending data (a viewer sends none)
};

// What the server lets in (docs/web.md, "Live mode": who may connect).
struct BroadcastOptions {
    // Connections served at once; beyond, a client is refused with 503 until one leaves.
    std::size_t maxClients = 64;
    // The largest message a client may send. A viewer sends none (pings and closes are
    // control frames, which the protocol keeps under 126 bytes): a data message closes it.
    std::size_t maxMessage = 1024;
    // Browsers' Origin headers let in besides this machine's pages (http(s)://localhost,
    // 127.x.x.x, [::1], or the address listened on): each exactly as a browser sends it
    // ("https://studio.example:8443"), or "*" for any; "null" for pages opened from files.
    // A client sending no Origin is not a browser page, and is let in.
    std::vector<std::string> origins;
};

class Broadcaster {
public:
    // Listens on host:port (port 0: one the system picks). Throws chartoon::Error when it
    // cannot (the port is taken, the address is not this machine's).
    Broadcaster(const std::string& host, unsigned short port, BroadcastOptions options = {});
    ~Broadcaster(); // closes every connection and stops the thread
    Broadcaster(const Broadcaster&) = delete;
    Broadcaster& operator=(const Broadcaster&) = delete;

    unsigned short port() const;
    // Why the latest handshakes were refused (the last few, oldest first).
    std::vector<std::string> refusals() const;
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
