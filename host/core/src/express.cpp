#include <chartoon/core/express.hpp>

#include <chartoon/error.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace chartoon::core {

namespace {

// One expression placed on one part of the face, its variation drawn.
struct Instance {
    ExpressionBlend blend;
    double start, weight, intensity;
    ExpressionEnvelope envelope;
    std::size_t order; // start order, for overwrites
    std::map<std::size_t, double> targets; // parameter index → value (add, overwrite) or factor (multiply)
    double at(double t, bool justBefore = false) const { return envelope.at(t - start, justBefore) * intensity * weight; }
    double end() const { return start + envelope.length(); }
};

// Uniform in [−1, 1] from the 53 high bits, so that a seed gives the same draws everywhere
// (std's distributions are not specified bit for bit).
struct Draws {
    std::mt19937_64 engine;
    double next() { return static_cast<double>(engine() >> 11) * 0x1p-53 * 2 - 1; }
};

} // namespace

std::string whyNoFit(const Expression& x) {
    std::string ids;
    for (const auto& t : x.targets) ids += (ids.empty() ? "" : ", ") + t.parameter;
    return "the face has none of " + ids + " under any prefix";
}

std::vector<std::string> missingTargets(const Expression& x, const Profile& profile, const std::string& prefix) {
    std::vector<std::string> out;
    for (const auto& t : x.targets)
        if (!profile.find(prefix + t.parameter)) out.push_back(t.parameter);
    return out;
}

namespace {

double valueAt(const std::vector<const Instance*>& on, std::size_t parameter, double neutral, double t, bool justBefore = false) {
    double v = neutral;
    for (const Instance* i : on)
        if (i->blend == ExpressionBlend::Add) v += i->at(t, justBefore) * (i->targets.at(parameter) - neutral);
    for (const Instance* i : on)
        if (i->blend == ExpressionBlend::Multiply) v = neutral + (v - neutral) * (1 + i->at(t, justBefore) * (i->targets.at(parameter) - 1));
    for (const Instance* i : on)
        if (i->blend == ExpressionBlend::Overwrite) v += i->at(t, justBefore) * (i->targets.at(parameter) - v);
    return v;
}

} // namespace

std::vector<std::string> fittingPrefixes(const Expression& x, const Profile& profile) {
    std::vector<std::string> out;
    for (const auto& p : profile.parameters())
        for (const auto& t : x.targets) {
            const std::string& id = t.parameter;
            if (p.id.size() < id.size() || p.id.compare(p.id.size() - id.size(), id.size(), id) != 0) continue;
            const std::string prefix = p.id.substr(0, p.id.size() - id.size());
            // A prefix is whole words: "left." fits "eye.open", "xeye.open" is another parameter.
            if (!prefix.empty() && prefix.back() != '.') continue;
            if (std::find(out.begin(), out.end(), prefix) == out.end()) out.push_back(prefix);
        }
    return out;
}

