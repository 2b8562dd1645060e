// The command-line options of a PlayRequest, for the programs that play (`chartoon play` and
// chartoon-player take the same arguments). Header-only: the engine does not need CLI11.
#pragma once

#include <chartoon/player/play_request.hpp>

#include <CLI/CLI.hpp>

namespace chartoon::player {

inline void addPlayOptions(CLI::App& cmd, PlayRequest& r) {
    cmd.add_option("TARGET", r.target, "A scene (.ctscene) or a face (.ctface)")->required()->check(CLI::ExistingFile);
    cmd.add_option("FILE", r.source, "For a face: any importable file to play on it (an animation, a movie script, a tracker's take …)")
        ->check(CLI::ExistingFile);
    cmd.add_option("--map", r.map, "For a face: the .ctmap from FILE's (or the --live source's) channels to the face's parameters")
        ->check(CLI::ExistingFile);
    cmd.add_option("--with", r.with, "For a face: a hand-made animation over the sources (repeatable)")->check(CLI::ExistingFile);
    cmd.add_option("--live", r.live, "For a face: listen for a live protocol (ascii, livelink, openseeface, vmc; `chartoon formats` lists them)");
    cmd.add_option("--listen", r.listen,
                   "Where to listen: for --live, udp://HOST:PORT or tcp://HOST:PORT (default: the protocol's port on 127.0.0.1); "
                   "for a scene, an address (0.0.0.0) for all its inputs");
    cmd.add_option("--input", r.inputs, "For a scene: replace input ID by a file or an endpoint, ID=FILE or ID=udp://HOST:PORT (repeatable)");
    cmd.add_option("--audio", r.audio, "A sound to play along (WAV, OGG, FLAC): the frames follow it (default: the scene's)")
        ->check(CLI::ExistingFile);
    cmd.add_option("--fps", r.fps, "Frames per second (default: the scene's, 60 for a face)");
    cmd.add_option("--size", r.size, "For a face: the canvas, WxH (default 1280x720)");
    cmd.add_flag("--loop", r.loop, "Play the files again from their start at their end");
    cmd.add_flag("--overlay", r.overlay, "In the window: start with the overlay of fps, drops and latency shown (O toggles it)");
    cmd.add_flag("--full-screen", r.fullScreen, "In the window: start in full screen (F11 toggles it, Esc leaves it)");
    cmd.add_option("--serve-ws", r.serveWs,
                   "Send every frame's values (of the scene's first face) to web pages over a WebSocket, in the ascii protocol, for "
                   "the web player's live mode: [ADDR:]PORT (or ws://ADDR:PORT/), on 127.0.0.1 unless ADDR says otherwise (docs/web.md)")
        ->type_name("[ADDR:]PORT");
    cmd.add_option("--ws-origin", r.wsOrigins,
                   "With --serve-ws: let pages of this origin read the stream, besides this machine's (e.g. https://studio.example:8443; "
                   "null for pages opened from files; * for any site) (repeatable)")
        ->type_name("ORIGIN");
    cmd.add_option("--au-scale", r.auScale,
                   "The files' largest action-unit intensity (AUnn_r): 5 for OpenFace's own, 1 for 0–1; brought to each map's "
                   "(its au-scale, else 5). Default: told from each take")
        ->check(CLI::PositiveNumber)
        ->type_name("MAX");
    cmd.add_option("--hold", r.hold, "Seconds a silent live source holds its values before fading them to neutral (default: the scene's, 1; -1: never)");
}

} // namespace chartoon::player
