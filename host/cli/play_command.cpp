// chartoon play SCENE|FACE [FILE] …: the Face Player. With --headless it plays in real time
// without a window — counting, recording and reporting frames — else it opens the player
// window (chartoon-player, the same engine) with the same arguments.
#include "cli_support.hpp"
#include "commands.hpp"
#include "mapped_source.hpp"

#include <chartoon/live_source.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/player/endpoint.hpp>
#include <chartoon/player/play_loop.hpp>
#include <chartoon/player/play_options.hpp>
#include <chartoon/player/playback_clock.hpp>
#include <chartoon/player/scene_export.hpp>
#include <chartoon/websocket/frame_server.hpp>
#include <chartoon/xml.hpp>

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <memory>

namespace chartoon::cli {
namespace {

struct PlayOptions {
    player::PlayRequest request;
    std::string record;
    double duration = -1;
    bool headless = false, stats = false, onPacket = false, noPaint = false;
};

std::atomic<bool> stopRequested{false};

// "1 packet", "2 packets".
std::string counted(std::uint64_t n, const std::string& what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); }
void requestStop(int) { stopRequested = true; }

void printStats(const player::ScenePlayer& p, const player::PlayLoopStats& s, std::ostream& out) {
    out << std::fixed << std::setprecision(1);
    // n ticks span n − 1 frame times (the first at 0 s).
    out << "frames: " << s.ticks << " at " << (s.seconds > 0 && s.ticks > 1 ? static_cast<double>(s.ticks - 1) / s.seconds : 0.0) << " fps, "
        << s.dropped << " dropped, " << s.drawn << " drawn, busy " << (s.seconds > 0 ? 100 * s.busySeconds / s.seconds : 0.0)
        << "% of " << s.seconds << " s\n";
    for (const auto& v : p.inputs()) {
        const auto st = v.input->stats();
        out << "input " << v.input->name() << " (" << v.input->type().protocol << " on " << v.input->bound().text() << "): "
            << counted(st.packets, "packet") << ", " << counted(st.frames, "frame") << ", dropped " << st.malformed << " malformed, " << st.truncated
            << " truncated, " << st.oversized << " oversized, " << st.flooded << " flooding";
        if (st.kernelDropped > 0) out << ", " << st.kernelDropped << " by the kernel (its receive buffer was full)";
        if (v.latency->count() > 0)
            out << std::setprecision(2) << "; latency median " << 1000 * v.latency->median() << " ms, p99 " << 1000 * v.latency->quantile(0.99)
                << " ms" << std::setprecision(1);
        out << "\n";
        for (const auto& m : v.input->messages()) out << "  " << m << "\n";
    }
    out.unsetf(std::ios::floatfield);
}

// The window program beside this one, given the same arguments.
int openWindow(int argc, char** argv) {
    std::vector<char> self(4096);
    const auto n = ::readlink("/proc/self/exe", self.data(), self.size() - 1);
    const std::filesystem::path dir = n > 0 ? std::filesystem::path(std::string(self.data(), static_cast<std::size_t>(n))).parent_path() : std::filesystem::path();
    const auto program = dir / "chartoon-player";
    if (!std::filesystem::exists(program))
        throw UserError("the player window (" + program.string() + ") is not built; --headless plays without one");
    std::vector<char*> args;
    std::string name = program.string();
    args.push_back(name.data());
    // Everything after "play".
    bool after = false;
    for (int i = 1; i < argc; ++i) {
        if (after) args.push_back(argv[i]);
        else if (std::string(argv[i]) == "play") after = true;
    }
    args.push_back(nullptr);
    ::execv(program.c_str(), args.data());
    throw UserError("cannot start " + program.string() + ": " + std::strerror(errno));
}

} // namespace

int playArgc = 0;
char** playArgv = nullptr;

