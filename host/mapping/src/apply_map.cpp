#include <chartoon/mapping/apply_map.hpp>
#include <chartoon/mapping/mapper.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

namespace chartoon::mapping {

namespace {

bool hasStep(const Channel& c, double t) {
    auto it = std::lower_bound(c.knots.begin(), c.knots.end(), t, [](const Knot& k, double x) { return k.time < x; });
    return it != c.knots.end() && it->time == t && std::next(it) != c.knots.end() && std::next(it)->time == t &&
           std::next(it)->value != it->value;
}

struct HandChannel {
    std::size_t parameter;
    const Channel* channel;
};

class Combiner {
public:
    Combiner(Mapper& mapper, const Profile& profile, const Animation* handMade, Diagnostics* warnings, const std::string& file)
        : mapper_(mapper), profile_(profile), values_(profile), mapped_(profile.size(), -1) {
        for (std::size_t i = 0; i < mapper.parameters().size(); ++i) mapped_[mapper.parameters()[i]] = static_cast<int>(i);
        std::vector<char> out(profile.size(), 0);
        for (auto p : mapper.parameters()) out[p] = 1;
        if (handMade) {
            std::vector<std::string> unknown;
            for (const auto& c : handMade->channels) {
                const auto i = profile.indexOf(c.parameter);
                if (!i) {
                    unknown.push_back(c.parameter);
                    continue;
                }
                if (c.knots.empty()) continue;
                hand_.push_back({*i, &c});
                out[*i] = 1;
            }
            if (!unknown.empty() && warnings) {
                std::string list;
                for (std::size_t i = 0; i < unknown.size() && i < 6; ++i) list += (i ? ", " : "") + unknown[i];
                if (unknown.size() > 6) list += ", …";
                warnings->warn(Error("the hand-made animation's channels " + list + " are not parameters of the face; ignored", file));
            }
        }
        for (std::size_t i = 0; i < profile.size(); ++i)
            if (out[i]) outputs_.push_back(i);
    }

    const std::vector<std::size_t>& outputs() const { return outputs_; }
    const std::vector<HandChannel>& hand() const { return hand_; }

