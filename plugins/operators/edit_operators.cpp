// cut, copy, paste and shift.
#include "slice_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/parameter.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

namespace chartoon::operators {
namespace {

using K = OperatorArgument::Kind;

// The slice of every selected channel, moved to start at 0.
Animation sliceOf(Animation& a, const OperatorCall& call, double t0, double t1) {
    Animation clip;
    clip.name = a.name.empty() ? "clip" : a.name + " clip";
    forSelected(a, call, [&](Channel& c) {
        splitSlice(c, t0, t1);
        Channel out{c.parameter, {}};
        for (const auto& k : c.knots)
            if (inSlice(k, t0, t1)) out.knots.push_back({k.time - t0, k.value});
        if (out.knots.empty()) out.knots.push_back({0, c.valueAt(t0, 0)});
        clip.channels.push_back(std::move(out));
    });
    return clip;
}

// Where the channel is just before t: at a step, the first of the knots there.
double valueBefore(const Channel& c, double t) {
    for (const auto& k : c.knots)
        if (k.time == t) return k.value;
    return c.valueAt(t, 0);
}

// The clip's channel laid exactly over [at, at + len] (held at its ends to fill the slice),
// the original exactly outside it — unchanged before `at`, and after the slice either as it
// was (overwrite) or moved later by `len` (insert) — with a step at each end where the two
// differ. An empty original is the parameter's neutral when the profile says what it is.
std::vector<Knot> pastedKnots(const Channel& original, const Channel& clip, double at, double len, bool insert,
                              std::optional<double> neutral) {
    Channel orig = original;
    if (orig.knots.empty() && neutral) orig.knots.push_back({at, *neutral});
    std::vector<Knot> inside;
    if (clip.knots.front().time > 0) inside.push_back({0, clip.knots.front().value});
    inside.insert(inside.end(), clip.knots.begin(), clip.knots.end());
    if (inside.back().time < len) inside.push_back({len, inside.back().value});

    std::vector<Knot> out;
    for (const auto& k : orig.knots)
        if (k.time < at) out.push_back(k);
    const bool hasOriginal = !orig.knots.empty();
    if (hasOriginal && valueBefore(orig, at) != inside.front().value) out.push_back({at, valueBefore(orig, at)});
    for (const auto& k : inside) out.push_back({at + k.time, k.value});
    if (hasOriginal) {
        const double resume = insert ? orig.valueAt(at, 0) : orig.valueAt(at + len, 0);
        if (resume != inside.back().value) out.push_back({at + len, resume});
        for (const auto& k : orig.knots) {
            if (insert && k.time > at) out.push_back({k.time + len, k.value});
            if (!insert && k.time > at + len) out.push_back(k);
        }
    }
    return out;
}

} // namespace

OperatorType cutOperator() {
    OperatorType op;
    op.id = "cut";
    op.displayName = "Cut";
    op.description = "Removes the slice from the selected channels; later knots move back by its length. The slice goes to the clip.";
    op.run = [](Animation& a, const OperatorCall& call) {
        const double t0 = call.t0, t1 = sliceEnd(a, call), len = t1 - t0;
        Animation clip = sliceOf(a, call, t0, t1);
        forSelected(a, call, [&](Channel& c) {
            // What was at t0 stays up to t0; what was at t1 follows from t0 on: a step.
            const double before = c.valueAt(t0, 0), after = c.valueAt(t1, 0);
            const bool spans = c.startTime() < t0 || c.endTime() > t1;
            std::vector<Knot> out;
            for (const auto& k : c.knots) {
                if (k.time < t0) out.push_back(k);
                else if (k.time > t1) out.push_back({k.time - len, k.value});
            }
            if (spans) {
                auto at = std::find_if(out.begin(), out.end(), [&](const Knot& k) { return k.time >= t0; });
                at = out.insert(at, Knot{t0, after});
                if (c.startTime() < t0 && before != after) out.insert(at, Knot{t0, before});
            }
            c.knots = std::move(out);
        });
        if (call.clip) *call.clip = std::move(clip);
    };
    return op;
}

OperatorType copyOperator() {
    OperatorType op;
    op.id = "copy";
    op.displayName = "Copy";
    op.description = "Puts the slice of the selected channels into the clip, starting at 0; the animation is unchanged.";
    op.run = [](Animation& a, const OperatorCall& call) {
        Animation scratch = a;
        Animation clip = sliceOf(scratch, call, call.t0, sliceEnd(a, call));
        if (call.clip) *call.clip = std::move(clip);
    };
    return op;
}

OperatorType pasteOperator() {
    OperatorType op;
    op.id = "paste";
    op.createsChannels = true;
    op.displayName = "Paste";
    op.description = "Pastes a clip (another animation) at the slice's start, over what is there or pushing it later.";
    op.arguments = {
        {"from", "Clip", K::File, "", true, {}, "the .ctanim to paste", 0, 0, "animation"},
        {"mode", "Mode", K::Choice, "overwrite", false, {"overwrite", "insert"}, "overwrite what is there, or insert and push later knots back"},
        {"mirror", "Mirror", K::Boolean, "false", false, {}, "paste left channels onto right ones and back (brow.left.y → brow.right.y)"},
        {"map", "Channel map", K::Text, "", false, {}, "paste channels onto others: src=dst,src2=dst2"},
    };
    op.run = [](Animation& a, const OperatorCall& call) {
        if (!call.source) throw Error("nothing to paste: give the clip with from=FILE");
        const Animation& clip = *call.source;
        const double at = call.t0, len = clip.duration();
        const bool insert = call.text("mode") == "insert";
        std::map<std::string, std::string> map;
        std::istringstream pairs(call.text("map"));
        for (std::string pair; std::getline(pairs, pair, ',');) {
            auto eq = pair.find('=');
            if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) throw Error("map takes src=dst pairs, not '" + pair + "'");
            map[pair.substr(0, eq)] = pair.substr(eq + 1);
        }
        for (const auto& src : clip.channels) {
            std::string target = map.count(src.parameter) ? map[src.parameter]
                                 : call.flag("mirror")     ? mirrorParameterId(src.parameter)
                                                           : src.parameter;
            if (!call.selected(target) || src.knots.empty()) continue;
            Channel& c = a.channel(target);
            std::optional<double> neutral;
            if (const Parameter* par = call.profile ? call.profile->find(target) : nullptr) neutral = par->neutral;
            c.knots = pastedKnots(c, src, at, len, insert, neutral);
        }
    };
    return op;
}

OperatorType shiftOperator() {
    OperatorType op;
    op.id = "shift";
    op.displayName = "Shift in time";
    op.description = "Moves the slice's knots earlier or later; what they land on is replaced.";
    op.arguments = {{"by", "By (s)", K::Number, "", true, {}, "seconds, negative moves earlier", -limits::duration, limits::duration}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double by = call.number("by"), t0 = call.t0, t1 = sliceEnd(a, call);
        if (t0 + by < 0) throw Error("shifting by " + formatNumber(by) + " s would move knots before 0");
        forSelected(a, call, [&](Channel& c) {
            std::vector<Knot> moved, kept;
            for (const auto& k : c.knots) (inSlice(k, t0, t1) ? moved : kept).push_back(k);
            std::erase_if(kept, [&](const Knot& k) { return k.time >= t0 + by && k.time <= t1 + by; });
            for (auto& k : moved) k.time += by;
            c.knots = std::move(kept);
            c.knots.insert(c.knots.end(), moved.begin(), moved.end());
            sortKnots(c);
        });
    };
    return op;
}

} // namespace chartoon::operators
