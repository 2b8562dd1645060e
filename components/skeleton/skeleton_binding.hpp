// Binding a skeleton's body to it (computed once from the rest pose) and posing the body
// from the posed skeleton, as docs/architecture.md ("Model: skeletons") defines for point and edge skeletons.
#pragma once

#include <chartoon/geometry.hpp>
#include <chartoon/point.hpp>
#include <chartoon/pose.hpp>

#include <span>
#include <vector>

namespace chartoon::components {

enum class SkeletonKind { Point, Edge };

// Fixed body points bind: to the nearest skeleton point, keeping their offset (Point); or to
// the nearest skeleton edge AB, keeping the clamped ratio r of their projection and their
// offset (a, b) in the edge's frame (Edge). Frozen body points bind to nothing. Ties go to
// the lower index.
std::vector<PointBinding> bindBody(SkeletonKind kind, std::span<const Point> skeleton, bool skeletonClosed,
                                   std::span<const ControlPoint> body);

// Where each body point is for a posed skeleton.
std::vector<Point> poseBody(std::span<const Point> skeleton, bool skeletonClosed, std::span<const ControlPoint> body,
                            std::span<const PointBinding> binding);

// The edge frame: unit tangent along AB and unit normal (tangent turned a quarter towards +y).
struct EdgeFrame {
    Point tangent, normal;
};
EdgeFrame edgeFrame(Point a, Point b);

int edgeCount(std::size_t points, bool closed);

} // namespace chartoon::components
