// Animation operators: plugins that change a time slice [t0, t1] of chosen channels (cut,
// copy, paste, scale, flip, smooth, …), each described by a schema of its arguments.
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/export.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace chartoon {

class Profile;

struct CHARTOON_API OperatorArgument {
    enum class Kind { Number, Integer, Boolean, Text, Choice, File };
    std::string key;
    std::string label;
    Kind kind = Kind::Number;
    std::string defaultValue; // empty and required: the call must give it
    bool required = false;
    std::vector<std::string> choices;
    std::string description;
    // Number and Integer: the values accepted (checked before the run, so a huge radius or
    // frequency is refused instead of overflowing or running for hours).
    double minimum = -std::numeric_limits<double>::infinity();
    double maximum = std::numeric_limits<double>::infinity();
    // File: what kind of file it names ("animation": a .ctanim or .ctmovie the host reads
    // and hands over as OperatorCall::source).
    std::string fileKind;
};

struct CHARTOON_API OperatorCall {
    double t0 = 0, t1 = std::numeric_limits<double>::infinity(); // the slice, in seconds
    std::vector<std::string> channels; // empty: every channel
    std::map<std::string, std::string> args; // checked and completed with defaults before the run
    const Profile* profile = nullptr;  // the face's, when known: neutrals and ranges
    const Animation* source = nullptr; // what paste pastes
    Animation* clip = nullptr;         // what cut and copy fill

    bool selected(const std::string& parameter) const;
    double number(const std::string& key) const;
    int integer(const std::string& key) const;
    bool flag(const std::string& key) const;
    const std::string& text(const std::string& key) const;
    // The neutral and range of a parameter (0 and ±infinity without a profile).
    double neutral(const std::string& parameter) const;
    double clamp(const std::string& parameter, double v) const;
};

// Starts with its size as the plugin was compiled, like ComponentType (docs/plugins.md).
struct CHARTOON_API OperatorType {
    std::uint32_t structSize = sizeof(OperatorType);
    std::shared_ptr<const void> library; // before run: destroyed after it (run lives in the plugin)
    std::string pluginId;
    std::string id;          // e.g. "smooth"
    std::string displayName; // e.g. "Smooth"
    std::string description;
    std::vector<OperatorArgument> arguments;
    bool usesSlice = true;   // false: works on the whole animation (change speed)
    std::function<void(Animation&, const OperatorCall&)> run;
    // Writes channels the animation may not have yet (paste, combine): a chosen channel
    // that is missing is not a mistake to warn about.
    bool createsChannels = false;
};

// Checks arguments against the schema — unknown keys, missing required ones, numbers that
// are not or lie outside their range, booleans and choices — and fills in the defaults;
// throws chartoon::Error naming the operator and the argument. runOperator() does this
// first; a command line calls it itself to tell a mistake in its arguments from a failure.
CHARTOON_API void checkOperatorArguments(const OperatorType& op, std::map<std::string, std::string>& args);

// Checks the call's arguments against the schema (unknown keys, missing required ones,
// numbers that are not), fills in defaults, runs the operator, and turns whatever it throws
// into chartoon::Error naming the operator. The animation is unchanged when it fails.
CHARTOON_API void runOperator(const OperatorType& op, Animation& animation, OperatorCall call);

// "brow.left.y" ↔ "brow.right.y", "left.eye.open" ↔ "right.eye.open": for mirrored pastes.
CHARTOON_API std::string mirrorParameterId(const std::string& id);

} // namespace chartoon
