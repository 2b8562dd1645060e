// time-scale, flip-time, speed and insert-time.
#include "slice_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>

#include <algorithm>
#include <cmath>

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

namespace chartoon::operators {

OperatorType insertTimeOperator() {
    OperatorType op;
    op.id = "insert-time";
    op.displayName = "Insert time";
    op.description = "Opens a gap at the slice's start: later knots move later and the channel holds its value across the gap.";
    op.arguments = {{"length", "Length (s)", K::Number, "0", false, {}, "seconds to insert; 0: the slice's length", 0, limits::duration}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double t0 = call.t0;
        double length = call.number("length");
        if (length == 0) {
            if (!std::isfinite(call.t1)) throw Error("give the length, or a slice whose length to insert");
            length = call.t1 - t0;
        }
        if (length <= 0) return;
        forSelected(a, call, [&](Channel& c) {
            if (c.endTime() <= t0) return; // it holds from there on anyway
            const double held = c.valueAt(t0, 0);
            c.splitAt(t0);
            for (auto& k : c.knots)
                if (k.time > t0) k.time += length;
            c.insert({t0 + length, held}); // every moved knot lies beyond it
        });
    };
    return op;
}

} // namespace chartoon::operators
