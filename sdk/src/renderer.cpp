#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>
#include <chartoon/renderer.hpp>
#include <chartoon/face.hpp>
#include <chartoon/component.hpp>

#include <algorithm>

namespace chartoon {

Renderer::~Renderer() = default;

void drawComponent(Renderer& r, const PosedComponent& pc) {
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

void drawPose(Renderer& r, const Pose& pose, LayerSelection which) {
    for (const auto& pc : pose.components) {
        if (!pc.visible) continue;
        if (which == LayerSelection::Background && !pc.layer.background()) continue;
        if (which == LayerSelection::Foreground && pc.layer.background()) continue;
        drawComponent(r, pc);
    }
}

std::vector<char> staticNodes(const Face& face) {
    const auto& nodes = face.nodes();
    std::vector<char> out(nodes.size(), 0);
    bool moving = false;
    for (int index : face.drawingOrder()) {
        const auto ni = static_cast<std::size_t>(index);
        const Component& top = *face.components()[static_cast<std::size_t>(nodes[ni].topLevel)];
        if (top.layer.background()) {
            out[ni] = 1;
            continue;
        }
        // The first foreground component that moves ends the prefix: all above it is drawn
        // every frame, static or not, to keep the drawing order.
        moving = moving || top.animated();
        out[ni] = moving ? 0 : 1;
    }
    return out;
}

void drawPoseNodes(Renderer& r, const Pose& pose, const std::vector<char>& nodes, bool marked) {
    for (const auto& pc : pose.components) {
        if (!pc.visible) continue;
        const bool in = pc.node >= 0 && static_cast<std::size_t>(pc.node) < nodes.size() && nodes[static_cast<std::size_t>(pc.node)];
        if (in == marked) drawComponent(r, pc);
    }
}

Affine fitTransform(double faceWidth, double faceHeight, double outWidth, double outHeight) {
    if (faceWidth <= 0 || faceHeight <= 0) return {};
    double s = std::min(outWidth / faceWidth, outHeight / faceHeight);
    return Affine::translation((outWidth - faceWidth * s) / 2, (outHeight - faceHeight * s) / 2) * Affine::scaling(s, s);
}

} // namespace chartoon
