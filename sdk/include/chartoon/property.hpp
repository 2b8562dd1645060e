// Editable properties described as data, so that property panels, undo and file I/O are
// generic over component types (docs/architecture.md, "Model: components").
#pragma once

#include <chartoon/export.hpp>

#include <string>
#include <vector>

namespace chartoon {

struct CHARTOON_API PropertySpec {
    enum class Kind { Number, Integer, Boolean, Colour, Text, File, Choice };

    std::string key;   // as used by Component::property / setProperty
    std::string label; // shown to people
    Kind kind = Kind::Text;
    double min = 0, max = 0;          // Number/Integer: allowed range when min < max
    std::vector<std::string> choices; // Choice
    std::string description;
};

// The properties every component has (its style); types add their own after these.
CHARTOON_API std::vector<PropertySpec> styleProperties();

} // namespace chartoon
