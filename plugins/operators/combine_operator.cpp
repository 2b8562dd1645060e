// combine: a channel made from others.
#include "slice_support.hpp"

#include <chartoon/error.hpp>

#include <algorithm>
#include <set>
#include <sstream>

namespace chartoon::operators {

using K = OperatorArgument::Kind;

namespace {

std::vector<std::string> list(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

} // namespace

OperatorType combineOperator() {
    OperatorType op;
    op.id = "combine";
    op.createsChannels = true;
    op.displayName = "Combine";
    op.description = "Makes the target channel, within the slice, the max, min, average or weighted sum of source channels.";
    op.arguments = {
        {"target", "Target", K::Text, "", true, {}, "the channel to write"},
        {"sources", "Sources", K::Text, "", true, {}, "channels to combine: a,b,c"},
        {"mode", "Mode", K::Choice, "average", false, {"max", "min", "average", "sum"}, ""},
        {"weights", "Weights", K::Text, "", false, {}, "for average and sum: 1,0.5,… (default all 1)"},
    };
    op.run = [](Animation& a, const OperatorCall& call) {
        const std::vector<std::string> sources = list(call.text("sources"));
        if (sources.empty()) throw Error("sources lists no channels");
        std::vector<double> weights(sources.size(), 1.0);
        if (!call.text("weights").empty()) {
            auto w = list(call.text("weights"));
            if (w.size() != sources.size()) throw Error("weights has " + std::to_string(w.size()) + " numbers for " + std::to_string(sources.size()) + " sources");
            for (std::size_t i = 0; i < w.size(); ++i) {
                auto v = parseNumber(w[i]);
                if (!v) throw Error("weight '" + w[i] + "' is not a number");
                weights[i] = *v;
            }
        }
        std::vector<Channel> src;
        for (const auto& s : sources) {
            const Channel* c = a.find(s);
            if (!c) throw Error("the animation has no channel '" + s + "'");
            src.push_back(*c);
        }
        const std::string target = call.text("target");
        const double t0 = call.t0, t1 = sliceEnd(a, call);
        std::set<double> times;
        for (const auto& c : src)
            for (const auto& k : c.knots)
                if (inSlice(k, t0, t1)) times.insert(k.time);
        for (double t : {t0, t1})
            if (t >= 0 && t <= a.duration()) times.insert(t);
        const std::string mode = call.text("mode");
        Channel& out = a.channel(target);
        splitSlice(out, t0, t1);
        std::erase_if(out.knots, [&](const Knot& k) { return inSlice(k, t0, t1); });
        for (double t : times) {
            double acc = mode == "max" ? -1e300 : mode == "min" ? 1e300 : 0, wsum = 0;
            for (std::size_t i = 0; i < src.size(); ++i) {
                const double v = src[i].valueAt(t, call.neutral(src[i].parameter));
                if (mode == "max") acc = std::max(acc, v);
                else if (mode == "min") acc = std::min(acc, v);
                else acc += weights[i] * v;
                wsum += weights[i];
            }
            if (mode == "average") acc = wsum != 0 ? acc / wsum : 0;
            out.insert({t, call.clamp(target, acc)});
        }
    };
    return op;
}

} // namespace chartoon::operators
