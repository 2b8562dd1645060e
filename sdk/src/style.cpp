#include <chartoon/style.hpp>

#include <array>
#include <cctype>
#include <cstdio>
#include <utility>

namespace chartoon {
namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

constexpr std::array<std::pair<std::string_view, Colour>, 10> namedColours{{
    {"black", {0, 0, 0, 255}},       {"white", {255, 255, 255, 255}}, {"none", {0, 0, 0, 0}},
    {"transparent", {0, 0, 0, 0}},   {"red", {255, 0, 0, 255}},       {"green", {0, 128, 0, 255}},
    {"blue", {0, 0, 255, 255}},      {"yellow", {255, 255, 0, 255}},  {"grey", {128, 128, 128, 255}},
    {"gray", {128, 128, 128, 255}},
}};

} // namespace

std::optional<Colour> Colour::parse(std::string_view t) {
    for (const auto& [name, c] : namedColours)
        if (t == name) return c;
    if (t.size() < 2 || t[0] != '#') return std::nullopt;
    t.remove_prefix(1);
    std::array<int, 8> d{};
    for (std::size_t i = 0; i < t.size() && i < d.size(); ++i)
        if ((d[i] = hexValue(t[i])) < 0) return std::nullopt;
    auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(d[i] * 16 + d[i + 1]); };
    auto nibble = [&](std::size_t i) { return static_cast<std::uint8_t>(d[i] * 17); };
    switch (t.size()) {
    case 3: return Colour{nibble(0), nibble(1), nibble(2), 255};
    case 4: return Colour{nibble(0), nibble(1), nibble(2), nibble(3)};
    case 6: return Colour{byte(0), byte(2), byte(4), 255};
    case 8: return Colour{byte(0), byte(2), byte(4), byte(6)};
    default: return std::nullopt;
    }
}

std::string Colour::toString() const {
    char buf[16];
    if (a == 255)
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
    else
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x%02x", r, g, b, a);
    return buf;
}

} // namespace chartoon
