#include <chartoon/core/lipsync.hpp>

#include <chartoon/core/express.hpp>
#include <chartoon/error.hpp>
#include <chartoon/phoneme_shapes.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon::core {

const std::vector<std::string>& visemeNames() {
    static const std::vector<std::string> names{"A", "B", "C", "D", "E", "F", "G", "H", "X"};
    return names;
}

VisemeSet loadVisemes(const std::filesystem::path& folder) {
    VisemeSet out;
    Diagnostics problems;
    for (const auto& n : visemeNames()) {
        const auto file = folder / (n + ".ctexpr");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec)) {
            problems.add(Error("no mouth shape " + n + " (" + n + ".ctexpr) in this folder of visemes", folder.string()));
            continue;
        }
        try {
            out.shapes.emplace(n, loadExpression(file));
        } catch (const Error& e) {
            problems.add(e);
        }
    }
    problems.throwIfAny();
    return out;
}

namespace {

struct Segment {
    double start, end;
    std::string shape;
};

} // namespace

Animation lipsync(const std::vector<Label>& mouth, const VisemeSet& visemes, const Profile& profile, const LipsyncOptions& o,
                  Diagnostics* warnings) {
    if (!(o.blend >= 0 && o.blend <= 1)) throw Error("a blend between mouth shapes is 0 to 1 s");
    if (!(o.intensity >= 0 && o.intensity <= 1)) throw Error("a lip-sync's intensity is from 0 to 1");
    for (const auto& n : visemeNames())
        if (!visemes.shapes.count(n)) throw Error("the visemes lack the shape " + n);

    // The shapes in time order, the gaps and the time before the first one at rest.
    std::vector<Label> cues = mouth;
    std::stable_sort(cues.begin(), cues.end(), [](const Label& a, const Label& b) { return a.start < b.start; });
    std::vector<Segment> segs;
    double at = 0;
    for (std::size_t i = 0; i < cues.size(); ++i) {
        const Label& c = cues[i];
        if (!std::isfinite(c.start) || !std::isfinite(c.end)) throw Error("a mouth shape at a time that is not a number");
        std::string shape = c.text;
        if (!visemes.shapes.count(shape)) {
            if (warnings) warnings->warn(Error("'" + c.text + "' at " + formatNumber(c.start) + " s is no mouth shape (A–H, X): the mouth rests there"));
            shape = "X";
        }
        // A point label lasts until the next one; a span past the next start ends there.
        double end = c.end > c.start ? c.end : (i + 1 < cues.size() ? cues[i + 1].start : c.start);
        if (i + 1 < cues.size()) end = std::min(end, cues[i + 1].start);
        const double start = std::max(c.start, at);
        if (end <= start) continue;
        if (start > at) segs.push_back({at, start, "X"});
        if (!segs.empty() && segs.back().shape == shape) segs.back().end = end;
        else segs.push_back({start, end, shape});
        at = end;
    }
    Animation out;
    if (segs.empty()) return out;
    // Speech ends at rest: a last shape that is not X goes back to it, as Rhubarb's files end.
    if (segs.back().shape != "X") segs.push_back({segs.back().end, segs.back().end + std::max(o.blend, 0.1), "X"});

    std::vector<std::string> prefixes = visemes.exactIds ? std::vector<std::string>{""} : fittingPrefixes(visemes.shapes.at("A"), profile);
    if (!o.prefix.empty()) {
        if (std::find(prefixes.begin(), prefixes.end(), o.prefix) == prefixes.end()) {
            std::string fit;
            for (const auto& p : prefixes) fit += (fit.empty() ? "" : ", ") + (p.empty() ? std::string("with no prefix") : "'" + p + "'");
            throw Error("the mouth shapes do not fit the face under the prefix '" + o.prefix + "'" +
                        (fit.empty() ? std::string(" (nor under any other)") : " (they fit " + fit + ")"));
        }
        prefixes = {o.prefix};
    }
    if (prefixes.empty())
        throw Error("the mouth shapes fit no part of the face (" + whyNoFit(visemes.shapes.at("A")) +
                    "): give its mouth those parameters, or say how the shapes drive its own with a map of viseme.A … viseme.X (chartoon lipsync --map, docs/lipsync.md)");

    // Every parameter any shape drives.
    std::vector<std::string> params;
    for (const auto& n : visemeNames())
        for (const auto& t : visemes.shapes.at(n).targets)
            if (std::find(params.begin(), params.end(), t.parameter) == params.end()) params.push_back(t.parameter);

    // Half of each boundary's blend: at most a quarter of either shape beside it.
    std::vector<double> half(segs.size(), 0);
    for (std::size_t i = 0; i + 1 < segs.size(); ++i)
        half[i] = std::min({o.blend / 2, (segs[i].end - segs[i].start) / 4, (segs[i + 1].end - segs[i + 1].start) / 4});

    for (const auto& prefix : prefixes)
        for (const auto& param : params) {
            const Parameter* par = profile.find(prefix + param);
            if (!par) {
                if (warnings) warnings->warn(Error("the face has no " + prefix + param + ": the mouth shapes move the rest of the mouth"));
                continue;
            }
            auto value = [&](const std::string& shape) {
                double target = par->neutral;
                for (const auto& t : visemes.shapes.at(shape).targets)
                    if (t.parameter == param) target = t.value;
                return par->clamp(par->neutral + o.intensity * (target - par->neutral));
            };
            Channel c{par->id, {}};
            c.knots.push_back({segs.front().start, value(segs.front().shape)});
            for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
                const double t = segs[i].end;
                c.knots.push_back({t - half[i], value(segs[i].shape)});
                c.knots.push_back({t + half[i], value(segs[i + 1].shape)});
            }
            c.knots.push_back({segs.back().end, value(segs.back().shape)});
            for (auto& k : c.knots) k.time = std::round(k.time * 1e9) / 1e9;
            c.knots.erase(std::unique(c.knots.begin(), c.knots.end()), c.knots.end());
            c.knots = simplifyKnots(c.knots, 1e-9);
            out.channels.push_back(std::move(c));
        }
    return out;
}

