#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/raster_image.hpp>

namespace chartoon {

RasterImage::RasterImage(int width, int height)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0u) {}

std::shared_ptr<RasterImage> RasterImage::fromRgba(int width, int height, const std::uint8_t* rgba) {
    if (width <= 0 || height <= 0 || static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > limits::imagePixels)
        throw Error("an image of " + std::to_string(width) + "x" + std::to_string(height) + " pixels; at most " +
                    std::to_string(limits::imagePixels >> 20) + " million are read");
    auto img = std::make_shared<RasterImage>(width, height);
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* p = rgba + i * 4;
        const unsigned a = p[3];
        auto pre = [a](unsigned c) { return (c * a + 127) / 255; };
        img->pixels_[i] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
    }
    return img;
}

} // namespace chartoon
