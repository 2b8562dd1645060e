// value-scale, flip-value and exaggerate.
#include "slice_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/parameter.hpp>

#include <algorithm>

namespace chartoon::operators {

using K = OperatorArgument::Kind;

namespace {

void mapValues(Animation& a, const OperatorCall& call, const std::function<double(const std::string&, double)>& fn) {
    const double t0 = call.t0, t1 = sliceEnd(a, call);
    forSelected(a, call, [&](Channel& c) {
        splitSlice(c, t0, t1);
        for (auto& k : c.knots)
            if (inSlice(k, t0, t1)) k.value = fn(c.parameter, k.value);
    });
}

} // namespace

OperatorType valueScaleOperator() {
    OperatorType op;
    op.id = "value-scale";
    op.displayName = "Value scale";
    op.description = "Scales the slice's values about the parameter's neutral.";
    op.arguments = {{"factor", "Factor", K::Number, "", true, {}, "0.5 halves every deviation from the neutral", -1e6, 1e6}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double f = call.number("factor");
        mapValues(a, call, [&](const std::string& p, double v) { return call.neutral(p) + f * (v - call.neutral(p)); });
    };
    return op;
}

OperatorType flipValueOperator() {
    OperatorType op;
    op.id = "flip-value";
    op.displayName = "Flip in value";
    op.description = "Mirrors the slice's values about the neutral (a raised brow lowers), within the range.";
    op.run = [](Animation& a, const OperatorCall& call) {
        mapValues(a, call, [&](const std::string& p, double v) { return call.clamp(p, 2 * call.neutral(p) - v); });
    };
    return op;
}

OperatorType exaggerateOperator() {
    OperatorType op;
    op.id = "exaggerate";
    op.displayName = "Exaggerate";
    op.description = "Scales how far the slice goes from the neutral, each side in proportion to its own range, clamped to the range.";
    op.arguments = {{"factor", "Factor", K::Number, "1.5", false, {}, "1.5 goes half as far again", -1e6, 1e6}};
    op.run = [](Animation& a, const OperatorCall& call) {
        const double f = call.number("factor");
        mapValues(a, call, [&](const std::string& p, double v) {
            const Parameter* par = call.profile ? call.profile->find(p) : nullptr;
            if (!par) return call.neutral(p) + f * (v - call.neutral(p));
            return par->fromNormalized(std::clamp(f * par->normalized(v), -1.0, 1.0));
        });
    };
    return op;
}

} // namespace chartoon::operators
