// The 10 background and 10 foreground layers and their drawing order (docs/architecture.md, "Model: layers").
#pragma once

#include <chartoon/export.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace chartoon {

struct CHARTOON_API Layer {
    static constexpr int perKind = 10;
    enum class Kind { Background, Foreground };

    Kind kind = Kind::Foreground;
    int index = 0; // 0..9

    // Background 0–9 draw first, then foreground 0–9.
    int order() const { return (kind == Kind::Background ? 0 : perKind) + index; }
    bool background() const { return kind == Kind::Background; }
    // "bg0".."bg9", "fg0".."fg9"
    std::string toString() const;
    static std::optional<Layer> parse(std::string_view s);
    friend bool operator==(Layer, Layer) = default;
};

} // namespace chartoon