std::string shapeGroup(const std::string& shape) {
    if (shape == "A" || shape == "X") return "closed";
    if (shape == "C" || shape == "D") return "open";
    if (shape == "E" || shape == "F") return "rounded";
    if (shape == "G" || shape == "H") return "G/H";
    return shape;
}

double shapeAgreement(const std::vector<Label>& a, const std::vector<Label>& b, double duration, bool byGroup) {
    if (!(duration > 0)) return 0;
    // Every boundary of either track cuts [0, duration] into spans of one shape each.
    std::vector<double> cuts{0, duration};
    for (const auto* track : {&a, &b})
        for (const auto& l : *track)
            for (double t : {l.start, l.end})
                if (t > 0 && t < duration) cuts.push_back(t);
    std::sort(cuts.begin(), cuts.end());
    // Each track walked once, in time order, beside the cuts: long tracks stay fast.
    struct Walker {
        std::vector<Label> track;
        std::size_t next = 0;
        std::string at(double t) {
            while (next < track.size() && track[next].end <= t) ++next;
            for (std::size_t i = next; i < track.size() && track[i].start <= t; ++i)
                if (t < track[i].end) return track[i].text;
            return "X";
        }
    };
    auto sorted = [](std::vector<Label> t) {
        std::stable_sort(t.begin(), t.end(), [](const Label& x, const Label& y) { return x.start < y.start; });
        return t;
    };
    Walker wa{sorted(a)}, wb{sorted(b)};
    double same = 0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double mid = (cuts[i] + cuts[i + 1]) / 2;
        const std::string x = wa.at(mid), y = wb.at(mid);
        if (byGroup ? shapeGroup(x) == shapeGroup(y) : x == y) same += cuts[i + 1] - cuts[i];
    }
    return same / duration;
}

