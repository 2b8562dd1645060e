// A face's values, frame by frame, served to web pages: the ascii live protocol (written by
// the chartoon.live-ascii plugin's encoder, as `chartoon send` writes it) over a WebSocket,
// for the web player's live mode. Used by `chartoon play --serve-ws` and the player window
// (docs/web.md, "Live mode").
#pragma once

#include <chartoon/websocket/broadcaster.hpp>

#include <memory>
#include <string>
#include <vector>

namespace chartoon {
class Diagnostics;
class LiveEncoder;
class ParameterValues;
class Profile;
class Registry;
} // namespace chartoon

namespace chartoon::websocket {

class FrameServer {
public:
    // `where` is [ADDR:]PORT, on 127.0.0.1 unless ADDR says otherwise (port 0: one the system
    // picks). Throws chartoon::Error saying what is wrong: not a port, cannot listen there, no
    // ascii plugin loaded. Channels the protocol cannot carry are warned about.
    FrameServer(const Registry& registry, const Profile& profile, const std::string& where, Diagnostics* warnings = nullptr,
                BroadcastOptions options = {});
    ~FrameServer();
    // One frame: every parameter of the profile at play time `time`. Returns at once.
    void frame(double time, const ParameterValues& values);
    // ws://ADDR:PORT/ with the port actually listened on.
    std::string url() const;
    BroadcastStats stats() const { return broadcaster_->stats(); }
    std::vector<std::string> refusals() const { return broadcaster_->refusals(); }

private:
    std::unique_ptr<Broadcaster> broadcaster_;
    std::unique_ptr<LiveEncoder> encoder_;
    std::string host_;
    std::string header_; // the latest header line sent
    std::vector<double> row_;
    std::vector<std::vector<unsigned char>> packets_;
};

} // namespace chartoon::websocket
