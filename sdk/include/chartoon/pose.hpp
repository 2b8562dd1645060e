// Evaluation: face + parameter values → Pose, the posed geometry ready to draw. Pure: it
// never changes the face and may run on many threads at once (DESIGN §3).
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/geometry.hpp>
#include <chartoon/layer.hpp>
#include <chartoon/path.hpp>
#include <chartoon/style.hpp>

#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace chartoon {

class Component;
class Face;
class ParameterValues;
class RasterImage;

struct CHARTOON_API Drawable {
    enum class Kind { Shape, Image };
    Kind kind = Kind::Shape;
    Path fill;   // the area to fill when style.filled (closed subpaths)
    Path stroke; // the outline to stroke: only the visible segments
    Style style;
    std::shared_ptr<const RasterImage> image; // Kind::Image
    Affine imageToDrawing;                    // image pixels (0..w, 0..h) → drawing
};

struct CHARTOON_API PosedComponent {
    const Component* component = nullptr;
    int componentIndex = -1; // in Face::components()
    Layer layer;
    bool visible = true;
    Affine transform;             // the behaviours (translate, scale) as one transform
    std::vector<Point> points;    // posed, behaviours applied, in drawing coordinates
    std::vector<Drawable> drawables;

    Bounds bounds() const;
};

struct CHARTOON_API Pose {
    std::vector<PosedComponent> components; // in drawing order
    const PosedComponent* find(std::string_view componentId) const;
};

// What a component type's pose() may read.
struct CHARTOON_API PoseContext {
    const Face& face;
    const ParameterValues& values;
    std::span<const double> normalized; // per parameter, in [-1, 1]
};

CHARTOON_API Pose pose(const Face& face, const ParameterValues& values);
// Only the components of the given layers (for a player's cached background).
CHARTOON_API Pose pose(const Face& face, const ParameterValues& values, bool background, bool foreground);

} // namespace chartoon
