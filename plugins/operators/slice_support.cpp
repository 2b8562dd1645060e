#include "slice_support.hpp"

#include <algorithm>
#include <cmath>

namespace chartoon::operators {

double sliceEnd(const Animation& a, const OperatorCall& call) {
    return std::isfinite(call.t1) ? call.t1 : std::max(a.duration(), call.t0);
}

void splitSlice(Channel& c, double t0, double t1) {
    for (double t : {t0, t1})
        if (std::isfinite(t) && !c.knots.empty() && t > c.startTime() && t < c.endTime()) c.splitAt(t);
}

bool inSlice(const Knot& k, double t0, double t1) { return k.time >= t0 && k.time <= t1; }

void forSelected(Animation& a, const OperatorCall& call, const std::function<void(Channel&)>& fn) {
    for (auto& c : a.channels)
        if (call.selected(c.parameter) && !c.knots.empty()) fn(c);
}

void sortKnots(Channel& c) {
    std::stable_sort(c.knots.begin(), c.knots.end(), [](const Knot& x, const Knot& y) { return x.time < y.time; });
}

} // namespace chartoon::operators
