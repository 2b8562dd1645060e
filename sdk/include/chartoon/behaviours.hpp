// What any component can do besides changing shape: translate, scale about an anchor, and
// show or hide, each driven by a parameter (docs/architecture.md, "Model: behaviours and visibility").
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/geometry.hpp>
#include <chartoon/point.hpp>

#include <string>

namespace chartoon {

struct CHARTOON_API Visibility {
    std::string parameter; // empty: always visible
    double from = 0, to = 0; // visible while from ≤ value ≤ to (raw parameter values)
    int parameterIndex = -1;

    bool active() const { return !parameter.empty(); }
    friend bool operator==(const Visibility& a, const Visibility& b) {
        return a.parameter == b.parameter && a.from == b.from && a.to == b.to;
    }
};

struct CHARTOON_API Behaviours {
    Drive translateX, translateY; // offsets; rest 0
    Drive scaleX, scaleY;         // factors; rest 1
    Point scaleAnchor;
    Visibility visibility;

    bool animated() const {
        return translateX.active() || translateY.active() || scaleX.active() || scaleY.active() ||
               visibility.active();
    }
    friend bool operator==(const Behaviours&, const Behaviours&) = default;
};

} // namespace chartoon
