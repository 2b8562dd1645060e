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
    // Asks for a part's prefix (nullopt: cancelled). A dialog unless replaced (tests do).
    std::function<std::optional<std::string>(const std::string& partName)> askPrefix;
    // Asks for an image file for a new image component (nullopt: cancelled).
    std::function<std::optional<std::string>()> askImage;

private:
    StudioState& state_;
    wxListCtrl* list_;
    std::vector<std::string> items_;
};

// A new component of a registered type, with a small default shape centred at p.
ComponentPtr makeDefaultComponent(const Registry& r, const std::string& typeId, Point p);

} // namespace chartoon::studio
