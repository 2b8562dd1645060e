// The SVG renderer: the same drawing calls written as an SVG document.
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/renderer.hpp>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace chartoon {

struct Pose;

class CHARTOON_API SvgRenderer final : public Renderer {
public:
    SvgRenderer(double width, double height, std::optional<Colour> background);
    void save() override;
    void restore() override;
    void transform(const Affine& m) override;
    void fillPath(const Path& path, Colour colour, double opacity) override;
    void strokePath(const Path& path, Colour colour, double width, double opacity) override;
    void drawImage(const RasterImage& image, const Affine& imageToDrawing, double opacity) override;
    // Closes every open group and returns the document.
    std::string finish();

private:
    void indent();
    std::ostringstream out_;
    std::vector<int> groupsPerSave_;
    int depth_ = 1;
};

CHARTOON_API std::string renderSvg(const Pose& pose, double width, double height, const Affine& view,
                                   std::optional<Colour> background);

} // namespace chartoon
