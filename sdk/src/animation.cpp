#include <chartoon/animation.hpp>
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/parameter.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace chartoon {

double Channel::valueAt(double t, double neutral) const {
    if (knots.empty()) return neutral;
    if (t < knots.front().time) return knots.front().value;
    if (t >= knots.back().time) return knots.back().value;
    // The first knot later than t; the segment ends there.
    auto hi = std::upper_bound(knots.begin(), knots.end(), t, [](double x, const Knot& k) { return x < k.time; });
    auto lo = hi - 1;
    const double span = hi->time - lo->time;
    if (span <= 0) return hi->value;
    return lo->value + (hi->value - lo->value) * (t - lo->time) / span;
}

double Channel::valueBefore(double t, double neutral) const {
    auto it = std::lower_bound(knots.begin(), knots.end(), t, [](const Knot& k, double x) { return k.time < x; });
    if (it != knots.end() && it->time == t) return it->value;
    return valueAt(t, neutral);
}

void Channel::insert(Knot k) {
    auto at = std::upper_bound(knots.begin(), knots.end(), k.time, [](double x, const Knot& kk) { return x < kk.time; });
    knots.insert(at, k);
}

void Channel::splitAt(double t) {
    for (const auto& k : knots)
        if (k.time == t) return;
    if (knots.empty()) return;
    insert({t, valueAt(t, 0)});
}

const Channel* Animation::find(const std::string& p) const {
    for (const auto& c : channels)
        if (c.parameter == p) return &c;
    return nullptr;
}

Channel* Animation::find(const std::string& p) {
    for (auto& c : channels)
        if (c.parameter == p) return &c;
    return nullptr;
}

Channel& Animation::channel(const std::string& p) {
    if (Channel* c = find(p)) return *c;
    channels.push_back({p, {}});
    return channels.back();
}

double Animation::duration() const {
    double d = 0;
    for (const auto& c : channels) d = std::max(d, c.endTime());
    return d;
}

void Animation::valuesAt(double t, ParameterValues& out) const {
    out.resetToNeutral();
    const Profile& prof = out.profile();
    for (const auto& c : channels) {
        if (c.knots.empty()) continue;
        if (auto i = prof.indexOf(c.parameter)) out.setAt(*i, c.valueAt(t, prof[*i].neutral));
    }
}

namespace {

void rdp(const std::vector<Knot>& k, std::size_t first, std::size_t last, double tol, std::vector<char>& keep) {
    if (last <= first + 1) return;
    double worst = -1;
    std::size_t at = first;
    const Knot& a = k[first];
    const Knot& b = k[last];
    for (std::size_t i = first + 1; i < last; ++i) {
        double span = b.time - a.time;
        double line = span > 0 ? a.value + (b.value - a.value) * (k[i].time - a.time) / span : a.value;
        double d = std::abs(k[i].value - line);
        // A step (two knots at one time) is kept whatever its size.
        if (k[i].time == k[i - 1].time || (i + 1 <= last && k[i].time == k[i + 1].time)) d = std::numeric_limits<double>::infinity();
        if (d > worst) {
            worst = d;
            at = i;
        }
    }
    if (worst > tol) {
        keep[at] = 1;
        rdp(k, first, at, tol, keep);
        rdp(k, at, last, tol, keep);
    }
}

} // namespace

std::vector<Knot> simplifyKnots(const std::vector<Knot>& knots, double tolerance) {
    if (knots.size() <= 2) return knots;
    std::vector<char> keep(knots.size(), 0);
    keep.front() = keep.back() = 1;
    rdp(knots, 0, knots.size() - 1, tolerance, keep);
    std::vector<Knot> out;
    for (std::size_t i = 0; i < knots.size(); ++i)
        if (keep[i]) out.push_back(knots[i]);
    return out;
}

} // namespace chartoon
