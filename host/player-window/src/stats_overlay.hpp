// The player's overlay: frames per second, dropped frames, and per live input its packets,
// drops and latency, drawn over the scene in its top left corner.
#pragma once

#include <chartoon/player/scene_player.hpp>

#include <string>
#include <vector>

typedef struct _cairo cairo_t;

namespace chartoon::playerui {

struct FrameRate {
    double fps = 0;        // frames shown on the clock's ticks per second (those of the last second, over their span)
    std::size_t dropped = 0;
    double time = 0;       // play time
    bool playing = false;
    double drawn = 0;      // frames drawn per second: the ticks' and those drawn at once for packets
};

// The overlay's lines of text, top to bottom.
std::vector<std::string> overlayLines(const player::ScenePlayer& player, const FrameRate& rate);
// Lines wider than the canvas (when its width is given) are broken between words. Returns the
// pixels it covered.
PixelRect drawOverlay(cairo_t* cr, const std::vector<std::string>& lines, double canvasWidth = 0);

} // namespace chartoon::playerui
