#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/raster_image.hpp>

#include <cairo.h>
#include <cstring>
#include <fstream>
#include <gdk-pixbuf/gdk-pixbuf.h>

namespace chartoon {
namespace {

// The size a PNG's IHDR declares, read directly: gdk-pixbuf wants more of the file before
// it says, and a bomb needs no more than its header to be refused.
bool pngHeaderSize(const std::filesystem::path& file, int& w, int& h) {
    std::ifstream in(file, std::ios::binary);
    unsigned char b[24] = {};
    if (!in.read(reinterpret_cast<char*>(b), sizeof b)) return false;
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (std::memcmp(b, signature, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) return false;
    auto be = [&](int at) {
        return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) | b[at + 3];
    };
    const std::uint32_t uw = be(16), uh = be(20);
    w = uw > 0x7fffffffu ? -1 : static_cast<int>(uw);
    h = uh > 0x7fffffffu ? -1 : static_cast<int>(uh);
    return true;
}

} // namespace

std::shared_ptr<const RasterImage> RasterImage::load(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw Error("image file not found", file.string());
    checkInputFile(file, limits::documentBytes, "image");
    // The header's size first: a small file may declare a huge image (a decompression bomb).
    int declaredW = 0, declaredH = 0;
    if (!pngHeaderSize(file, declaredW, declaredH) && !gdk_pixbuf_get_file_info(file.c_str(), &declaredW, &declaredH))
        throw Error("cannot decode the image: not a PNG, JPEG or GIF CharToon can read", file.string());
    if (declaredW <= 0 || declaredH <= 0 ||
        static_cast<std::uint64_t>(declaredW) * static_cast<std::uint64_t>(declaredH) > limits::imagePixels)
        throw Error("the image declares " + std::to_string(declaredW) + "x" + std::to_string(declaredH) + " pixels; at most " +
                        std::to_string(limits::imagePixels >> 20) + " million are read",
                    file.string());
    GError* err = nullptr;
    GdkPixbuf* pb = gdk_pixbuf_new_from_file(file.c_str(), &err);
    if (!pb) {
        std::string why = err ? err->message : "unknown error";
        if (err) g_error_free(err);
        throw Error("cannot decode the image: " + why, file.string());
    }
    // GIFs may animate; the first frame is the image.
    const int w = gdk_pixbuf_get_width(pb), h = gdk_pixbuf_get_height(pb);
    const int channels = gdk_pixbuf_get_n_channels(pb), rowstride = gdk_pixbuf_get_rowstride(pb);
    const bool alpha = gdk_pixbuf_get_has_alpha(pb);
    const guchar* src = gdk_pixbuf_read_pixels(pb);
    auto img = std::make_shared<RasterImage>(w, h);
    for (int y = 0; y < h; ++y) {
        const guchar* row = src + static_cast<std::ptrdiff_t>(y) * rowstride;
        for (int x = 0; x < w; ++x) {
            const guchar* p = row + x * channels;
            unsigned a = alpha ? p[3] : 255u;
            auto pre = [a](unsigned c) { return (c * a + 127) / 255; };
            img->pixels_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] =
                (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
        }
    }
    g_object_unref(pb);
    return img;
}

std::string RasterImage::encodePng() const {
    cairo_surface_t* s = cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(pixels_.data())), CAIRO_FORMAT_ARGB32,
        width_, height_, stride());
    std::string out;
    cairo_surface_write_to_png_stream(
        s,
        [](void* closure, const unsigned char* data, unsigned int length) {
            static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
            return CAIRO_STATUS_SUCCESS;
        },
        &out);
    cairo_surface_destroy(s);
    return out;
}

} // namespace chartoon
