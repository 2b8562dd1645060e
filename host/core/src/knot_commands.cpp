// Knots: add, place, move, delete, and the rubber band's box (docs/animation-editor.md, "Knots").
#include <chartoon/core/score_commands.hpp>
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace chartoon::core {

namespace {

const Parameter* parameterOf(const Profile* profile, const std::string& id) { return profile ? profile->find(id) : nullptr; }

double clampValue(const Profile* profile, const std::string& id, double v) {
    const Parameter* p = parameterOf(profile, id);
    return p ? p->clamp(v) : v;
}

void checkFinite(const Knot& k) {
    if (!std::isfinite(k.time) || !std::isfinite(k.value)) throw Error("a knot's time and value must be numbers");
    if (k.time > limits::duration)
        throw Error("a knot at " + formatNumber(k.time) + " s is beyond the longest animation CharToon plays (" + formatNumber(limits::duration) + " s)");
}

std::string knotCount(std::size_t n) { return n == 1 ? "a knot" : std::to_string(n) + " knots"; }

// The selected knots of each channel, by index.
std::map<std::string, std::set<std::size_t>> byChannel(const Animation& a, const std::vector<KnotRef>& knots) {
    std::map<std::string, std::set<std::size_t>> out;
    for (const auto& r : knots) {
        const Channel* c = a.find(r.parameter);
        if (!c) throw Error("the animation has no channel '" + r.parameter + "'");
        if (r.index >= c->knots.size())
            throw Error("channel '" + r.parameter + "' has no knot " + std::to_string(r.index + 1) + " (it has " + std::to_string(c->knots.size()) + ")");
        out[r.parameter].insert(r.index);
    }
    return out;
}

// The times an unselected neighbour leaves a selected knot: [previous, next].
std::pair<double, double> gapOf(const Channel& c, const std::set<std::size_t>& selected, std::size_t i) {
    double lo = 0, hi = limits::duration;
    for (std::size_t k = i; k-- > 0;)
        if (!selected.count(k)) {
            lo = c.knots[k].time;
            break;
        }
    for (std::size_t k = i + 1; k < c.knots.size(); ++k)
        if (!selected.count(k)) {
            hi = c.knots[k].time;
            break;
        }
    return {lo, hi};
}

} // namespace

double snapTime(double t, double fps) {
    if (fps > 0) t = std::round(t * fps) / fps;
    return std::max(0.0, t);
}

double snapValue(const Parameter* p, double v) { return p ? p->quantize(v) : v; }

double roundToPixel(double v, double perPixel) {
    if (!(perPixel > 0) || !std::isfinite(v)) return v;
    const int digits = static_cast<int>(std::floor(std::log10(perPixel)));
    // Dividing by a whole power of ten gives the double nearest the decimal; multiplying by a
    // fraction (0.01) would not.
    if (digits < 0) {
        const double scale = std::pow(10.0, -std::max(digits, -12));
        return std::round(v * scale) / scale;
    }
    const double unit = std::pow(10.0, digits);
    return std::round(v / unit) * unit;
}

KnotRef addKnot(AnimationDocument& doc, const Profile* profile, const std::string& parameter, Knot k, const std::string& mergeKey) {
    if (parameter.empty()) throw Error("a knot needs a channel");
    checkFinite(k);
    if (k.time < 0) throw Error("a knot at " + formatNumber(k.time) + " s is before 0");
    k.value = clampValue(profile, parameter, k.value);
    const Channel* old = doc.animation().find(parameter);
    Channel c = old ? *old : Channel{parameter, {}};
    c.insert(k);
    const auto at = static_cast<std::size_t>(
        std::upper_bound(c.knots.begin(), c.knots.end(), k.time, [](double x, const Knot& kk) { return x < kk.time; }) - c.knots.begin() - 1);
    std::vector<Channel> changed;
    changed.push_back(std::move(c));
    doc.replaceChannels(std::move(changed), "Add a knot to " + parameter + " at " + formatNumber(k.time) + " s", mergeKey);
    return {parameter, at};
}

std::vector<KnotRef> setKnots(AnimationDocument& doc, const Profile* profile, const std::vector<std::pair<KnotRef, Knot>>& placed,
                              const std::string& description, const std::string& mergeKey) {
    std::vector<KnotRef> refs;
    for (const auto& [r, k] : placed) {
        checkFinite(k);
        refs.push_back(r);
    }
    const auto selected = byChannel(doc.animation(), refs);
    std::size_t distinct = 0;
    for (const auto& [parameter, chosen] : selected) distinct += chosen.size();
    if (distinct != placed.size()) throw Error("a knot is placed twice");
    std::vector<Channel> changed;
    // Each channel's knots, with where they came from, placed and then kept in time order.
    struct Entry {
        Knot knot;
        std::size_t from;
    };
    std::map<std::string, std::vector<std::size_t>> newIndex;
    for (const auto& [parameter, chosen] : selected) {
        Channel c = *doc.animation().find(parameter);
        std::vector<Entry> entries;
        for (std::size_t i = 0; i < c.knots.size(); ++i) entries.push_back({c.knots[i], i});
        for (const auto& [r, k] : placed) {
            if (r.parameter != parameter) continue;
            const auto [lo, hi] = gapOf(c, chosen, r.index);
            entries[r.index].knot = {std::clamp(k.time, lo, hi), clampValue(profile, parameter, k.value)};
        }
        std::stable_sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) { return x.knot.time < y.knot.time; });
        std::vector<std::size_t> where(c.knots.size());
        for (std::size_t i = 0; i < entries.size(); ++i) {
            c.knots[i] = entries[i].knot;
            where[entries[i].from] = i;
        }
        newIndex[parameter] = std::move(where);
        changed.push_back(std::move(c));
    }
    doc.replaceChannels(std::move(changed), description, mergeKey);
    std::vector<KnotRef> out;
    for (const auto& r : refs) out.push_back({r.parameter, newIndex[r.parameter][r.index]});
    return out;
}

