// A raster picture (PNG, JPEG or GIF) stretched into the parallelogram of its points:
// two points give an upright rectangle (top-left, bottom-right), three give any
// parallelogram (top-left, top-right, bottom-left).
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/raster_image.hpp>
#include <chartoon/registry.hpp>

#include <filesystem>
#include <memory>

namespace chartoon::components {

class ImageComponent final : public ComponentBase<ImageComponent> {
public:
    ImageComponent();
    void load(const XmlElement& e, const LoadContext& ctx, int version) override;
    void save(XmlElement& e, const SaveContext& ctx) const override;
    void check(const XmlReader& reader, Diagnostics& out) const override;
    void pose(const PoseContext& ctx, std::span<const Point> pts, PosedComponent& out) const override;
    std::optional<std::string> property(std::string_view key) const override;
    bool setProperty(std::string_view key, std::string_view value) override;
    // The picture's own proportions, `size` across its longer side; needs the file first.
    std::string placeDefault(Point centre, double size) override;

    const std::filesystem::path& file() const { return file_; }
    // Throws chartoon::Error when the file is missing or not an image.
    void setFile(const std::filesystem::path& absolute);

private:
    std::filesystem::path file_; // absolute
    std::shared_ptr<const RasterImage> image_;
    // The file named was not there: the face still opens (a placeholder is drawn, the check
    // warns), so the designer can point it at the picture again.
    std::string missing_;
};

ComponentType imageType();

} // namespace chartoon::components
