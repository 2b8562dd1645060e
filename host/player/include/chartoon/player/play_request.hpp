// What to play, as `chartoon play` and the player window are asked on their command lines: a
// scene, or a face with a file and live sources; turned into the scene and the player's
// options both programs play (docs/player.md).
#pragma once

#include <chartoon/player/scene_player.hpp>

#include <string>
#include <vector>

namespace chartoon::player {

struct PlayRequest {
    std::string target;              // a .ctscene or a .ctface
    std::string source, map, live, listen, audio, size; // size: WxH, for a face (default 1280x720)
    std::string serveWs;             // [ADDR:]PORT: the first face's frames to web pages (docs/web.md)
    std::vector<std::string> wsOrigins; // pages of other origins let in to read them ("*": any)
    std::vector<std::string> with;   // hand-made animations over a face's sources
    std::vector<std::string> inputs; // a scene's inputs replaced: ID=FILE or ID=udp://…
    double fps = 0, hold = -2;
    double auScale = 0; // --au-scale: the files' largest action-unit intensity (0: told from each take)
    bool loop = false;
    bool overlay = false, fullScreen = false; // the window's, at its start
};

// Throws chartoon::Error for options that do not go together (the command line's mistake,
// before any file is read).
void checkOptions(const PlayRequest& request);
// The scene to play: the scene file, or a scene of the one face; throws chartoon::Error for
// options that do not go together (checkOptions) or files that cannot be read. Warnings go
// to `warnings`.
Scene sceneFor(const PlayRequest& request, const Registry& registry, Diagnostics* warnings = nullptr);
ScenePlayerOptions playerOptionsFor(const PlayRequest& request, const Scene& scene);
// The sound to play: --audio, else the scene's (resolved), else none.
std::filesystem::path audioFor(const PlayRequest& request, const Scene& scene);
// Whether a window can be opened at all (DISPLAY or WAYLAND_DISPLAY is set): asked before the
// player window starts, to point to --headless rather than fail inside GTK.
bool displayGiven();

} // namespace chartoon::player