Animation express(const std::vector<ExpressionUse>& uses, const Profile& profile, const ExpressOptions& options, Diagnostics* warnings) {
    auto warn = [&](const std::string& where, const std::string& what) {
        if (warnings) warnings->warn(Error(where.empty() ? what : where + ": " + what));
    };
    std::vector<Instance> instances;
    for (std::size_t u = 0; u < uses.size(); ++u) {
        const ExpressionUse& use = uses[u];
        const Expression& x = *use.expression;
        std::vector<std::string> prefixes = fittingPrefixes(x, profile);
        if (!use.prefix.empty()) {
            if (std::find(prefixes.begin(), prefixes.end(), use.prefix) == prefixes.end()) {
                std::string under;
                for (const auto& p : prefixes) under += (under.empty() ? "" : ", ") + (p.empty() ? std::string("as it is") : "'" + p + "'");
                warn(use.where, "'" + x.name + "' does not fit the face under the prefix '" + use.prefix + "'" +
                                    (under.empty() ? std::string(" (nor under any other)") : " (it fits " + under + ")") + "; left out");
                continue;
            }
            prefixes = {use.prefix};
        }
        if (prefixes.empty()) {
            warn(use.where, "'" + x.name + "' fits no part of the face (" + whyNoFit(x) + "); left out");
            continue;
        }
        for (std::size_t k = 0; k < prefixes.size(); ++k) {
            const std::vector<std::string> missing = missingTargets(x, profile, prefixes[k]);
            if (!missing.empty()) {
                std::string ids;
                for (const auto& m : missing) ids += (ids.empty() ? "" : ", ") + prefixes[k] + m;
                warn(use.where, "'" + x.name + "'" + (prefixes[k].empty() ? std::string() : " under '" + prefixes[k] + "'") +
                                    ": the face has no " + ids + "; the rest of it applied");
            }
            // One draw per use: both eyes of one blink blink together.
            Draws d{std::mt19937_64(options.varySeed.value_or(0) * 0x9E3779B97F4A7C15ull + u * 1000003)};
            auto vary = [&](double fraction) { return options.varySeed ? 1 + fraction * d.next() : 1.0; };
            Instance in;
            in.blend = x.blend;
            in.start = use.start;
            in.weight = x.weight;
            in.order = instances.size();
            in.intensity = std::clamp(use.intensity * vary(x.vary.intensity), 0.0, 1.0);
            in.envelope = x.envelope;
            if (use.hold >= 0) in.envelope.apex = use.hold;
            in.envelope.onset *= vary(x.vary.timing);
            const double apexScale = vary(x.vary.timing);
            if (use.hold < 0) in.envelope.apex *= apexScale; // a hold asked for is kept
            in.envelope.offset *= vary(x.vary.timing);
            for (const auto& t : x.targets) {
                const auto found = profile.indexOf(prefixes[k] + t.parameter);
                if (!found) continue;
                const std::size_t p = *found;
                const double neutral = profile[p].neutral, scale = vary(x.vary.value);
                in.targets[p] = x.blend == ExpressionBlend::Multiply ? 1 + (t.value - 1) * scale : neutral + (t.value - neutral) * scale;
            }
            instances.push_back(std::move(in));
        }
    }

    Animation out;
    out.name = options.name;
    for (std::size_t p = 0; p < profile.size(); ++p) {
        std::vector<const Instance*> on;
        for (const auto& i : instances)
            if (i.targets.count(p)) on.push_back(&i);
        if (on.empty()) continue;
        const Parameter& par = profile[p];
        // The curve is linear between the envelopes' corners; where an overlap multiplies or
        // pulls, it is sampled finely between them.
        std::vector<double> times;
        for (const Instance* i : on)
            for (double t : {i->start, i->start + i->envelope.onset, i->start + i->envelope.onset + i->envelope.apex, i->end()}) times.push_back(t);
        for (const Instance* i : on) {
            if (i->blend == ExpressionBlend::Add) continue;
            for (const Instance* j : on) {
                if (j == i || j->end() <= i->start || j->start >= i->end()) continue;
                const double a = std::max(i->start, j->start), b = std::min(i->end(), j->end());
                // At most a million samples an overlap, however long the expressions hold.
                const double step = std::max(1 / options.sampleRate, (b - a) / 1e6);
                for (double t = a; t < b; t += step) times.push_back(t);
            }
        }
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
        std::vector<Knot> raw;
        for (double t : times) {
            const double below = valueAt(on, p, par.neutral, t, true), above = valueAt(on, p, par.neutral, t);
            raw.push_back({t, below});
            if (above != below) raw.push_back({t, above}); // a phase of no time: a jump
        }
        // Clamped to the range, with a knot where a segment crosses an end of it.
        Channel c{par.id, {}};
        for (std::size_t i = 0; i < raw.size(); ++i) {
            if (i > 0 && raw[i].time > raw[i - 1].time) {
                const Knot a = raw[i - 1], b = raw[i];
                std::vector<Knot> crossings;
                for (double bound : {par.min, par.max})
                    if ((a.value - bound) * (b.value - bound) < 0)
                        crossings.push_back({a.time + (bound - a.value) / (b.value - a.value) * (b.time - a.time), bound});
                std::sort(crossings.begin(), crossings.end(), [](const Knot& x, const Knot& y) { return x.time < y.time; });
                c.knots.insert(c.knots.end(), crossings.begin(), crossings.end());
            }
            c.knots.push_back({raw[i].time, par.clamp(raw[i].value)});
        }
        // Float noise off: an envelope's corner computed as (start + onset) − start is onset
        // give or take a bit, which would write 8.9e-16 for a shut eye.
        for (auto& k : c.knots) {
            k.time = std::round(k.time * 1e9) / 1e9;
            k.value = par.clamp(std::round(k.value * 1e12) / 1e12);
        }
        // A sample that landed on a corner is the same knot twice: once.
        c.knots.erase(std::unique(c.knots.begin(), c.knots.end()), c.knots.end());
        c.knots = simplifyKnots(c.knots, 1e-9);
        out.channels.push_back(std::move(c));
    }
    return out;
}