Action addPlayCommand(CLI::App& app) {
    auto o = std::make_shared<PlayOptions>();
    CLI::App* cmd = app.add_subcommand("play", "Play a scene, or a face from a file or live sources, in real time (the Face Player; without --headless, in its window)");
    player::addPlayOptions(*cmd, o->request);
    cmd->add_flag("--headless", o->headless, "No window: play on the clock, count, record and report frames (tests, servers)");
    cmd->add_option("--duration", o->duration, "With --headless: seconds to play (default: the files' length; with live sources or --loop, until Ctrl-C)");
    cmd->add_option("--record", o->record, "With --headless: write what was shown, every frame at the rate: OUT.ctmovie (one per face of a scene: OUT-<face>.ctmovie), or a video or image sequence any exporter writes (OUT.mp4, DIR/frame_%04d.png)");
    cmd->add_flag("--stats", o->stats, "With --headless: print frames, dropped frames, each input's packets and drops and latency at the end");
    cmd->add_flag("--on-packet", o->onPacket, "With --headless: draw a frame as soon as a live packet arrives, besides the frames at the rate (lowest latency)");
    cmd->add_flag("--no-draw", o->noPaint, "With --headless: pose without drawing (measures the sources and posing alone)");
    return [o, cmd] {
        // Given, it is checked (0 included: it is not "the default").
        if (cmd->count("--fps") > 0 || o->request.fps != 0) checkFrameRateOption(o->request.fps);
        // -2 means "not given" to the player (the scene's own hold): given, it is refused.
        if (cmd->count("--hold") > 0 && o->request.hold == -2) throw UserError("--hold is seconds from 0 to 3600, or -1 for never, not -2");
        // Options that do not go together: the command line's to fix (exit 2), window or not.
        try {
            player::checkOptions(o->request);
        } catch (const Error& e) {
            throw UserError(e.what());
        }
        if (!o->headless) {
            if (!o->record.empty() || o->stats || cmd->count("--duration") > 0 || o->onPacket || o->noPaint)
                throw UserError("--record, --stats, --duration, --on-packet and --no-draw are for --headless (the window shows its figures with O)");
            if (!player::displayGiven())
                throw std::runtime_error("no display to open the player window on (DISPLAY is not set); --headless plays without a window");
            return openWindow(playArgc, playArgv);
        }
        if (cmd->count("--duration") > 0 && !(o->duration >= 0)) throw UserError("--duration is 0 or more seconds");
        if (o->request.overlay || o->request.fullScreen) throw UserError("--overlay and --full-screen are the window's: --headless shows nothing");
        if (!o->record.empty()) {
            bool sequence = false;
            if (std::filesystem::path(o->record).extension() != ".ctmovie") {
                try {
                    sequence = player::chooseExporter(registry(), o->record, false).sequence;
                } catch (const Error& e) {
                    throw UserError(std::string("--record: ") + e.what());
                }
            }
            // Said now, not after a performance that could not then be kept. (A sequence's
            // folder is made by its exporter.)
            const std::filesystem::path folder = std::filesystem::path(o->record).parent_path();
            std::error_code ec;
            if (!sequence && !folder.empty() && !std::filesystem::is_directory(folder, ec))
                throw UserError("--record: the folder " + folder.string() + " does not exist");
        }
        Diagnostics sceneWarnings;
        player::Scene scene = player::sceneFor(o->request, registry(), &sceneWarnings);
        for (const auto& w : sceneWarnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
        // What --input and --listen say is the command line's to fix (exit 2).
        const player::ScenePlayerOptions po = [&] {
            try {
                auto options = player::playerOptionsFor(o->request, scene);
                for (const auto& [id, at] : options.inputEndpoints) {
                    const auto endpoint = player::parseEndpoint(at, 0);
                    // A transport the input's protocol does not have is the command line's too.
                    const player::SceneInput* in = scene.input(id);
                    const LiveSourceType* type = in && in->live() ? registry().liveSourceFor(in->protocol) : nullptr;
                    if (type && std::find(type->transports.begin(), type->transports.end(), endpoint.transport) == type->transports.end())
                        throw UserError("--input " + id + ": " + type->protocol + " does not run over " + endpoint.transport);
                }
                if (!options.listenHost.empty()) (void)player::parseEndpoint(options.listenHost, 0);
                if (!o->request.live.empty()) {
                    const LiveSourceType* type = registry().liveSourceFor(o->request.live);
                    if (!type) {
                        std::string known;
                        for (const auto* t : registry().liveSourceTypes()) known += (known.empty() ? "" : ", ") + t->protocol;
                        throw UserError("--live: no live source speaks protocol '" + o->request.live + "' (loaded: " + known + ")");
                    }
                    if (!o->request.listen.empty()) {
                        const auto at = player::parseEndpoint(o->request.listen, 0);
                        if (std::find(type->transports.begin(), type->transports.end(), at.transport) == type->transports.end())
                            throw UserError("--listen: " + type->protocol + " does not run over " + at.transport);
                    }
                }
                return options;
            } catch (const Error& e) {
                throw UserError(e.message());
            }
        }();
        const auto audio = player::audioFor(o->request, scene);
        Diagnostics warnings;
        player::ScenePlayer p(registry(), std::move(scene), po, &warnings);
        for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
        p.start();
        for (const auto& v : p.inputs())
            std::cerr << "listening for " << v.input->type().protocol << " on " << v.input->bound().text() << "\n";
        // Web pages' frames (docs/web.md): the port is taken before anything plays.
        std::unique_ptr<websocket::FrameServer> web;
        if (!o->request.serveWs.empty()) {
            Diagnostics serveWarnings;
            try {
                websocket::BroadcastOptions wo;
                wo.origins = o->request.wsOrigins;
                web = std::make_unique<websocket::FrameServer>(registry(), p.face(0).profile, o->request.serveWs, &serveWarnings, wo);
            } catch (const Error& e) {
                throw UserError("--serve-ws: " + e.message());
            }
            printWarnings(serveWarnings);
            std::cerr << "serving " << p.placement(0).id << "'s frames to web pages on " << web->url() << "\n";
        }

        // One movie per face: the values every tick.
        std::vector<MovieScript> movies(o->record.empty() ? 0 : p.faces());
        const double fps = p.scene().fps;
        // A sound keeps the time: each frame shows what belongs to what is heard.
        std::optional<player::PlaybackClock> clock;
        if (!audio.empty()) {
            std::string whyNot;
            auto sound = player::AudioPlayer::open(audio, &whyNot);
            if (!sound) std::cerr << "chartoon: warning: " << whyNot << "; playing " << audio.string() << " silently, on the wall clock\n";
            clock.emplace(p.duration(), std::move(sound));
            clock->setLoop(o->request.loop);
            clock->play();
        } else if (o->request.loop && p.loopLength() > 0) {
            // Looping, the files start again after their last frame: the wall clock, wrapped.
            clock.emplace(p.loopLength(), nullptr);
            clock->setLoop(true);
            clock->play();
        }
        for (std::size_t i = 0; i < movies.size(); ++i) {
            movies[i].fps = fps;
            for (std::size_t k = 0; k < p.face(i).profile.size(); ++k) movies[i].columns.push_back(p.face(i).profile[k].id);
            movies[i].comments.push_back("# recorded by chartoon play from " + o->request.target);
        }
        player::PlayLoopOptions lo;
        lo.fps = fps;
        // Looping plays until stopped (Ctrl-C), unless --duration says how long.
        lo.duration = o->duration == -1 && o->request.loop ? std::numeric_limits<double>::infinity() : o->duration;
        lo.paint = !o->noPaint;
        lo.onPacket = o->onPacket;
        if (clock) lo.time = [&] { return clock->time(); };
        lo.stop = &stopRequested;
        if (!movies.empty() || web)
            lo.onTick = [&](const player::ScenePlayer& pl, std::size_t, double time, bool) {
                // Late ticks too: a page draws on its own clock, and the last values must reach it.
                if (web) web->frame(time, pl.values(0));
                for (std::size_t i = 0; i < movies.size(); ++i) {
                    const auto& v = pl.values(i);
                    std::vector<double> row(v.size());
                    for (std::size_t k = 0; k < v.size(); ++k) row[k] = v.at(k);
                    movies[i].rows.push_back(std::move(row));
                }
            };
        stopRequested = false;
        auto previousInt = std::signal(SIGINT, requestStop);
        auto previousTerm = std::signal(SIGTERM, requestStop);
        const auto stats = player::runPlayLoop(p, lo);
        std::signal(SIGINT, previousInt);
        std::signal(SIGTERM, previousTerm);
        p.stop();
        const std::string recordExt = std::filesystem::path(o->record).extension().string();
        if (!movies.empty() && movies[0].rows.empty()) throw Error("stopped before the first frame: nothing was recorded");
        if (!movies.empty() && recordExt != ".ctmovie") {
            // What was shown, drawn again frame by frame into the exporter the name asks for.
            const auto s = player::exportScene(registry(), p, {fps, 0, static_cast<double>(movies[0].frames() - 1) / fps, audio, 75}, o->record,
                                               [&](player::ScenePlayer& pl, std::size_t i, double) {
                                                   for (std::size_t f = 0; f < movies.size(); ++f) {
                                                       ParameterValues v(pl.face(f).profile);
                                                       const auto& row = movies[f].rows[std::min(i, movies[f].rows.size() - 1)];
                                                       for (std::size_t k = 0; k < row.size(); ++k) v.setAt(k, row[k]);
                                                       pl.show(f, v);
                                                   }
                                               });
            std::cerr << s.written << ": " << s.frames << " frames at " << formatNumber(fps) << " fps\n";
            movies.clear();
        }
        for (std::size_t i = 0; i < movies.size(); ++i) {
            std::filesystem::path out = o->record;
            if (movies.size() > 1) out.replace_filename(out.stem().string() + "-" + p.placement(i).id + out.extension().string());
            saveMovieScript(movies[i], out);
            std::cerr << out.string() << ": " << movies[i].frames() << " frames at " << formatNumber(fps) << " fps\n";
        }
        if (web) {
            const auto ws = web->stats();
            std::cerr << "web pages: " << ws.accepted << (ws.accepted == 1 ? " connection" : " connections") << " in all, " << ws.sent
                      << " messages sent, " << ws.dropped << " dropped for pages behind";
            if (ws.refused) std::cerr << ", " << ws.refused << " refused or closed";
            std::cerr << "\n";
            for (const auto& why : web->refusals()) std::cerr << "  " << why << "\n";
        }
        if (o->stats) printStats(p, stats, std::cout);
        else std::cerr << stats.ticks << " frames, " << stats.dropped << " dropped\n";
        return 0;
    };
}

} // namespace chartoon::cli
