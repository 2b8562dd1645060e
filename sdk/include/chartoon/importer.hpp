// Importers: plugins that read a file of values over time — an animation, a movie script,
// later a tracker export or a lip-sync track — into named channels (docs/architecture.md,
// "Formats"). The registry picks one by the file's first bytes and its extension.
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/export.hpp>
#include <chartoon/label_track.hpp>
#include <chartoon/movie_script.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chartoon {

class Diagnostics;

// What an importer makes of a file.
struct CHARTOON_API ImportedData {
    // Values as knots per channel (linear between them). For a file of frames this is empty
    // and `frames` holds them.
    Animation animation;
    // A file of frames at its own rate (a movie script, a tracker's export): played frame by
    // frame, and its rate is the default rate of what is made from it.
    std::optional<MovieScript> frames;
    std::vector<LabelTrack> labels;
    // For knots: the rate the file was made at, when it says (Papagayo's frames, a Live2D
    // motion's Fps), 0 when it does not. Ignored for frames, which carry their own.
    double rate = 0;

    // The file's own frame rate: its frames', else `rate` (0 when it has none).
    double nativeFps() const { return frames ? frames->fps : rate; }
    double duration() const { return frames ? frames->duration() : animation.duration(); }
    // The channel names, in file order.
    std::vector<std::string> channelNames() const;
    // As knots either way (a file of frames gives one knot per frame).
    Animation toAnimation() const;
};

// Starts with its size as the plugin was compiled, like ComponentType (docs/plugins.md).
struct CHARTOON_API ImporterType {
    std::uint32_t structSize = sizeof(ImporterType);
    std::shared_ptr<const void> library; // before the functions: destroyed after them
    std::string pluginId;
    std::string id;          // e.g. "chartoon.ctanim"
    std::string displayName; // e.g. "CharToon animation"
    std::vector<std::string> extensions; // lower case, with the dot: ".ctanim"
    // Whether a file is this importer's, from its name and first bytes (up to 4 KiB); empty:
    // by extension alone. Must not throw.
    std::function<bool(const std::filesystem::path& file, std::string_view head)> sniff;
    // Reads the file; throws chartoon::Error with file:line for what it cannot read; what is
    // probably a mistake but readable goes to `warnings` when given.
    std::function<ImportedData(const std::filesystem::path& file, Diagnostics* warnings)> read;
};

} // namespace chartoon