Animation mergeChannels(const Animation& base, const Animation& over, double from, double to) {
    Animation out = base;
    for (const auto& c : over.channels) {
        Channel* mine = out.find(c.parameter);
        if (!mine || mine->knots.empty()) {
            out.channel(c.parameter).knots = c.knots;
            continue;
        }
        // Its own up to `from`, the lip-sync's within, its own again from `to`: each side
        // joined by a straight line to the other's next knot.
        // Its own channel has knots, so the neutral valueAt falls back to is never used.
        std::vector<Knot> k;
        for (const auto& x : mine->knots)
            if (x.time < from) k.push_back(x);
        k.push_back({from, mine->valueAt(from, 0)});
        for (const auto& x : c.knots)
            if (x.time > from && x.time < to) k.push_back(x);
        k.push_back({to, mine->valueAt(to, 0)});
        for (const auto& x : mine->knots)
            if (x.time > to) k.push_back(x);
        mine->knots = simplifyKnots(k, 1e-9);
    }
    return out;
}

std::pair<double, double> speechSpan(const std::vector<Label>& mouth, double blend) {
    double from = 1e300, to = -1e300;
    for (const auto& l : mouth)
        if (l.text != "X") {
            from = std::min(from, l.start);
            to = std::max(to, l.end);
        }
    if (from > to) return {1, 0};
    return {std::max(0.0, from - blend), to + std::max(blend, 0.1)};
}

std::vector<std::string> lipsyncTrack(AnimationDocument& doc, const Profile& profile, const VisemeSet& visemes, std::size_t track,
                                      const LipsyncOptions& options, Diagnostics* warnings, const std::string& mergeKey) {
    if (track >= doc.labels().size()) throw Error("there is no label track to lip-sync from");
    const LabelTrack& t = doc.labels()[track];
    if (t.labels.empty()) throw Error("the label track '" + t.name + "' is empty");
    // Shapes as they are; phonemes as the shapes they show.
    std::vector<std::string> texts;
    for (const auto& l : t.labels) texts.push_back(l.text);
    const PhonemeSet set = guessPhonemeSet(texts);
    std::vector<Label> shapes;
    int unknown = 0;
    for (const auto& l : t.labels) {
        const auto s = shapeOfPhoneme(l.text, set);
        if (!s) ++unknown;
        shapes.push_back({l.start, l.end, s.value_or(l.text)});
    }
    if (unknown == static_cast<int>(t.labels.size()))
        throw Error("the label track '" + t.name + "' names no mouth shape or phoneme (a track of words? lip-sync from the track of shapes or phonemes)");
    const Animation motion = lipsync(shapes, visemes, profile, options, warnings);
    const auto [from, to] = speechSpan(shapes, options.blend);
    if (motion.channels.empty() || from > to) throw Error("the label track '" + t.name + "' is all rest: nothing to say");
    std::vector<std::string> changed;
    for (const auto& c : motion.channels) changed.push_back(c.parameter);
    if (mergeKey.empty()) doc.breakMerge();
    doc.replace(mergeChannels(doc.animation(), motion, from, to), "Lip-sync from '" + t.name + "'", mergeKey);
    return changed;
}

std::vector<Parameter> mouthParameters(const VisemeSet& visemes, const std::string& prefix) {
    // The shapes' targets, in the order the shapes first name them; a parameter some shape
    // sets below 0 goes from −1 (mouth.wide: rounded), one never below 0 from 0 (open, upper).
    std::vector<Parameter> out;
    for (const auto& n : visemeNames())
        for (const auto& t : visemes.shapes.at(n).targets) {
            auto same = std::find_if(out.begin(), out.end(), [&](const Parameter& p) { return p.id == prefix + t.parameter; });
            if (same == out.end()) {
                Parameter p;
                p.id = prefix + t.parameter;
                p.group = "mouth";
                p.min = 0;
                p.neutral = 0;
                p.max = 1;
                out.push_back(p);
                same = out.end() - 1;
            }
            if (t.value < 0) same->min = -1;
        }
    static const std::map<std::string, std::string> labels{{"mouth.open", "Mouth open"}, {"mouth.wide", "Mouth wide (rounded below 0)"}, {"mouth.upper", "Upper lip up"}};
    for (auto& p : out) {
        auto l = labels.find(p.id.substr(prefix.size()));
        p.label = l != labels.end() ? l->second : p.id;
    }
    return out;
}

} // namespace chartoon::core
