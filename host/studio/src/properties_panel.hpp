// The property grid: a component's layer, style and type properties (from its type's
// schema), or the selected point's kind, label, granularity and ranges.
#pragma once

#include "studio_state.hpp"

#include <wx/panel.h>

class wxPropertyGrid;
class wxPropertyGridEvent;

namespace chartoon::studio {

class PropertiesPanel : public wxPanel {
public:
    PropertiesPanel(wxWindow* parent, StudioState& state);
    void rebuild();
    // How often the panel was built anew: it follows the change sets, so a drag does not.
    int rebuilds() const { return rebuilds_; }
    wxPropertyGrid* grid() { return grid_; }

private:
    void changed(wxPropertyGridEvent& e);
    bool shows(const core::ChangeSet& changes) const; // whether the grid shows what changed
    StudioState& state_;
    wxPropertyGrid* grid_;
    bool building_ = false;
    int rebuilds_ = 0;
    std::vector<std::string> shownIds_; // what the grid shows: the selection …
    std::optional<PointRef> shownPoint_; // … or the selected point
};

} // namespace chartoon::studio
