// The component palette, as the paper's component selection menu: every registered type
// and every library part (bundled and the user's), with thumbnails. Double-click inserts at
// the centre; drag one onto the canvas to put it in place.
#pragma once

#include "studio_state.hpp"

#include <wx/panel.h>

#include <functional>
#include <optional>

class wxListCtrl;

namespace chartoon::studio {

class PalettePanel : public wxPanel {
public:
    PalettePanel(wxWindow* parent, StudioState& state);
    void rebuild();
    // "type:chartoon.polygon" or "part:/path/to/eye.ctpart", inserted at p (drawing units).
    bool insert(const std::string& what, Point p, wxWindow* parentForDialogs);
    // What a part is inserted with: a prefix, and whether its parameters keep their ids to be
    // shared with the face's (both eyes on one set; insert --share-parameters).
    struct PartInsertChoice {
        std::string prefix;
        bool shareParameters = false;
    };
    // Asks how to insert a part (nullopt: cancelled). A dialog unless replaced (tests do).
    std::function<std::optional<PartInsertChoice>(const std::string& partName)> askInsert;
    // Asks for the file a new component of a type needs first (ComponentType::fileProperty,
    // an image's picture), with the type's filter (nullopt: cancelled).
    std::function<std::optional<std::string>(const ComponentType& type)> askFile;
    // Why a palette entry cannot be placed ("" when it can), by list row.
    std::string refusal(std::size_t row) const { return row < refused_.size() ? refused_[row] : std::string(); }
    std::size_t rows() const { return items_.size(); }

private:
    StudioState& state_;
    wxListCtrl* list_;
    std::vector<std::string> items_, refused_;
};

// A new component of a registered type as the palette makes it: from the type's factory,
// given `file` when the type needs one, shaped by the type's placeDefault() about p, and
// checked in a face of its own. `refused` says why there is none (the type's own reason or
// the problem its check finds), and then `component` is empty.
struct NewComponent {
    ComponentPtr component;
    std::string refused;
};
NewComponent makeDefaultComponent(const Registry& r, const ComponentType& type, Point p,
                                  const std::optional<std::string>& file = std::nullopt);

} // namespace chartoon::studio
