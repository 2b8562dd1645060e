#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>
#include <chartoon/renderer.hpp>

#include <algorithm>

namespace chartoon {

Renderer::~Renderer() = default;

void drawPose(Renderer& r, const Pose& pose, LayerSelection which) {
    for (const auto& pc : pose.components) {
        if (!pc.visible) continue;
        if (which == LayerSelection::Background && !pc.layer.background()) continue;
        if (which == LayerSelection::Foreground && pc.layer.background()) continue;
        for (const auto& d : pc.drawables) {
            const double opacity = d.style.opacity;
            if (d.kind == Drawable::Kind::Image) {
                if (d.image) r.drawImage(*d.image, d.imageToDrawing, opacity);
                if (d.style.stroked() && !d.outline().empty()) r.strokePath(d.outline(), d.style.stroke, d.style.strokeWidth, opacity);
                continue;
            }
            if (d.style.filled && !d.fill.empty() && !d.style.fill.transparent()) r.fillPath(d.fill, d.style.fill, opacity);
            if (d.style.stroked() && !d.outline().empty()) r.strokePath(d.outline(), d.style.stroke, d.style.strokeWidth, opacity);
        }
    }
}

Affine fitTransform(double faceWidth, double faceHeight, double outWidth, double outHeight) {
    if (faceWidth <= 0 || faceHeight <= 0) return {};
    double s = std::min(outWidth / faceWidth, outHeight / faceHeight);
    return Affine::translation((outWidth - faceWidth * s) / 2, (outHeight - faceHeight * s) / 2) * Affine::scaling(s, s);
}

} // namespace chartoon
