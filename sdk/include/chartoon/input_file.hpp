// Reading what a user names as input, safely: only regular files (a FIFO, a device or a
// folder is refused with a message instead of blocking or reading forever), and no more
// than a size limit, so that a wrong or hostile file cannot exhaust memory.
#pragma once

#include <chartoon/export.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace chartoon {

// The limits every reader applies (docs/architecture.md, "Files": limits).
namespace limits {
inline constexpr std::uintmax_t documentBytes = 64u << 20;  // a face, part, profile, animation
inline constexpr std::uintmax_t movieBytes = 512u << 20;    // a sampled movie script
inline constexpr int xmlDepth = 256;                        // nested XML elements
inline constexpr int compositeDepth = 64;                   // nested composites
inline constexpr std::size_t componentCount = 100000;       // components in one face
inline constexpr std::size_t pointCount = 1000000;          // points in one face
inline constexpr double canvasSide = 100000;                // drawing units
inline constexpr int outputSide = 16384;                    // pixels of a rendered image
inline constexpr std::uint64_t imagePixels = 64ull << 20;   // decoded pixels of one image
inline constexpr std::uint64_t frameCount = 1000000;        // frames of one export or movie script
inline constexpr double frameRate = 1000;                   // frames per second, at most
inline constexpr double minFrameRate = 0.001;               // and at least
inline constexpr double duration = 24 * 3600;               // seconds of an animation
inline constexpr std::size_t knotCount = 10000000;          // knots of one animation
} // namespace limits

// Throws chartoon::Error naming the file when it is missing, not a regular file, or larger
// than maxBytes; `what` names the kind of file ("face", "movie script") for the message.
CHARTOON_API void checkInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, std::string_view what);
// checkInputFile, then the whole file.
CHARTOON_API std::string readInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, std::string_view what);

// A byte count as people read it: "64 MiB".
CHARTOON_API std::string formatBytes(std::uintmax_t bytes);

} // namespace chartoon
