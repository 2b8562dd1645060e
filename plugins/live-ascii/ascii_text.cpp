#include "ascii_text.hpp"

#include <chartoon/xml.hpp>

#include <cctype>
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

bool isUtf8(std::string_view text) {
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (i < n) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            ++i;
            continue;
        }
        std::size_t more;
        unsigned lo = 0x80, hi = 0xbf; // the allowed range of the second byte
        if (c >= 0xc2 && c <= 0xdf) more = 1;
        else if (c == 0xe0) more = 2, lo = 0xa0;            // not overlong
        else if (c >= 0xe1 && c <= 0xec) more = 2;
        else if (c == 0xed) more = 2, hi = 0x9f;            // no surrogates
        else if (c >= 0xee && c <= 0xef) more = 2;
        else if (c == 0xf0) more = 3, lo = 0x90;            // not overlong
        else if (c >= 0xf1 && c <= 0xf3) more = 3;
        else if (c == 0xf4) more = 3, hi = 0x8f;            // not above U+10FFFF
        else return false;
        if (n - i <= more) return false;
        for (std::size_t k = 1; k <= more; ++k) {
            const auto b = static_cast<unsigned char>(text[i + k]);
            if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xbf)) return false;
        }
        i += more + 1;
    }
    return true;
}

namespace {
// Decimal digits with at most one point and an exponent: a number's shape, whatever its size.
bool decimalShape(std::string_view s) {
    std::size_t i = 0, digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        const std::size_t from = i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        if (i == from) return false;
    }
    return i == s.size();
}
} // namespace

std::optional<std::string> numberLike(std::string_view cell) {
    if (parseNumber(cell)) return std::string();
    std::string_view rest = cell;
    if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) rest.remove_prefix(1);
    std::string lower(rest);
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    // What C's strtod also takes, in any locale.
    if (lower == "nan" || lower == "inf" || lower == "infinity" || lower.rfind("nan(", 0) == 0) return std::string("nan and inf are not values");
    if (lower.size() > 2 && lower.rfind("0x", 0) == 0 && lower.find_first_not_of("0123456789abcdef.p+-", 2) == std::string::npos &&
        lower.find_first_of("0123456789abcdef", 2) != std::string::npos)
        return std::string("hexadecimal numbers are not values");
    // A decimal comma (1,5), as a spreadsheet in many locales writes it.
    if (const auto comma = rest.find(','); comma != std::string_view::npos && comma > 0 && comma + 1 < rest.size() &&
                                           rest.find_first_not_of("0123456789") == comma &&
                                           rest.find_first_not_of("0123456789", comma + 1) == std::string_view::npos)
        return std::string("values are written with a decimal point, not a comma");
    if (decimalShape(rest)) return std::string("it is beyond the range of numbers a value holds (up to about 1.8e308 in size, down to about 5e-324)");
    return std::nullopt;
}

std::string channelNameProblem(std::string_view name) {
    if (name.size() > maxNameLength) return "a channel name is at most " + std::to_string(maxNameLength) + " characters, this one " + std::to_string(name.size());
    if (name.empty()) return "a channel name cannot be empty";
    if (name.front() == '#') return "a channel name cannot start with '#'";
    for (unsigned char c : name)
        if (c < 0x21 || c == 0x7f) return "a channel name is printable characters";
    if (name.find('=') != std::string_view::npos) return "a channel name cannot hold '='";
    return {};
}

bool isChannelName(std::string_view name) { return channelNameProblem(name).empty(); }

} // namespace chartoon::live
