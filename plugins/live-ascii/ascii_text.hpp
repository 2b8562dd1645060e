// The pieces of the ascii protocol's lines that its decoder and encoder share: cells, numbers,
// channel names (docs/live-protocol.md).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chartoon::live {

// Limits that keep one bad sender from costing the player memory or time.
constexpr std::size_t maxChannels = 4096;
constexpr std::size_t maxNameLength = 256;

// Splits a line at runs of tabs and spaces (a trailing '\r' is dropped); returns false when
// it has more than `limit` cells. The views point into `line`.
bool splitCells(std::string_view line, std::vector<std::string_view>& cells, std::size_t limit);

// A finite number, the whole cell; nullopt otherwise.
std::optional<double> parseNumber(std::string_view cell);
// The shortest text that reads back as exactly `v`.
void appendNumber(std::string& out, double v);

// Well-formed UTF-8: no stray or missing continuation bytes, no overlong forms, no
// surrogates, nothing above U+10FFFF.
bool isUtf8(std::string_view text);

// Whether a cell reads as a number, and so is no channel's name: nullopt when it does not;
// "" when it is a value this protocol reads; otherwise why it is not one, for a number as
// other programs write them: nan and inf, hexadecimal (0x1p-2), a decimal comma (1,5), or a
// decimal out of a double's range (1e400, 1e-400).
std::optional<std::string> numberLike(std::string_view cell);

// A channel id: up to maxNameLength printable characters, no '=' and no '#' first.
bool isChannelName(std::string_view name);
// Why `name` is not a channel id ("" when it is one).
std::string channelNameProblem(std::string_view name);

} // namespace chartoon::live
