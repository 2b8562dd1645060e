// The module's JavaScript face: WebPlayer as the class `Engine` (embind), the frame's command
// list and the images as views of the module's memory, and the hand-over of decoded pictures
// (docs/web.md, "The JavaScript API").
#include "web_player.hpp"

#include <chartoon/raster_image.hpp>

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <string>
#include <vector>

namespace chartoon::web {
namespace {

// The frame's numbers, as a Float64Array over the module's memory: valid until the next draw
// (or until memory grows), so the page replays it at once.
emscripten::val commandList(const WebPlayer& p) {
    const auto& list = p.commands().list();
    return emscripten::val(emscripten::typed_memory_view(list.size(), list.data()));
}

int imageCount(const WebPlayer& p) { return static_cast<int>(p.commands().images().size()); }

// Image i of the frame's list as straight RGBA bytes (a copy the page takes at once).
emscripten::val imageRgba(const WebPlayer& p, int i) {
    static std::vector<std::uint8_t> bytes;
    const auto& images = p.commands().images();
    if (i < 0 || static_cast<std::size_t>(i) >= images.size()) return emscripten::val::null();
    const RasterImage& img = *images[static_cast<std::size_t>(i)];
    const std::size_t n = static_cast<std::size_t>(img.width()) * static_cast<std::size_t>(img.height());
    bytes.resize(n * 4);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t px = img.pixels()[k];
        const unsigned a = px >> 24;
        auto straight = [a](unsigned c) { return a ? static_cast<std::uint8_t>(std::min(255u, (c * 255 + a / 2) / a)) : std::uint8_t(0); };
        bytes[k * 4 + 0] = straight((px >> 16) & 0xff);
        bytes[k * 4 + 1] = straight((px >> 8) & 0xff);
        bytes[k * 4 + 2] = straight(px & 0xff);
        bytes[k * 4 + 3] = static_cast<std::uint8_t>(a);
    }
    return emscripten::val(emscripten::typed_memory_view(bytes.size(), bytes.data()));
}
int imageWidth(const WebPlayer& p, int i) { return p.commands().images().at(static_cast<std::size_t>(i))->width(); }
int imageHeight(const WebPlayer& p, int i) { return p.commands().images().at(static_cast<std::size_t>(i))->height(); }

// A picture the page decoded, for the file of that path: RGBA bytes, width × height (a
// Uint8Array or Uint8ClampedArray, which embind copies into the string byte for byte).
std::string provideImage(const std::string& path, int width, int height, const std::string& rgba) {
    try {
        if (width <= 0 || height <= 0 || rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
            return path + ": the decoded picture has " + std::to_string(rgba.size()) + " bytes, not " + std::to_string(width) + "x" +
                   std::to_string(height) + "x4";
        RasterImage::provideDecoded(path, RasterImage::fromRgba(width, height, reinterpret_cast<const std::uint8_t*>(rgba.data())));
        return "";
    } catch (const std::exception& e) {
        return path + ": " + e.what();
    }
}

} // namespace
} // namespace chartoon::web

EMSCRIPTEN_BINDINGS(chartoon) {
    using chartoon::web::WebPlayer;
    emscripten::class_<WebPlayer>("Engine")
        .constructor<>()
        .function("loadFace", &WebPlayer::loadFace)
        .function("loadMotion", &WebPlayer::loadMotion)
        .function("clearMotion", &WebPlayer::clearMotion)
        .function("warnings", &WebPlayer::warnings)
        .function("hasFace", &WebPlayer::hasFace)
        .function("faceWidth", &WebPlayer::faceWidth)
        .function("faceHeight", &WebPlayer::faceHeight)
        .function("duration", &WebPlayer::duration)
        .function("motionFps", &WebPlayer::motionFps)
        .function("parameterCount", &WebPlayer::parameterCount)
        .function("parameterId", &WebPlayer::parameterId)
        .function("parameterMin", &WebPlayer::parameterMin)
        .function("parameterMax", &WebPlayer::parameterMax)
        .function("parameterNeutral", &WebPlayer::parameterNeutral)
        .function("set", &WebPlayer::set)
        .function("unset", &WebPlayer::unset)
        .function("unsetAll", &WebPlayer::unsetAll)
        .function("value", &WebPlayer::value)
        .function("liveStart", &WebPlayer::liveStart)
        .function("liveReceive", &WebPlayer::liveReceive)
        .function("liveStop", &WebPlayer::liveStop)
        .function("lastProblem", &WebPlayer::lastProblem)
        .function("liveFrames", +[](const WebPlayer& p) { return static_cast<double>(p.liveFrames()); })
        .function("liveRefused", +[](const WebPlayer& p) { return static_cast<double>(p.liveRefused()); })
        .function("draw", &WebPlayer::draw)
        .function("commandList", &chartoon::web::commandList)
        .function("imageCount", &chartoon::web::imageCount)
        .function("imageRgba", &chartoon::web::imageRgba)
        .function("imageWidth", &chartoon::web::imageWidth)
        .function("imageHeight", &chartoon::web::imageHeight);
    emscripten::function("provideImage", &chartoon::web::provideImage);
}
