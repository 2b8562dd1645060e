// smooth, tremble, sharpen and simplify.
#include "slice_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <random>

namespace chartoon::operators {

using K = OperatorArgument::Kind;

OperatorType smoothOperator() {
    OperatorType op;
    op.id = "smooth";
    op.displayName = "Smooth";
    op.description = "Averages each knot with its neighbours: takes the jitter out of captured data. Steps (two knots at one time) are kept, and "
                     "no average reaches across one.";
    op.arguments = {
        {"radius", "Radius (knots)", K::Integer, "2", false, {}, "neighbours on each side", 1, 1000},
        {"passes", "Passes", K::Integer, "1", false, {}, "times to repeat", 1, 100},
    };
    op.run = [](Animation& a, const OperatorCall& call) {
        const int r = call.integer("radius"), passes = call.integer("passes");
        if (r < 1 || passes < 1) throw Error("radius and passes must be at least 1");
        const double t0 = call.t0, t1 = sliceEnd(a, call);
        forSelected(a, call, [&](Channel& c) {
            // A step — two knots at one time, as lip-sync shapes and sampled switches have — is a
            // jump meant as such: its knots keep their values, and the knots between two steps
            // are averaged among themselves only (averaging by position across a jump mixed
            // the shapes before and after it).
            const auto& k = c.knots;
            const int n = static_cast<int>(k.size());
            auto atStep = [&](int i) {
                const auto t = k[static_cast<std::size_t>(i)].time;
                return (i > 0 && k[static_cast<std::size_t>(i - 1)].time == t) || (i + 1 < n && k[static_cast<std::size_t>(i + 1)].time == t);
            };
            for (int pass = 0; pass < passes; ++pass) {
                const std::vector<Knot> before = c.knots;
                for (int i = 0; i < n; ++i) {
                    if (!inSlice(before[static_cast<std::size_t>(i)], t0, t1) || atStep(i)) continue;
                    double sum = 0;
                    int count = 0;
                    for (int j = i; j >= std::max(0, i - r) && !atStep(j); --j, ++count) sum += before[static_cast<std::size_t>(j)].value;
                    for (int j = i + 1; j <= std::min(n - 1, i + r) && !atStep(j); ++j, ++count) sum += before[static_cast<std::size_t>(j)].value;
                    c.knots[static_cast<std::size_t>(i)].value = sum / count;
                }
            }
        });
    };
    return op;
}

OperatorType trembleOperator() {
    OperatorType op;
    op.id = "tremble";
    op.displayName = "Tremble";
    op.description = "Adds a seeded, reproducible random tremble to the slice.";
    op.arguments = {
        {"amplitude", "Amplitude", K::Number, "0.05", false, {}, "largest deviation, in parameter units"},
        {"frequency", "Frequency (Hz)", K::Number, "8", false, {}, "tremble knots per second", 0.001, 1000},
        {"seed", "Seed", K::Integer, "1", false, {}, "the same seed gives the same tremble", 0, 2147483647},
    };
    op.run = [](Animation& a, const OperatorCall& call) {
        const double amp = call.number("amplitude"), freq = call.number("frequency");
        if (!(freq > 0)) throw Error("frequency must be positive");
        const double t0 = call.t0, t1 = sliceEnd(a, call);
        forSelected(a, call, [&](Channel& c) {
            // One generator per channel, seeded from the seed and the channel's name: the
            // same on every machine (mt19937's sequence is fixed by the standard).
            std::uint32_t seed = static_cast<std::uint32_t>(call.integer("seed"));
            for (char ch : c.parameter) seed = seed * 31u + static_cast<unsigned char>(ch);
            std::mt19937 gen(seed);
            auto noise = [&] { return static_cast<double>(gen()) / 4294967295.0 * 2 - 1; };
            const double steps = std::floor((t1 - t0) * freq + 1e-9);
            if (steps + static_cast<double>(c.knots.size()) > static_cast<double>(limits::knotCount))
                throw Error("the tremble would make " + formatNumber(steps + 1) + " knots; lower the frequency or the slice");
            // The tremble's knots replace any knot at the same time; built in one pass, as
            // both lists are in time order.
            std::vector<Knot> tremble;
            tremble.reserve(static_cast<std::size_t>(steps) + 1);
            for (long i = 0; i <= static_cast<long>(steps); ++i) {
                const double t = t0 + static_cast<double>(i) / freq;
                tremble.push_back({t, call.clamp(c.parameter, c.valueAt(t, 0) + amp * noise())});
            }
            std::vector<Knot> merged;
            merged.reserve(tremble.size() + c.knots.size());
            std::size_t j = 0;
            for (const auto& k : tremble) {
                for (; j < c.knots.size() && c.knots[j].time <= k.time; ++j)
                    if (c.knots[j].time != k.time) merged.push_back(c.knots[j]);
                merged.push_back(k);
            }
            merged.insert(merged.end(), c.knots.begin() + static_cast<std::ptrdiff_t>(j), c.knots.end());
            c.knots = std::move(merged);
        });
    };
    return op;
}

OperatorType sharpenOperator() {
    OperatorType op;
    op.id = "sharpen";
    op.displayName = "Sharpen";
    op.description = "Turns each gradual change in the slice into a step: hold, then jump.";
    op.arguments = {{"at", "Step at", K::Number, "0.5", false, {}, "where in each change the jump falls, 0–1", 0, 1}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double at = call.number("at");
        if (at < 0 || at > 1) throw Error("at must be between 0 and 1");
        const double t0 = call.t0, t1 = sliceEnd(a, call);
        forSelected(a, call, [&](Channel& c) {
            std::vector<Knot> out;
            for (std::size_t i = 0; i < c.knots.size(); ++i) {
                const Knot& k = c.knots[i];
                out.push_back(k);
                if (i + 1 == c.knots.size()) break;
                const Knot& next = c.knots[i + 1];
                if (!inSlice(k, t0, t1) || !inSlice(next, t0, t1) || next.time <= k.time || next.value == k.value) continue;
                const double tm = k.time + at * (next.time - k.time);
                out.push_back({tm, k.value});
                out.push_back({tm, next.value});
            }
            c.knots = std::move(out);
        });
    };
    return op;
}

OperatorType simplifyOperator() {
    OperatorType op;
    op.id = "simplify";
    op.displayName = "Simplify";
    op.description = "Drops knots of dense (tracked) data while staying within a tolerance of the original curve.";
    op.arguments = {{"tolerance", "Tolerance", K::Number, "0.01", false, {}, "largest change of any value, in parameter units", 0}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double tol = call.number("tolerance");
        if (tol < 0) throw Error("tolerance must not be negative");
        const double t0 = call.t0, t1 = sliceEnd(a, call);
        forSelected(a, call, [&](Channel& c) {
            std::vector<Knot> before, inside, after;
            for (const auto& k : c.knots) (k.time < t0 ? before : k.time > t1 ? after : inside).push_back(k);
            inside = simplifyKnots(inside, tol);
            c.knots = std::move(before);
            c.knots.insert(c.knots.end(), inside.begin(), inside.end());
            c.knots.insert(c.knots.end(), after.begin(), after.end());
        });
    };
    return op;
}

} // namespace chartoon::operators
