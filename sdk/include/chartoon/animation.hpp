// Animations: one channel per parameter id, each a sorted list of knots (time in seconds,
// value) joined by straight lines; before the first and after the last knot a channel holds
// its end value, and a channel without knots is the neutral (docs/architecture.md, "Animations and movie scripts").
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/xml.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon {

class Profile;
class ParameterValues;

struct CHARTOON_API Knot {
    double time = 0;
    double value = 0;
    friend bool operator==(const Knot&, const Knot&) = default;
};

struct CHARTOON_API Channel {
    std::string parameter;
    std::vector<Knot> knots; // non-decreasing in time; two knots at one time make a step

    // Linear between knots, held at the ends; `neutral` when there are no knots. At a time
    // with two knots (a step) the later one counts.
    double valueAt(double t, double neutral) const;
    // Just before t: at a step, the earlier knot; elsewhere valueAt.
    double valueBefore(double t, double neutral) const;
    // Inserts keeping the order (after any knot at the same time).
    void insert(Knot k);
    // Adds a knot at t with the channel's own value there, unless one is there already.
    void splitAt(double t);
    double startTime() const { return knots.empty() ? 0 : knots.front().time; }
    double endTime() const { return knots.empty() ? 0 : knots.back().time; }
    friend bool operator==(const Channel&, const Channel&) = default;
};

class CHARTOON_API Animation {
public:
    std::string name;
    std::vector<Channel> channels; // in file order

    const Channel* find(const std::string& parameter) const;
    Channel* find(const std::string& parameter);
    // The channel, made (empty) when missing.
    Channel& channel(const std::string& parameter);
    // From 0 to the last knot of any channel.
    double duration() const;
    // Values of every parameter of the profile at time t (channels the profile lacks are
    // ignored; parameters without a channel stay at their neutral).
    void valuesAt(double t, ParameterValues& out) const;
    friend bool operator==(const Animation&, const Animation&) = default;
};

// The format an animation without labels or sound is written in (animation_file.hpp has the
// newer one, which these read too, keeping only the channels).
constexpr int animationFormatVersion = 1;

CHARTOON_API Animation readAnimation(const XmlDocument& doc);
// Unknown attributes and elements are reported to `warnings` when given.
CHARTOON_API Animation loadAnimation(const std::filesystem::path& file, Diagnostics* warnings = nullptr);
CHARTOON_API XmlElement animationToXml(const Animation& a);
CHARTOON_API void saveAnimation(const Animation& a, const std::filesystem::path& file);

// Ramer–Douglas–Peucker on (time, value): drops knots whose removal moves the curve by no
// more than `tolerance` in value. Keeps the first and last knots and every step.
CHARTOON_API std::vector<Knot> simplifyKnots(const std::vector<Knot>& knots, double tolerance);

} // namespace chartoon
