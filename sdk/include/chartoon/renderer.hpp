// The abstract Renderer every output draws through (Cairo, SVG, recording), and the one
// function that draws a Pose with it.
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/geometry.hpp>
#include <chartoon/path.hpp>
#include <chartoon/style.hpp>

#include <vector>

namespace chartoon {

class RasterImage;
struct Pose;

class CHARTOON_API Renderer {
public:
    virtual ~Renderer();
    virtual void save() = 0;
    virtual void restore() = 0;
    // Post-multiplies the current transform (drawing → device).
    virtual void transform(const Affine& m) = 0;
    virtual void fillPath(const Path& path, Colour colour, double opacity) = 0;
    // Round joins and caps: the look of a drawn cartoon line.
    virtual void strokePath(const Path& path, Colour colour, double width, double opacity) = 0;
    // Draws the image's pixels mapped by imageToDrawing.
    virtual void drawImage(const RasterImage& image, const Affine& imageToDrawing, double opacity) = 0;
};

enum class LayerSelection { All, Background, Foreground };

CHARTOON_API void drawPose(Renderer& r, const Pose& pose, LayerSelection which = LayerSelection::All);

struct PosedComponent;
// One component's drawables, as drawPose draws them.
CHARTOON_API void drawComponent(Renderer& r, const PosedComponent& pc);

class Face;
// What a player draws once, with the background: per node (PosedComponent::node), 1 for every
// background layer's component and for the foreground components drawn before any animated
// one — they never move, and nothing that moves is under them (docs/architecture.md,
// "Posing").
CHARTOON_API std::vector<char> staticNodes(const Face& face);
// Draws the components of `pose` whose node is marked in `nodes` (`marked`), or those that are
// not (!marked).
CHARTOON_API void drawPoseNodes(Renderer& r, const Pose& pose, const std::vector<char>& nodes, bool marked);

// Maps a canvas of faceWidth × faceHeight into outWidth × outHeight: uniformly scaled to
// fit and centred.
CHARTOON_API Affine fitTransform(double faceWidth, double faceHeight, double outWidth, double outHeight);

} // namespace chartoon
