// .ctmap files: how a source's channels (a tracker's blendshapes, OpenFace's action units,
// lip-sync visemes) drive a face's parameters (docs/mapping.md).
#pragma once

#include <chartoon/error.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace chartoon::mapping {

constexpr int mapFormatVersion = 1;

// What a performer's rest face gives: subtracted from an expression's value before gain, so
// that a tracker that reads 0.2 for a relaxed squint does not squint the face.
struct Rest {
    enum class Kind { Constant, MeanOfFirst, Frame };
    Kind kind = Kind::Constant;
    double value = 0;      // Constant
    std::size_t count = 0; // MeanOfFirst: frames; Frame: the frame's index (from 0)
    friend bool operator==(const Rest&, const Rest&) = default;
};

// "0.1", "mean:30" or "frame:12"; nullopt (with `problem` set) for anything else.
std::optional<Rest> parseRest(const std::string& text, std::string* problem = nullptr);
std::string formatRest(const Rest& r);

// How a hand-made animation's channel meets the captured value of the same parameter.
enum class Combine {
    Replace,  // the animation's value
    Add,      // captured + (animation − neutral)
    Multiply, // neutral + (captured − neutral) × animation
};
std::optional<Combine> parseCombine(const std::string& text);
const char* combineName(Combine c);
// The combined value (not clamped).
double combineValues(Combine c, double captured, double animation, double neutral);

// A named sub-expression that later sub-expressions and parameters may use.
struct Define {
    std::string name, expression;
    int line = 0;
    friend bool operator==(const Define& a, const Define& b) { return a.name == b.name && a.expression == b.expression; }
};

// One face parameter: value = neutral + offset + gain × deadZone(expression − rest),
// clamped to the parameter's range.
struct Entry {
    std::string parameter, expression;
    double gain = 1, offset = 0, deadZone = 0;
    std::optional<Rest> rest;       // else the map's
    std::optional<Combine> combine; // else the map's
    int line = 0;
    friend bool operator==(const Entry& a, const Entry& b) {
        return a.parameter == b.parameter && a.expression == b.expression && a.gain == b.gain && a.offset == b.offset &&
               a.deadZone == b.deadZone && a.rest == b.rest && a.combine == b.combine;
    }
};

struct MapFile {
    std::string name;
    std::string face;  // the face it was made for, relative to the map's folder ("" when none)
    Rest rest;         // for entries that do not say
    Combine combine = Combine::Replace;
    // The largest action-unit intensity (a channel AUnn_r) its entries expect: 5 for
    // OpenFace's own 0–5, 1 for a pipeline that scales them to 0–1; 0 when the map does not say.
    double auScale = 0;
    std::vector<Define> defines; // in file order
    std::vector<Entry> entries;  // in file order, one per parameter
    std::string file;            // where it was read from, for messages

    // The face file as a path (relative to the map's folder), empty when the map names none.
    std::filesystem::path facePath() const;
    const Entry* find(const std::string& parameter) const;
};

// Reads and checks a map: the root and its format, each expression's syntax, names of
// defines, numbers, rests and combine modes; problems throw Error with file:line, unknown
// attributes and elements are warnings.
MapFile readMapText(const std::string& text, const std::string& fileName, Diagnostics* warnings = nullptr);
MapFile loadMap(const std::filesystem::path& file, Diagnostics* warnings = nullptr);
std::string writeMapText(const MapFile& map);
// Written to a temporary file and renamed over the old one.
void saveMap(const MapFile& map, const std::filesystem::path& file);

// The identifiers an expression reads (channels or defines), in order of first use; throws
// Error (message only) when its syntax is wrong.
std::vector<std::string> expressionNames(const std::string& expression);
// Whether a name can be used in an expression: letters, digits, '_' and '.', not starting
// with a digit or '.'.
bool isExpressionName(const std::string& name);

} // namespace chartoon::mapping
