// Expressions (.ctexpr): target values for a feature's control mechanism (its parameter ids,
// without the prefix a face gave the feature when it was inserted), a timing envelope, how it
// blends with others, and how far its instances may vary; and timelines (.cttimeline) of
// expressions with start times and intensities (docs/expressions.md).
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/xml.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon {

// How an expression meets others on one parameter: its deviation from the neutral added,
// the deviation so far multiplied by its target, or the value so far pulled to its target.
enum class ExpressionBlend { Add, Multiply, Overwrite };

struct CHARTOON_API ExpressionTarget {
    std::string parameter; // the feature's id ("eye.open"), unprefixed
    double value = 0;      // add, overwrite: a parameter value; multiply: a factor
    int line = 0;
    friend bool operator==(const ExpressionTarget& a, const ExpressionTarget& b) { return a.parameter == b.parameter && a.value == b.value; }
};

// Seconds to rise from nothing to the full expression, to hold it, and to let it go.
struct CHARTOON_API ExpressionEnvelope {
    double onset = 0.25, apex = 1, offset = 0.35;
    double length() const { return onset + apex + offset; }
    // 0 … 1 at t seconds after the start: linear up, held, linear down; `justBefore` gives
    // the value just before t, which differs from the one at t where a phase lasts no time.
    double at(double t, bool justBefore = false) const;
    friend bool operator==(const ExpressionEnvelope&, const ExpressionEnvelope&) = default;
};

// How far each instance may differ (--vary): fractions, each drawn in [−x, x].
struct CHARTOON_API ExpressionVariation {
    double intensity = 0; // of the intensity
    double timing = 0;    // of each of onset, apex and offset
    double value = 0;     // of each target's distance from the neutral
    friend bool operator==(const ExpressionVariation&, const ExpressionVariation&) = default;
};

struct CHARTOON_API Expression {
    std::string name;
    std::string feature; // for people: "eye", "mouth"
    ExpressionBlend blend = ExpressionBlend::Add;
    double weight = 1;
    ExpressionEnvelope envelope;
    ExpressionVariation vary;
    std::vector<ExpressionTarget> targets;
    friend bool operator==(const Expression& a, const Expression& b) {
        return a.name == b.name && a.feature == b.feature && a.blend == b.blend && a.weight == b.weight && a.envelope == b.envelope &&
               a.vary == b.vary && a.targets == b.targets;
    }
};

constexpr int expressionFormatVersion = 1;

CHARTOON_API Expression readExpression(const XmlDocument& doc);
CHARTOON_API Expression loadExpression(const std::filesystem::path& file, Diagnostics* warnings = nullptr);
CHARTOON_API XmlElement expressionToXml(const Expression& e);
CHARTOON_API void saveExpression(const Expression& e, const std::filesystem::path& file);
CHARTOON_API const char* blendName(ExpressionBlend b);

// One use of an expression in a timeline.
struct CHARTOON_API TimelineEntry {
    std::filesystem::path file; // absolute once read (the timeline holds it relative to itself)
    double start = 0;
    double intensity = 1;  // 0 … 1: scales each target's distance from the neutral
    double hold = -1;      // seconds at the apex instead of the expression's (< 0: its own)
    std::string prefix;    // the feature's prefix in the face ("left."); empty: every one it fits
    int line = 0;
    friend bool operator==(const TimelineEntry& a, const TimelineEntry& b) {
        return a.file == b.file && a.start == b.start && a.intensity == b.intensity && a.hold == b.hold && a.prefix == b.prefix;
    }
};

struct CHARTOON_API ExpressionTimeline {
    std::string name;
    std::vector<TimelineEntry> entries;
    friend bool operator==(const ExpressionTimeline&, const ExpressionTimeline&) = default;
};

constexpr int timelineFormatVersion = 1;

CHARTOON_API ExpressionTimeline readTimeline(const XmlDocument& doc);
CHARTOON_API ExpressionTimeline loadTimeline(const std::filesystem::path& file, Diagnostics* warnings = nullptr);
// Entries' files are written relative to `file`'s folder.
CHARTOON_API XmlElement timelineToXml(const ExpressionTimeline& t, const std::filesystem::path& file);
CHARTOON_API void saveTimeline(const ExpressionTimeline& t, const std::filesystem::path& file);

} // namespace chartoon
