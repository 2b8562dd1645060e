// Inserting library parts into a face, and saving a selection as a part.
#pragma once

#include <chartoon/core/document.hpp>
#include <chartoon/layer.hpp>
#include <chartoon/part.hpp>

#include <string>
#include <vector>

namespace chartoon::core {

struct InsertOptions {
    Point at;                // where the part's origin lands
    double scale = 1;
    char flip = 0;           // 0, 'h' (mirror left-right) or 'v' (upside down)
    std::string prefix;      // prepended to parameter and component ids: "left."
    std::string id;          // the new composite's id (default: prefix + part name)
    Layer layer{Layer::Kind::Foreground, 0};
    // Parameters keep their ids (the prefix goes on components only), so that they are shared
    // with the face's parameters of the same ids: both eyes on one eye.open.
    bool shareParameters = false;
};

// The part as a composite in the face, its parameters renamed with the prefix and added to
// the profile (a parameter already there is shared when it is the same, refused when it
// differs). Returns the composite's id. One undo step; all or nothing.
std::string insertPart(Document& doc, const Part& part, const InsertOptions& options, const Registry& registry);

// The selection as a part file.
void saveSelectionAsPart(const Document& doc, const std::vector<std::string>& ids, const std::string& name,
                         const std::filesystem::path& file);

// What a part becomes in a face without touching any document (used by insertPart and the
// command line): the composite, and the parameters it needs.
struct PreparedPart {
    ComponentPtr composite;
    std::vector<Parameter> parameters;
};
PreparedPart preparePart(const Face& face, const Part& part, const InsertOptions& options, const Registry& registry);

} // namespace chartoon::core
