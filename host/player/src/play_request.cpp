#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/player/endpoint.hpp>
#include <chartoon/player/play_request.hpp>
#include <chartoon/xml.hpp>

#include <charconv>
#include <cstdlib>
#include <cctype>
#include <cmath>
#include <set>

namespace chartoon::player {

namespace {

std::pair<int, int> size(const std::string& text) {
    const auto x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || std::from_chars(text.data(), text.data() + x, w).ptr != text.data() + x ||
        std::from_chars(text.data() + x + 1, text.data() + text.size(), h).ptr != text.data() + text.size() || w < 16 || h < 16 ||
        w > 8192 || h > 8192)
        throw Error("--size is WIDTHxHEIGHT, 16 to 8192 pixels a side, not '" + text + "'");
    return {w, h};
}

} // namespace

// What is wrong with an origin as --ws-origin takes it; empty when nothing is. Browsers send
// scheme://host[:port] and nothing after, so a path (even "/") could never match one.
static std::string originProblem(const std::string& origin) {
    if (origin == "*" || origin == "null") return {};
    std::string o = origin;
    for (auto& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string_view rest = o;
    if (rest.starts_with("http://")) rest.remove_prefix(7);
    else if (rest.starts_with("https://")) rest.remove_prefix(8);
    else return "it starts with neither http:// nor https://";
    std::string_view host = rest, port;
    if (rest.starts_with("[")) {
        const auto close = rest.find(']');
        if (close == std::string_view::npos) return "an IPv6 address without its ']'";
        host = rest.substr(0, close + 1);
        rest.remove_prefix(close + 1);
    } else {
        host = rest.substr(0, rest.find_first_of(":/?#"));
        rest.remove_prefix(host.size());
    }
    if (host.empty()) return "it names no host";
    for (char c : host)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '[' && c != ']' && c != ':') return "its host has a '" + std::string(1, c) + "'";
    if (rest.starts_with(":")) {
        port = rest.substr(1, rest.find_first_of("/?#") == std::string_view::npos ? std::string_view::npos : rest.find_first_of("/?#") - 1);
        rest.remove_prefix(1 + port.size());
        long n = 0;
        bool digits = !port.empty() && port.size() <= 5;
        for (char c : port) digits = digits && std::isdigit(static_cast<unsigned char>(c)), n = n * 10 + (c - '0');
        if (!digits || n < 1 || n > 65535) return "its port is not a number from 1 to 65535 (at most 5 digits)";
    }
    if (!rest.empty()) return "an origin has no path, query or '/' at its end ('" + std::string(rest) + "')";
    return {};
}

void checkOptions(const PlayRequest& r) {
    // -2 is "not given" (the scene's own); -1 is "never".
    if (r.hold != -2 && r.hold != -1 && !(r.hold >= 0 && r.hold <= 3600)) throw Error("--hold is seconds from 0 to 3600, or -1 for never, not " + formatNumber(r.hold));
    if (!r.wsOrigins.empty() && r.serveWs.empty()) throw Error("--ws-origin says which pages may read what --serve-ws sends; give --serve-ws with it");
    for (const auto& o : r.wsOrigins)
        if (const std::string why = originProblem(o); !why.empty())
            throw Error("--ws-origin " + o + " is not an origin as browsers send it (http://HOST[:PORT], https://HOST[:PORT], null or *): " + why);
    std::set<std::string> replaced;
    for (const auto& i : r.inputs) {
        const auto id = i.substr(0, i.find('='));
        if (!replaced.insert(id).second) throw Error("--input " + id + " is given twice");
    }
    if (std::filesystem::path(r.target).extension() == ".ctscene") {
        // For a scene --listen is an address alone: each input keeps its own port.
        if (!r.listen.empty() && (r.listen.find("://") != std::string::npos || r.listen.find(':') != std::string::npos))
            throw Error("for a scene, --listen is an address for all its inputs (0.0.0.0), not '" + r.listen +
                        "': each input keeps its port (--input ID=udp://HOST:PORT moves one)");
        if (!r.source.empty() || !r.map.empty() || !r.live.empty() || !r.with.empty())
            throw Error("a scene names its own sources: FILE, --map, --live and --with are for playing a face (--input ID=… replaces a scene's input)");
        if (!r.size.empty()) throw Error("a scene has its own size (width and height in the .ctscene); --size is for playing a face");
        return;
    }
    if (!r.inputs.empty()) throw Error("--input replaces a scene's inputs; a face takes FILE and --live");
    if (!r.listen.empty() && r.live.empty()) throw Error("--listen says where a --live source listens; give --live with it");
    if (!r.map.empty() && r.source.empty() && r.live.empty()) throw Error("--map maps a FILE or a --live source onto the face; give one");
    if (!r.source.empty() && !r.live.empty() && !r.map.empty())
        throw Error("--map is for one source: give FILE or --live with it, and a file already in the face's parameters for the other");
    if (!r.size.empty()) (void)size(r.size);
}

Scene sceneFor(const PlayRequest& r, const Registry& registry, Diagnostics* warnings) {
    checkOptions(r);
    const std::filesystem::path target = r.target;
    if (target.extension() == ".ctscene") {
        Scene s = loadScene(target, warnings);
        if (r.fps > 0) s.fps = r.fps;
        return s;
    }
    const Face face = loadFace(target, registry, warnings);
    const auto [w, h] = size(r.size.empty() ? "1280x720" : r.size);
    Scene s = singleFaceScene(face, target, w, h);
    if (r.fps > 0) s.fps = r.fps;
    auto& f = s.faces.front();
    if (!r.source.empty()) {
        SceneInput in;
        in.id = "file";
        in.file = std::filesystem::absolute(r.source);
        in.loop = r.loop;
        s.inputs.push_back(in);
        f.sources.push_back({in.id, r.live.empty() && !r.map.empty() ? std::filesystem::absolute(r.map) : std::filesystem::path(), {}, 0});
    }
    if (!r.live.empty()) {
        SceneInput in;
        in.id = "live";
        in.protocol = r.live;
        in.listen = r.listen;
        s.inputs.push_back(in);
        f.sources.push_back({in.id, r.map.empty() ? std::filesystem::path() : std::filesystem::absolute(r.map), {}, 0});
    }
    for (const auto& a : r.with) f.animations.push_back({std::filesystem::absolute(a), true, 0});
    return s;
}

ScenePlayerOptions playerOptionsFor(const PlayRequest& r, const Scene& scene) {
    ScenePlayerOptions o;
    o.hold = r.hold;
    o.auScale = r.auScale;
    for (const auto& i : r.inputs) {
        const auto eq = i.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == i.size()) throw Error("--input is ID=FILE or ID=udp://HOST:PORT, not '" + i + "'");
        const std::string id = i.substr(0, eq), what = i.substr(eq + 1);
        if (!scene.input(id)) throw Error("the scene has no input '" + id + "'");
        if (what.find("://") != std::string::npos || what.find_first_not_of("0123456789.:") == std::string::npos) o.inputEndpoints[id] = what;
        else o.inputFiles[id] = what;
    }
    // For a scene, --listen is the address every input listens on.
    if (!r.listen.empty() && r.live.empty()) o.listenHost = r.listen;
    return o;
}

std::filesystem::path audioFor(const PlayRequest& r, const Scene& scene) {
    if (!r.audio.empty()) return r.audio;
    return scene.audio.empty() ? std::filesystem::path() : scene.resolve(scene.audio);
}

bool displayGiven() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
        if (const char* v = std::getenv(name); v && *v) return true;
    return false;
}

} // namespace chartoon::player
