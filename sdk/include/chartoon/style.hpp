// Colours and the drawing style of a component: fill, stroke colour and width.
#pragma once

#include <chartoon/export.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace chartoon {

struct CHARTOON_API Colour {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;

    // "#rgb", "#rrggbb", "#rrggbbaa" or a few CSS names ("black", "white", "none", …).
    static std::optional<Colour> parse(std::string_view text);
    // "#rrggbb", or "#rrggbbaa" when not opaque.
    std::string toString() const;
    bool transparent() const { return a == 0; }
    friend bool operator==(Colour, Colour) = default;
};

struct CHARTOON_API Style {
    bool filled = false;
    Colour fill{255, 255, 255, 255};
    Colour stroke{0, 0, 0, 255};
    double strokeWidth = 1.0; // 0 draws no outline
    double opacity = 1.0;     // of the whole component

    bool stroked() const { return strokeWidth > 0 && !stroke.transparent(); }
    friend bool operator==(const Style&, const Style&) = default;
};

} // namespace chartoon
