// RasterImage in the browser build: the page decodes pictures (the browser has the decoders)
// and hands their pixels over before the face that names them is read.
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/raster_image.hpp>

#include <map>

namespace chartoon {
namespace {

std::map<std::filesystem::path, std::shared_ptr<const RasterImage>>& decoded() {
    static std::map<std::filesystem::path, std::shared_ptr<const RasterImage>> images;
    return images;
}

} // namespace

void RasterImage::provideDecoded(const std::filesystem::path& file, std::shared_ptr<const RasterImage> image) {
    decoded()[file.lexically_normal()] = std::move(image);
}

std::shared_ptr<const RasterImage> RasterImage::load(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw Error("image file not found", file.string());
    const auto it = decoded().find(file.lexically_normal());
    if (it == decoded().end() || !it->second)
        throw Error("cannot decode the image: the page did not decode it (not a PNG, JPEG or GIF the browser can read)", file.string());
    return it->second;
}

std::string RasterImage::encodePng() const {
    throw Error("the browser build does not encode PNG files");
}

} // namespace chartoon
