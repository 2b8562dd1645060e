// What the editor draws over the face: the grid, the selection, control points by kind
// (green crosses for masters), their ranges and range handles, and skeletons.
#pragma once

#include "studio_state.hpp"

#include <cairo.h>

namespace chartoon::studio {

struct OverlayOptions {
    bool grid = false;
    double gridStep = 10;
    bool ranges = true;
    bool skeletons = true;
    bool pointKinds = true;
};

// Where a range handle of a master point sits (drawing coordinates): the point at the
// parameter's min or max along one axis.
struct RangeHandle {
    PointRef point;
    char axis = 'x';
    bool atMax = false;
    Point where;
    // A master not driven yet: its crosses stand a little either side of it; dragging one
    // asks for the parameter.
    bool pending = false;
};

// How far either side of the rest the crosses of an undriven master stand (drawing units).
inline constexpr double pendingReach = 10;

std::vector<RangeHandle> rangeHandles(StudioState& state, const std::string& componentId);

// The rest bounds of what is selected (drawing coordinates), for the scale handles at its
// corners.
Bounds selectionBounds(StudioState& state);

void drawOverlay(cairo_t* cr, StudioState& state, const Affine& view, const OverlayOptions& o);

} // namespace chartoon::studio
