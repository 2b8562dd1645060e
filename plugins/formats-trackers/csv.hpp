// What the trackers' CSV files share: comma-separated cells, with the spaces OpenFace puts
// after its commas and the CR of Windows line ends trimmed.
#pragma once

#include <string_view>
#include <vector>

namespace chartoon::formats {

std::vector<std::string_view> splitCells(std::string_view line);
bool equalsIgnoringCase(std::string_view a, std::string_view b);
bool blankLine(std::string_view line);
// A channel name a movie script can hold: no tab, quote or control character.
bool writableName(std::string_view name);

} // namespace chartoon::formats