std::vector<std::string> insertExpression(AnimationDocument& doc, const Profile& profile, const Expression& x, double at, double intensity,
                                          const std::string& prefix) {
    if (!(at >= 0) || !(intensity >= 0 && intensity <= 1)) throw Error("an expression goes at 0 s or later, at an intensity from 0 to 1");
    Diagnostics warnings;
    const Animation made = express({{&x, at, intensity, -1, prefix, ""}}, profile, {}, &warnings);
    if (made.channels.empty())
        throw Error(warnings.warnings().empty() ? "'" + x.name + "' changes nothing" : std::string(warnings.warnings().front().what()));
    Animation next = doc.animation();
    std::vector<std::string> changed;
    for (const auto& m : made.channels) {
        const Parameter& par = *profile.find(m.parameter);
        Channel* c = next.find(m.parameter);
        if (!c || c->knots.empty()) {
            next.channel(m.parameter).knots = m.knots;
        } else {
            // Both curves are linear between their knots: their sum is exact at the union of the
            // knot times (a step in either stays a step).
            std::vector<double> times;
            for (const auto& k : c->knots) times.push_back(k.time);
            for (const auto& k : m.knots) times.push_back(k.time);
            std::sort(times.begin(), times.end());
            times.erase(std::unique(times.begin(), times.end()), times.end());
            std::vector<Knot> sum;
            for (double t : times) {
                const double a = par.clamp(c->valueBefore(t, par.neutral) + m.valueBefore(t, par.neutral) - par.neutral);
                const double b = par.clamp(c->valueAt(t, par.neutral) + m.valueAt(t, par.neutral) - par.neutral);
                sum.push_back({t, a});
                if (b != a) sum.push_back({t, b});
            }
            c->knots = simplifyKnots(sum, 1e-9);
        }
        changed.push_back(m.parameter);
    }
    doc.breakMerge();
    doc.replace(std::move(next), "Insert expression '" + x.name + "' at " + formatNumber(at) + " s");
    return changed;
}

Animation expressTimeline(const ExpressionTimeline& timeline, const std::string& timelineFile, const Profile& profile,
                          const ExpressOptions& options, Diagnostics* warnings) {
    std::map<std::filesystem::path, std::unique_ptr<Expression>> read;
    std::vector<ExpressionUse> uses;
    Diagnostics problems; // every entry that cannot be read, at once
    for (const auto& e : timeline.entries) {
        auto& slot = read[e.file];
        const std::string where = timelineFile + ":" + std::to_string(e.line);
        if (!slot) {
            try {
                slot = std::make_unique<Expression>(loadExpression(e.file, warnings));
            } catch (const Error& err) {
                problems.add(Error(std::string("the expression of this entry cannot be read: ") + err.what(), timelineFile, e.line));
                read.erase(e.file);
                continue;
            }
        }
        uses.push_back({slot.get(), e.start, e.intensity, e.hold, e.prefix, where});
    }
    problems.throwIfAny();
    ExpressOptions o = options;
    if (o.name.empty()) o.name = timeline.name;
    return express(uses, profile, o, warnings);
}

} // namespace chartoon::core
