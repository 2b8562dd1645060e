// Whether a browser's request to open a WebSocket is one this server takes: the path it
// serves, a well-formed key, and an Origin it trusts. Kept apart from Beast so that each rule
// is tested without a network (docs/web.md, "Live mode": who may connect).
#pragma once

#include <chartoon/websocket/broadcaster.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace chartoon::websocket {

struct HandshakeRequest {
    std::string_view method, target, upgrade, key, version;
    std::optional<std::string_view> origin; // none: not sent (a program, not a page)
};

struct Refusal {
    int status;         // the HTTP status answered: 400, 403, 404, 405, 426
    std::string reason; // in words, sent as the body and kept for the player's messages
};

// `listenHost` is the address the server listens on (a page served from it is its own).
std::optional<Refusal> checkHandshake(const HandshakeRequest& request, const BroadcastOptions& options, std::string_view listenHost);

// Whether `key` is what RFC 6455 asks for: 16 bytes in base64 (24 characters, "==" at the end).
bool wellFormedKey(std::string_view key);
// An origin as one string to compare ("https://studio.example:443", the port always given, as a
// number), or none when it is no http(s) origin.
std::optional<std::string> canonicalOrigin(std::string_view origin);
// Whether a page of `origin` may read the stream.
bool trustedOrigin(std::string_view origin, const BroadcastOptions& options, std::string_view listenHost);

} // namespace chartoon::websocket
