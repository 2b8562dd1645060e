// time-scale, flip-time and speed.
#include "slice_support.hpp"

#include <chartoon/error.hpp>

#include <algorithm>

namespace chartoon::operators {

using K = OperatorArgument::Kind;

OperatorType timeScaleOperator() {
    OperatorType op;
    op.id = "time-scale";
    op.displayName = "Time scale";
    op.description = "Stretches (factor > 1) or compresses (< 1) the slice; later knots move by the change in its length.";
    op.arguments = {{"factor", "Factor", K::Number, "", true, {}, "2 makes the slice twice as long", 1e-6, 1e6}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double f = call.number("factor"), t0 = call.t0, t1 = sliceEnd(a, call);
        if (!(f > 0)) throw Error("factor must be positive");
        forSelected(a, call, [&](Channel& c) {
            splitSlice(c, t0, t1);
            for (auto& k : c.knots) {
                if (k.time > t1) k.time += (t1 - t0) * (f - 1);
                else if (k.time > t0) k.time = t0 + (k.time - t0) * f;
            }
        });
    };
    return op;
}

OperatorType flipTimeOperator() {
    OperatorType op;
    op.id = "flip-time";
    op.displayName = "Flip in time";
    op.description = "Plays the slice backwards.";
    op.run = [](Animation& a, const OperatorCall& call) {
        const double t0 = call.t0, t1 = sliceEnd(a, call);
        forSelected(a, call, [&](Channel& c) {
            splitSlice(c, t0, t1);
            auto first = std::find_if(c.knots.begin(), c.knots.end(), [&](const Knot& k) { return k.time >= t0; });
            auto last = std::find_if(first, c.knots.end(), [&](const Knot& k) { return k.time > t1; });
            for (auto it = first; it != last; ++it) it->time = t0 + t1 - it->time;
            std::reverse(first, last);
        });
    };
    return op;
}

OperatorType changeSpeedOperator() {
    OperatorType op;
    op.id = "speed";
    op.displayName = "Change speed";
    op.description = "Plays the whole animation faster (factor > 1) or slower (< 1).";
    op.usesSlice = false;
    op.arguments = {{"factor", "Factor", K::Number, "", true, {}, "2 plays twice as fast", 1e-6, 1e6}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double f = call.number("factor");
        if (!(f > 0)) throw Error("factor must be positive");
        for (auto& c : a.channels)
            if (call.selected(c.parameter))
                for (auto& k : c.knots) k.time /= f;
    };
    return op;
}

} // namespace chartoon::operators