std::vector<KnotRef> moveKnots(AnimationDocument& doc, const Profile* profile, const std::vector<KnotRef>& knots, double dt,
                               double dv, const std::string& mergeKey) {
    if (!std::isfinite(dt) || !std::isfinite(dv)) throw Error("a move must be by numbers");
    const auto selected = byChannel(doc.animation(), knots);
    // One dt for all, so that the selection keeps its shape: the tightest gap bounds it.
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (const auto& [parameter, chosen] : selected) {
        const Channel& c = *doc.animation().find(parameter);
        for (auto i : chosen) {
            const auto [gl, gh] = gapOf(c, chosen, i);
            lo = std::max(lo, gl - c.knots[i].time);
            hi = std::min(hi, gh - c.knots[i].time);
        }
    }
    dt = std::clamp(dt, std::min(lo, 0.0), std::max(hi, 0.0));
    std::vector<std::pair<KnotRef, Knot>> placed;
    for (const auto& [parameter, chosen] : selected) {
        const Channel& c = *doc.animation().find(parameter);
        for (auto i : chosen) placed.push_back({{parameter, i}, {c.knots[i].time + dt, c.knots[i].value + dv}});
    }
    const auto moved = setKnots(doc, profile, placed, "Move " + knotCount(placed.size()), mergeKey);
    // In the order given.
    std::map<KnotRef, KnotRef> to;
    for (std::size_t i = 0; i < placed.size(); ++i) to[placed[i].first] = moved[i];
    std::vector<KnotRef> out;
    for (const auto& r : knots) out.push_back(to[r]);
    return out;
}

void deleteKnots(AnimationDocument& doc, const std::vector<KnotRef>& knots) {
    if (knots.empty()) return;
    const auto selected = byChannel(doc.animation(), knots);
    std::vector<Channel> changed;
    std::size_t n = 0;
    for (const auto& [parameter, chosen] : selected) {
        Channel c = *doc.animation().find(parameter);
        for (auto it = chosen.rbegin(); it != chosen.rend(); ++it, ++n) c.knots.erase(c.knots.begin() + static_cast<std::ptrdiff_t>(*it));
        changed.push_back(std::move(c));
    }
    doc.breakMerge();
    doc.replaceChannels(std::move(changed), "Delete " + knotCount(n));
}

std::vector<KnotRef> knotsIn(const Animation& a, const std::string& parameter, double t0, double t1, double v0, double v1) {
    std::vector<KnotRef> out;
    const Channel* c = a.find(parameter);
    if (!c) return out;
    if (t0 > t1) std::swap(t0, t1);
    if (v0 > v1) std::swap(v0, v1);
    for (std::size_t i = 0; i < c->knots.size(); ++i) {
        const Knot& k = c->knots[i];
        if (k.time >= t0 && k.time <= t1 && k.value >= v0 && k.value <= v1) out.push_back({parameter, i});
    }
    return out;
}

} // namespace chartoon::core
