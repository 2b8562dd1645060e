#include <chartoon/error.hpp>
#include <chartoon/live_source.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/websocket/frame_server.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon::websocket {

FrameServer::FrameServer(const Registry& registry, const Profile& profile, const std::string& where, Diagnostics* warnings, BroadcastOptions options) {
    // The page's own URL is fine too: ws://ADDR:PORT/.
    std::string at = where;
    if (at.starts_with("ws://")) at = at.substr(5);
    while (!at.empty() && at.back() == '/') at.pop_back();
    std::string host = "127.0.0.1", port = at;
    if (const auto colon = at.rfind(':'); colon != std::string::npos && at.find(']', colon) == std::string::npos) {
        host = at.substr(0, colon);
        port = at.substr(colon + 1);
        if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    }
    if (host == "localhost") host = "127.0.0.1";
    const auto n = parseNumber(port);
    if (port.empty() || !n || *n != std::floor(*n) || *n < 0 || *n > 65535) throw Error("'" + port + "' is not a port (0 to 65535)");
    const LiveSourceType* ascii = registry.liveSourceFor("ascii");
    if (!ascii || !ascii->createEncoder) throw Error("serving web pages needs the ascii protocol's plugin (chartoon.live-ascii), which is not loaded");
    std::vector<std::string> channels;
    for (const auto& p : profile.parameters()) channels.push_back(p.id);
    encoder_ = ascii->createEncoder(channels, warnings);
    broadcaster_ = std::make_unique<Broadcaster>(host, static_cast<unsigned short>(*n), std::move(options));
    host_ = host.find(':') == std::string::npos ? host : "[" + host + "]";
}

FrameServer::~FrameServer() = default;

void FrameServer::frame(double time, const ParameterValues& values) {
    row_.resize(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) row_[k] = values.at(k);
    encoder_->encode(time, row_, packets_);
    for (const auto& packet : packets_) {
        std::string text(packet.begin(), packet.end());
        // A page that joins is greeted with the latest header and this frame's row, so that it
        // shows the face as it is now, not as it was when the header was last sent (once a
        // second).
        if (std::count(text.begin(), text.end(), '\n') > 1) header_ = text.substr(0, text.find('\n') + 1);
        if (!header_.empty()) broadcaster_->setGreeting(text.starts_with(header_) ? text : header_ + text);
        broadcaster_->broadcast(std::move(text));
    }
}

std::string FrameServer::url() const { return "ws://" + host_ + ":" + std::to_string(broadcaster_->port()) + "/"; }

} // namespace chartoon::websocket
