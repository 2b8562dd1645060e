#include "ascii_text.hpp"

#include <chartoon/xml.hpp>

#include <cmath>

namespace chartoon::live {

bool splitCells(std::string_view line, std::vector<std::string_view>& cells, std::size_t limit) {
    cells.clear();
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i == line.size()) break;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (cells.size() == limit) return false;
        cells.push_back(line.substr(i, j - i));
        i = j;
    }
    return true;
}

// The SDK's numbers, as every CharToon file writes and reads them (the same in the browser
// build, whose standard library has no floating-point from_chars).
std::optional<double> parseNumber(std::string_view cell) { return chartoon::parseNumber(cell); }

void appendNumber(std::string& out, double v) { out += formatNumber(v); }

bool isChannelName(std::string_view name) {
    if (name.empty() || name.size() > maxNameLength || name.front() == '#') return false;
    for (unsigned char c : name)
        if (c < 0x21 || c == 0x7f || c == '=') return false;
    return true;
}

} // namespace chartoon::live
