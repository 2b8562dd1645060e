// Expressions applied to a face: where an expression fits (its feature's parameters, under the
// prefix the face gave the feature), and a timeline of expressions turned into animation
// channels, blended per parameter and clamped to each range (docs/expressions.md).
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/core/animation_document.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/parameter.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace chartoon::core {

// The prefixes under which the profile has the expression's targets ("" when the face has the
// feature's ids as they are; "left.", "right." for a feature inserted twice), in the profile's
// order. A prefix fits when it holds at least one target: a face whose eye lacks a lower lid
// still blinks, and the targets it lacks are said (missingTargets).
std::vector<std::string> fittingPrefixes(const Expression& x, const Profile& profile);

// The expression's targets (unprefixed) that the profile lacks under the prefix.
std::vector<std::string> missingTargets(const Expression& x, const Profile& profile, const std::string& prefix);

// Why an expression fits no part of the profile, for messages.
std::string whyNoFit(const Expression& x);

struct ExpressionUse {
    const Expression* expression = nullptr;
    double start = 0;
    double intensity = 1;
    double hold = -1;   // seconds at the apex instead of the expression's (< 0: its own)
    std::string prefix; // empty: under every prefix it fits
    std::string where;  // "timeline.cttimeline:4", for messages
};

struct ExpressOptions {
    // Each instance's targets and timing varied within the expression's bounds, the same for
    // the same seed (--vary SEED); none: exactly as written.
    std::optional<std::uint64_t> varySeed;
    // Where blends that are not sums overlap, the curve is sampled this often (per second).
    double sampleRate = 100;
    std::string name;
};

// One channel per parameter the uses drive, in the profile's order. A use that fits no part
// of the face is left out, with a warning naming it.
Animation express(const std::vector<ExpressionUse>& uses, const Profile& profile, const ExpressOptions& options,
                  Diagnostics* warnings = nullptr);

// The timeline's expressions read (each file once) and expressed. Throws chartoon::Error at
// the entry's line when an expression cannot be read.
Animation expressTimeline(const ExpressionTimeline& timeline, const std::string& timelineFile, const Profile& profile,
                          const ExpressOptions& options, Diagnostics* warnings = nullptr);

// The Animation Editor's "insert an expression at the cursor", as one undoable step: on each
// parameter it drives, the expression's deviation from the neutral is added to what the
// channel already does, clamped to the range. Returns the channels it changed; refused (nothing
// changed) when it fits no part of the face.
std::vector<std::string> insertExpression(AnimationDocument& doc, const Profile& profile, const Expression& x, double at,
                                          double intensity = 1, const std::string& prefix = {});

} // namespace chartoon::core
