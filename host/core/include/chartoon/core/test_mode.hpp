// Test Mode: place a control point and get back the parameter values that put it there —
// the inverse of the mapping, clamped to the ranges and snapped to the granularity — and
// the posed face.
#pragma once

#include <chartoon/face.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>

#include <string>
#include <vector>

namespace chartoon::core {

struct TestModeResult {
    ParameterValues values;
    std::vector<std::string> changed; // the parameters the drag set
    Pose pose;
};

// `target` is in drawing coordinates. A slave is dragged through its master. Throws
// chartoon::Error for an unknown component or point, or a point nothing drives.
TestModeResult dragControlPoint(const Face& face, const ParameterValues& current, const std::string& componentId,
                                std::size_t pointIndex, Point target);

// The normalized t ∈ [-1, 1] whose mapped value is nearest to `wanted`.
double inverseMap(double wanted, double atMin, double rest, double atMax);

} // namespace chartoon::core