    // Maps the mapper's inputs and plays the hand-made channels at t (before a step when
    // `before`) over them.
    const ParameterValues& at(double t, bool before) {
        mapper_.map(values_);
        for (const auto& h : hand_) {
            const Parameter& p = profile_[h.parameter];
            const double a = before ? h.channel->valueBefore(t, p.neutral) : h.channel->valueAt(t, p.neutral);
            const int m = mapped_[h.parameter];
            const double v = m >= 0 ? combineValues(mapper_.combineModes()[static_cast<std::size_t>(m)], values_.at(h.parameter), a, p.neutral) : a;
            values_.setAt(h.parameter, p.clamp(v));
        }
        return values_;
    }

private:
    Mapper& mapper_;
    const Profile& profile_;
    ParameterValues values_;
    std::vector<int> mapped_;
    std::vector<HandChannel> hand_;
    std::vector<std::size_t> outputs_;
};

void warnUncalibrated(const Mapper& mapper, const MapFile& map, std::size_t frames, Diagnostics* warnings) {
    if (!mapper.calibrated() && warnings)
        warnings->warn(Error("a rest of the map needs more than the source's " + std::to_string(frames) +
                                 (frames == 1 ? " frame" : " frames") + "; the mean of all of them stands in",
                             map.file));
}

ImportedData mapFrames(const MapFile& map, const ImportedData& source, const Profile& profile, const Animation* handMade,
                       Diagnostics* warnings) {
    const MovieScript& in = *source.frames;
    Mapper mapper(map, in.columns, profile, warnings);
    auto inputs = mapper.inputs();
    auto load = [&](std::size_t f) { std::copy(in.rows[f].begin(), in.rows[f].end(), inputs.begin()); };
    if (in.frames() == 1 && !mapper.calibrated()) {
        mapper.zeroUncalibratedRests();
        if (warnings)
            warnings->warn(Error("one frame (a still) cannot calibrate the map's rests: they are 0, the source's own zero", map.file));
    }
    // Only the frames the source really sent calibrate, as live, where a filled frame never
    // arrives: an importer marks those it filled in its gaps track.
    const std::vector<bool> made = filledFrames(source.labels, in.frames(), in.fps);
    std::size_t sent = 0;
    for (std::size_t f = 0; f < in.frames() && !mapper.calibrated(); ++f) {
        if (made[f]) continue;
        load(f);
        mapper.observe();
        ++sent;
    }
    warnUncalibrated(mapper, map, sent, warnings);

    Combiner combiner(mapper, profile, handMade, warnings, map.file);
    MovieScript out;
    out.fps = in.fps;
    for (auto p : combiner.outputs()) out.columns.push_back(profile[p].id);
    std::size_t frames = in.frames();
    if (handMade) {
        const double last = std::floor(handMade->duration() * in.fps + 1e-9);
        frames = std::max(frames, static_cast<std::size_t>(last) + 1);
    }
    out.rows.reserve(frames);
    for (std::size_t f = 0; f < frames; ++f) {
        if (in.frames() > 0) load(std::min(f, in.frames() - 1));
        const ParameterValues& v = combiner.at(static_cast<double>(f) / in.fps, false);
        auto& row = out.rows.emplace_back();
        row.reserve(combiner.outputs().size());
        for (auto p : combiner.outputs()) row.push_back(v.at(p));
    }
    ImportedData result;
    result.frames = std::move(out);
    result.labels = source.labels;
    return result;
}

ImportedData mapKnots(const MapFile& map, const ImportedData& source, const Profile& profile, const Animation* handMade,
                      Diagnostics* warnings) {
    const Animation& in = source.animation;
    std::vector<std::string> names;
    for (const auto& c : in.channels) names.push_back(c.parameter);
    Mapper mapper(map, names, profile, warnings);
    auto inputs = mapper.inputs();

    std::vector<double> times;
    for (const auto& c : in.channels)
        for (const auto& k : c.knots) times.push_back(k.time);
    if (handMade)
        for (const auto& c : handMade->channels)
            for (const auto& k : c.knots) times.push_back(k.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    if (times.empty()) times.push_back(0);

    auto load = [&](double t, bool before) {
        for (std::size_t i = 0; i < in.channels.size(); ++i)
            inputs[i] = before ? in.channels[i].valueBefore(t, 0) : in.channels[i].valueAt(t, 0);
    };
    for (std::size_t i = 0; i < times.size() && !mapper.calibrated(); ++i) {
        load(times[i], false);
        mapper.observe();
    }
    warnUncalibrated(mapper, map, times.size(), warnings);

    Combiner combiner(mapper, profile, handMade, warnings, map.file);
    Animation out;
    out.name = in.name;
    for (auto p : combiner.outputs()) out.channels.push_back(Channel{profile[p].id, {}});
    auto emit = [&](double t, const ParameterValues& v) {
        for (std::size_t c = 0; c < combiner.outputs().size(); ++c) out.channels[c].knots.push_back({t, v.at(combiner.outputs()[c])});
    };
    for (double t : times) {
        bool step = std::any_of(in.channels.begin(), in.channels.end(), [&](const Channel& c) { return hasStep(c, t); });
        for (const auto& h : combiner.hand()) step = step || hasStep(*h.channel, t);
        if (step) {
            load(t, true);
            emit(t, combiner.at(t, true));
        }
        load(t, false);
        emit(t, combiner.at(t, false));
    }
    // A knot at every source time is exact but mostly redundant (a mouth channel that does not
    // move while the eyes blink); only knots on a straight line go.
    for (auto& c : out.channels) {
        // A step in one channel is no step in the others: their "before" knot repeats the "after" one.
        std::vector<Knot> kept;
        for (const auto& k : c.knots)
            if (kept.empty() || !(kept.back() == k)) kept.push_back(k);
        c.knots = simplifyKnots(kept, 1e-12);
    }
    ImportedData result;
    result.animation = std::move(out);
    result.labels = source.labels;
    result.rate = source.rate;
    return result;
}

} // namespace

bool actionUnitIntensity(const std::string& c) {
    return c.size() >= 5 && c.starts_with("AU") && c.ends_with("_r") && std::isdigit(static_cast<unsigned char>(c[2]));
}

namespace {

// The largest action-unit intensity of a source, and whether it has any.
std::optional<double> largestIntensity(const ImportedData& source) {
    std::optional<double> most;
    auto seen = [&](double v) {
        if (std::isfinite(v)) most = std::max(most.value_or(v), v);
    };
    if (source.frames) {
        const auto& m = *source.frames;
        for (std::size_t c = 0; c < m.columns.size(); ++c)
            if (actionUnitIntensity(m.columns[c]))
                for (const auto& row : m.rows) seen(row[c]);
    } else {
        for (const auto& ch : source.animation.channels)
            if (actionUnitIntensity(ch.parameter))
                for (const auto& k : ch.knots) seen(k.value);
    }
    return most;
}

void scaleIntensities(ImportedData& source, double factor) {
    if (source.frames) {
        auto& m = *source.frames;
        for (std::size_t c = 0; c < m.columns.size(); ++c)
            if (actionUnitIntensity(m.columns[c]))
                for (auto& row : m.rows) row[c] *= factor;
    } else {
        for (auto& ch : source.animation.channels)
            if (actionUnitIntensity(ch.parameter))
                for (auto& k : ch.knots) k.value *= factor;
    }
}

} // namespace

ImportedData applyMap(const MapFile& map, const ImportedData& given, const Profile& profile, const Animation* handMade,
                      Diagnostics* warnings, double sourceAuScale) {
    // Some pipelines write OpenFace's intensities already scaled to 0–1: a map written for
    // 0–5 would then drive a fifth of the motion, with no sign of it.
    const auto most = largestIntensity(given);
    double factor = 1;
    const double expected = map.auScale > 0 ? map.auScale : 5;
    if (most && sourceAuScale > 0) {
        factor = expected / sourceAuScale;
    } else if (most && map.auScale > 0 && map.auScale < 5 && *most > map.auScale * 1.0001 && *most <= 5) {
        // A map for 0–1 given OpenFace's own 0–5.
        factor = map.auScale / 5;
        if (warnings)
            warnings->warn(Error("the source's action-unit intensities (AUnn_r) reach " + formatNumber(*most) + ", beyond the 0 to " + formatNumber(map.auScale) +
                                     " the map expects (au-scale): taken for OpenFace's 0 to 5 and multiplied by " + formatNumber(factor) +
                                     " (--au-scale says which the take is)",
                                 map.file));
    } else if (most && *most > 0 && *most <= 1 && expected > 1) {
        const std::string said = "the source's action-unit intensities (AUnn_r) never exceed 1, where OpenFace's run 0 to 5: they look scaled to 0–1";
        if (map.auScale > 0) {
            factor = expected;
            if (warnings)
                warnings->warn(Error(said + "; the map expects 0 to " + formatNumber(expected) + " (au-scale), so they are multiplied by " + formatNumber(expected) +
                                         " (--au-scale 1 or 5 says which the take is)",
                                     map.file));
        } else if (warnings) {
            warnings->warn(Error(said + ", and the map does not say which it expects (au-scale=\"5\" on its root): read as they are, they drive a fifth of "
                                        "the motion (--au-scale 1 says the take is 0–1)",
                                 map.file));
        }
    }
    if (factor == 1) return given.frames ? mapFrames(map, given, profile, handMade, warnings) : mapKnots(map, given, profile, handMade, warnings);
    ImportedData source = given;
    scaleIntensities(source, factor);
    return source.frames ? mapFrames(map, source, profile, handMade, warnings) : mapKnots(map, source, profile, handMade, warnings);
}

} // namespace chartoon::mapping
