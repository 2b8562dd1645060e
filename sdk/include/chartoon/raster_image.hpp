// Decoded raster images (PNG, JPEG, GIF through gdk-pixbuf; in the browser, by the page), held as premultiplied ARGB32
// pixels, the layout Cairo draws from.
#pragma once

#include <chartoon/export.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace chartoon {

class CHARTOON_API RasterImage {
public:
    RasterImage(int width, int height); // transparent
    // Straight (not premultiplied) RGBA bytes, row by row, as a browser's canvas gives them.
    static std::shared_ptr<RasterImage> fromRgba(int width, int height, const std::uint8_t* rgba);
    // Throws chartoon::Error naming the file when it is missing or cannot be decoded.
    static std::shared_ptr<const RasterImage> load(const std::filesystem::path& file);
#if defined(__EMSCRIPTEN__)
    // The browser build links no image decoder: the page decodes each picture a face names and
    // hands it over here, under the file's path, before the face is read; load() returns it.
    static void provideDecoded(const std::filesystem::path& file, std::shared_ptr<const RasterImage> image);
#endif

    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    int stride() const noexcept { return width_ * 4; }
    const std::uint32_t* pixels() const noexcept { return pixels_.data(); }
    std::uint32_t* pixels() noexcept { return pixels_.data(); }
    // The image as a PNG file's bytes (for SVG embedding).
    std::string encodePng() const;

private:
    int width_, height_;
    std::vector<std::uint32_t> pixels_; // premultiplied ARGB, native endian
};

} // namespace chartoon
