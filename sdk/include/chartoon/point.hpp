// The points components are made of: master and slave control points, frozen and fixed
// points (docs/architecture.md, "Model: points"), and the parameter drives that move them.
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/geometry.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace chartoon {

enum class PointKind { Master, Slave, Frozen, Fixed };

CHARTOON_API std::string_view toString(PointKind k);
CHARTOON_API std::optional<PointKind> parsePointKind(std::string_view s);

// One coordinate (or a behaviour) driven by a parameter: it is `atMin` when the parameter
// is at its min, the rest value at its neutral, `atMax` at its max, piecewise linearly.
struct CHARTOON_API Drive {
    std::string parameter; // empty: not driven
    double atMin = 0, atMax = 0;
    int parameterIndex = -1; // resolved against the face's profile when the face is bound

    bool active() const { return !parameter.empty(); }
    // The range [lo, hi] the drive sweeps.
    double low() const { return atMin < atMax ? atMin : atMax; }
    double high() const { return atMin < atMax ? atMax : atMin; }
    bool contains(double rest) const { return low() <= rest && rest <= high(); }
    friend bool operator==(const Drive& a, const Drive& b) {
        return a.parameter == b.parameter && a.atMin == b.atMin && a.atMax == b.atMax;
    }
};

struct CHARTOON_API ControlPoint {
    std::string id;   // unique within its component; may be empty when nothing refers to it
    PointKind kind = PointKind::Frozen;
    Point rest;
    Drive x, y;       // masters only
    std::string master; // slaves only: "point" in the same component or "component/point"
    std::string label;
    double step = 0;  // granularity of the displacement, in drawing units; 0 = continuous

    // Resolved when the face is bound: where the master of a slave is (a Face::nodes() index).
    int masterNode = -1, masterPoint = -1;
    int line = 0; // where it was read from, for messages; not part of the document

    bool driven() const { return x.active() || y.active(); }
    friend bool operator==(const ControlPoint& a, const ControlPoint& b) {
        return a.id == b.id && a.kind == b.kind && a.rest == b.rest && a.x == b.x && a.y == b.y &&
               a.master == b.master && a.label == b.label && a.step == b.step;
    }
};

} // namespace chartoon
