// The property grid: a component's layer, style and type properties (from its type's
// schema), or the selected point's kind, label, granularity and ranges.
#pragma once

#include "studio_state.hpp"

#include <wx/panel.h>

class wxPropertyGrid;
class wxPropertyGridEvent;
class wxStaticText;

namespace chartoon::studio {

class PropertiesPanel : public wxPanel {
public:
    PropertiesPanel(wxWindow* parent, StudioState& state);
    void rebuild();
    // How often the panel was built anew: it follows the change sets, so a drag does not.
    int rebuilds() const { return rebuilds_; }
    wxPropertyGrid* grid() { return grid_; }
    // Why the last value typed was not kept ("Opacity is 0 to 1: 5 was not kept"), shown under
    // the grid; empty when it was.
    std::string reason() const { return reason_; }
    void showReason(const std::string& why);

private:
    void changed(wxPropertyGridEvent& e);
    // Runs an edit of the property `label`: refused, its reason is shown under the grid (not in
    // the window's info bar) and the grid goes back to the value kept.
    bool attempt(const std::string& label, const std::function<void()>& edit);
    bool shows(const core::ChangeSet& changes) const; // whether the grid shows what changed
    StudioState& state_;
    wxPropertyGrid* grid_;
    wxStaticText* reasonText_;
    std::string reason_;
    bool keepReason_ = false; // the next rebuild is a refusal's revert
    bool building_ = false;
    int rebuilds_ = 0;
    std::vector<std::string> shownIds_; // what the grid shows: the selection …
    std::optional<PointRef> shownPoint_; // … or the selected point
};

} // namespace chartoon::studio
