// User-defined composites (.ctpart): a set of components with the parameters they use,
// kept in a library and inserted into faces (repertoire features are parts).
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/export.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/xml.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon {

class Face;
class Registry;

constexpr int partFormatVersion = 1;

struct CHARTOON_API Part {
    std::string name;
    std::string description;
    Profile parameters;
    std::vector<ComponentPtr> components;
    Point origin;        // the point that lands where the part is inserted
    std::string sourceFile;

    Part() = default;
    Part(const Part& o); // deep
    Part& operator=(const Part& o);
    Part(Part&&) noexcept = default;
    Part& operator=(Part&&) noexcept = default;
};

// Reads and checks a part (its components must be valid with its own parameters); every
// problem is "file:line: message".
// Unknown attributes and elements are reported to `warnings` when given.
CHARTOON_API Part loadPart(const std::filesystem::path& file, const Registry& registry, Diagnostics* warnings = nullptr);
CHARTOON_API Part readPart(const XmlDocument& doc, const Registry& registry, const std::filesystem::path& baseDirectory,
                           Diagnostics* warnings = nullptr);
CHARTOON_API XmlElement partToXml(const Part& part, const std::filesystem::path& baseDirectory);
CHARTOON_API void savePart(const Part& part, const std::filesystem::path& file);

// The given components of a face (anywhere in its tree) with every parameter they use. The
// origin is the centre of their rest bounds. Throws chartoon::Error for an unknown id or a
// slave whose master lies outside the selection.
CHARTOON_API Part makePart(const Face& face, const std::vector<std::string>& componentIds, std::string name);

// A face holding only the part, moved onto a canvas fitted round it with a margin: for
// thumbnails and previews.
CHARTOON_API Face partAsFace(const Part& part);
CHARTOON_API Bounds restBounds(const Face& face);

} // namespace chartoon
