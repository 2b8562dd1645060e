// A polyline or polygon of points, with spline-smoothed runs and invisible segments.
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/contour.hpp>
#include <chartoon/registry.hpp>

namespace chartoon::components {

class ContourComponent final : public ComponentBase<ContourComponent> {
public:
    explicit ContourComponent(bool closed);

    void load(const XmlElement& e, const LoadContext& ctx, int version) override;
    void save(XmlElement& e, const SaveContext& ctx) const override;
    void check(const XmlReader& reader, Diagnostics& out) const override;
    void pose(const PoseContext& ctx, std::span<const Point> pts, PosedComponent& out) const override;
    std::optional<std::string> property(std::string_view key) const override;
    bool setProperty(std::string_view key, std::string_view value) override;

    void insertPoint(std::string_view list, std::size_t index, const ControlPoint& p) override;
    void removePoint(std::string_view list, std::size_t index) override;
    bool hasSegments(std::string_view list) const override { return list.empty(); }
    int segmentCount(std::string_view list) const override { return list.empty() ? segmentCount() : 0; }
    bool segmentFlag(std::string_view list, int segment, SegmentFlag flag) const override;
    void setSegmentFlag(std::string_view list, int segment, SegmentFlag flag, bool on) override;
    std::string placeDefault(Point centre, double size) override;

    bool closed() const { return closed_; }
    IndexRanges smooth;    // segment indices drawn as a spline
    IndexRanges invisible; // segment indices not stroked

    int segmentCount() const;

private:
    bool closed_;
};

ComponentType polylineType();
ComponentType polygonType();

} // namespace chartoon::components
