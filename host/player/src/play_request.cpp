#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/player/endpoint.hpp>
#include <chartoon/player/play_request.hpp>
#include <chartoon/xml.hpp>

#include <charconv>
#include <cstdlib>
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

void checkOptions(const PlayRequest& r) {
    // -2 is "not given" (the scene's own); -1 is "never".
    if (r.hold != -2 && r.hold != -1 && !(r.hold >= 0 && r.hold <= 3600)) throw Error("--hold is seconds from 0 to 3600, or -1 for never, not " + formatNumber(r.hold));
    if (!r.wsOrigins.empty() && r.serveWs.empty()) throw Error("--ws-origin says which pages may read what --serve-ws sends; give --serve-ws with it");
    for (const auto& o : r.wsOrigins)
        if (o != "*" && o != "null" && !o.starts_with("http://") && !o.starts_with("https://"))
            throw Error("--ws-origin " + o + " is not an origin as browsers send it (http://HOST[:PORT], https://HOST[:PORT], null or *)");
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
