// A skeleton component: a skeleton (polyline or polygon of control and fixed points) that
// drives a body (polyline or polygon of fixed and frozen points, filled and smoothed like a
// contour). The binding is computed from the rest pose, stored in the file, and recomputed
// only by rebind().
#pragma once

#include "skeleton_binding.hpp"

#include <chartoon/component.hpp>
#include <chartoon/contour.hpp>
#include <chartoon/registry.hpp>

namespace chartoon::components {

class SkeletonComponent final : public ComponentBase<SkeletonComponent> {
public:
    explicit SkeletonComponent(SkeletonKind kind);

    void load(const XmlElement& e, const LoadContext& ctx, int version) override;
    void save(XmlElement& e, const SaveContext& ctx) const override;
    void check(const XmlReader& reader, Diagnostics& out) const override;
    void pose(const PoseContext& ctx, std::span<const Point> skeleton, PosedComponent& out) const override;
    void transformRest(const Affine& m) override;
    std::vector<std::string> editableLists() const override { return {"body"}; }
    std::vector<ControlPoint>* editablePoints(std::string_view list) override;
    // A skeleton point added or removed binds the whole body anew (bindings name skeleton
    // points by number); a body point added is bound from its place.
    void insertPoint(std::string_view list, std::size_t index, const ControlPoint& p) override;
    void removePoint(std::string_view list, std::size_t index) override;
    // The body's segments shape the body; the skeleton's shape its drawing (when shown).
    bool hasSegments(std::string_view list) const override { return list.empty() || list == "body"; }
    int segmentCount(std::string_view list) const override;
    bool segmentFlag(std::string_view list, int segment, SegmentFlag flag) const override;
    void setSegmentFlag(std::string_view list, int segment, SegmentFlag flag, bool on) override;
    std::string placeDefault(Point centre, double size) override;
    // A moved body point is bound anew from its new place (the rest of the binding stays).
    void editedPoint(std::string_view list, std::size_t index) override;
    std::vector<ComponentAction> actions() const override;
    bool runAction(std::string_view key) override;
    std::optional<std::string> property(std::string_view key) const override;
    bool setProperty(std::string_view key, std::string_view value) override;

    SkeletonKind kind() const { return kind_; }
    // Binds every fixed body point anew from the rest pose.
    void rebind();
    std::vector<Point> skeletonRest() const;

    bool skeletonClosed = false;
    bool bodyClosed = true;
    std::vector<ControlPoint> body;
    IndexRanges smooth, invisible; // body segments
    std::vector<PointBinding> binding; // one per body point

    // Whether the skeleton itself is drawn, over the body and in its own style: never (the
    // default), always, or while a parameter is within [from, to] (raw values).
    struct SkeletonDrawing {
        enum class When { Never, Always, While };
        When when = When::Never;
        std::string parameter;
        double from = 0, to = 0;
        Style style;
        IndexRanges smooth, invisible; // skeleton segments
        SkeletonDrawing() {
            style.filled = false;
            style.stroke = Colour{0x55, 0x55, 0x55};
            style.strokeWidth = 1;
        }
    } skeletonDrawing;

    void collectParameters(std::vector<std::string>& out) const override;
    void renameReferences(const Renamer& r) override;

private:
    bool skeletonShown(const PoseContext& ctx) const;
    IndexRanges* flags(std::string_view list, SegmentFlag flag);
    SkeletonKind kind_;
};

ComponentType pointSkeletonType();
ComponentType edgeSkeletonType();

} // namespace chartoon::components
