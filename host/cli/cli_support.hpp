// What the subcommands share: the plugin registry, loading a face with its --set values,
// and reading sizes and colours from the command line.
#pragma once

#include <chartoon/face.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/style.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace chartoon::cli {

// A misuse of the command that is the user's to fix: printed as it is, exit status 2.
struct UserError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The registry with every plugin of the default search path; rejected plugins are
// mentioned on stderr once, so that a missing type is not a mystery.
Registry& registry(bool quiet = false);

// Applies "ID=VALUE" assignments; unknown ids and non-numbers are UserErrors, values outside
// the range are clamped with a warning.
void applyAssignments(const Face& face, ParameterValues& values, const std::vector<std::string>& sets);

// "640x480"
std::pair<int, int> parseSize(const std::string& text, const std::string& option = "--size", int least = 1, int most = 16384);
// A colour, or "none" for transparent.
std::optional<Colour> parseBackground(const std::string& text);

// The parameters the animation tools work with: a .ctprofile, or the profile of a .ctface.
Profile loadProfileOf(const std::string& file);

// --fps of any command: finite, from limits::minFrameRate to limits::frameRate (a UserError).
void checkFrameRateOption(double fps);

// A face for a command: what it warns about (a missing image, drawn as a placeholder) goes to
// stderr as "file:line: warning: …"; problems throw as always.
Face loadFaceWarning(const std::filesystem::path& file);

// "ANIM.ctanim:LINE", where an animation names its sound (its <audio> element), for messages.
std::string soundNamedBy(const std::filesystem::path& animation);

// Adds the --set option to a subcommand.
void addSetOption(CLI::App& cmd, std::vector<std::string>& sets);

} // namespace chartoon::cli
