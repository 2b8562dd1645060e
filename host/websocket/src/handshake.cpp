#include "handshake.hpp"

#include <algorithm>
#include <cctype>

namespace chartoon::websocket {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool containsToken(std::string_view list, std::string_view token) {
    // "keep-alive, Upgrade": comma-separated, any case.
    const std::string l = lower(list), t = lower(token);
    std::size_t at = 0;
    while (at <= l.size()) {
        std::size_t end = l.find(',', at);
        if (end == std::string::npos) end = l.size();
        std::string_view item(l.data() + at, end - at);
        while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
        while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
        if (item == t) return true;
        at = end + 1;
    }
    return false;
}

bool loopbackHost(std::string_view host) {
    if (host == "localhost" || host == "[::1]") return true;
    // 127.0.0.0/8 in dotted form.
    if (!host.starts_with("127.")) return false;
    int dots = 0;
    for (char c : host) {
        if (c == '.') ++dots;
        else if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    }
    return dots == 3;
}

} // namespace

bool wellFormedKey(std::string_view key) {
    if (key.size() != 24 || !key.ends_with("==")) return false;
    for (std::size_t i = 0; i < 22; ++i) {
        const auto c = static_cast<unsigned char>(key[i]);
        if (!std::isalnum(c) && c != '+' && c != '/') return false;
    }
    // The 22nd character carries 2 bits of the 16th byte and 4 padding bits, which are zero.
    static const std::string_view alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    return alphabet.find(key[21]) % 16 == 0;
}

std::optional<std::string> canonicalOrigin(std::string_view origin) {
    const std::string o = lower(origin);
    std::string_view rest = o;
    std::string scheme;
    if (rest.starts_with("http://")) scheme = "http", rest.remove_prefix(7);
    else if (rest.starts_with("https://")) scheme = "https", rest.remove_prefix(8);
    else return std::nullopt;
    std::string_view host;
    if (rest.starts_with("[")) {
        const auto close = rest.find(']');
        if (close == std::string_view::npos) return std::nullopt;
        host = rest.substr(0, close + 1);
        rest.remove_prefix(close + 1);
    } else {
        host = rest.substr(0, rest.find(':'));
        rest.remove_prefix(host.size());
    }
    if (host.empty()) return std::nullopt;
    for (char c : host)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '[' && c != ']' && c != ':') return std::nullopt;
    // The port as a number: ":08443" is 8443, and a scheme's own (80, 443) is the same origin
    // as none, as browsers leave it out.
    long port = scheme == "https" ? 443 : 80;
    if (!rest.empty()) {
        if (rest.front() != ':' || rest.size() == 1 || rest.size() > 6) return std::nullopt;
        port = 0;
        for (char c : rest.substr(1)) {
            if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
            port = port * 10 + (c - '0');
        }
        if (port < 1 || port > 65535) return std::nullopt;
    }
    return scheme + "://" + std::string(host) + ":" + std::to_string(port);
}

bool trustedOrigin(std::string_view origin, const BroadcastOptions& options, std::string_view listenHost) {
    const auto canonical = canonicalOrigin(origin);
    for (const auto& allowed : options.origins) {
        if (allowed == "*") return true;
        if (allowed == "null" && origin == "null") return true;
        if (const auto a = canonicalOrigin(allowed); a && canonical && *a == *canonical) return true;
    }
    if (!canonical) return false;
    // scheme://host:port: the host between the scheme and the last ':'.
    const auto from = canonical->find("://") + 3;
    const std::string host = canonical->substr(from, canonical->rfind(':') - from);
    if (loopbackHost(host)) return true;
    // A page served from the address the server listens on (not "any address": that would
    // trust every site).
    const std::string listen = lower(listenHost);
    if (listen == "0.0.0.0" || listen == "::" || listen.empty()) return false;
    return host == listen || host == "[" + listen + "]";
}

std::optional<Refusal> checkHandshake(const HandshakeRequest& r, const BroadcastOptions& options, std::string_view listenHost) {
    if (r.method != "GET") return Refusal{405, "a WebSocket is opened with GET, not " + std::string(r.method)};
    if (!containsToken(r.upgrade, "websocket"))
        return Refusal{426, "this is the player's WebSocket for live web pages (docs/web.md, \"Live mode\"): open a page with ?live=ws://…, not this address"};
    // The stream is at "/" (a query is let be: a page may add one).
    const std::string_view path = r.target.substr(0, r.target.find('?'));
    if (path != "/") return Refusal{404, "no stream at " + std::string(path.substr(0, 200)) + ": the player serves its stream at /"};
    if (r.version != "13") return Refusal{400, "WebSocket version 13 is the one spoken here"};
    if (!wellFormedKey(r.key)) return Refusal{400, "a malformed Sec-WebSocket-Key (16 bytes in base64 are needed)"};
    if (r.origin && !trustedOrigin(*r.origin, options, listenHost))
        return Refusal{403, "a page from " + std::string(r.origin->substr(0, 200)) +
                                " may not read this stream: only this machine's pages may, unless the player is told to let it in (--ws-origin)"};
    return std::nullopt;
}

} // namespace chartoon::websocket
