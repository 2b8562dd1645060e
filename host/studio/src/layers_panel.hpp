// The layers: every component in drawing order with its layer; show, hide and lock a
// layer in the editor; move the selection to a layer.
#pragma once

#include "studio_state.hpp"

#include <wx/panel.h>

class wxListCtrl;
class wxChoice;
class wxCheckBox;

namespace chartoon::studio {

class LayersPanel : public wxPanel {
public:
    LayersPanel(wxWindow* parent, StudioState& state);
    void rebuild();
    // How often the panel was built anew: it follows the change sets, so a drag does not.
    int rebuilds() const { return rebuilds_; }

private:
    StudioState& state_;
    wxListCtrl* list_;
    wxChoice* layer_;
    wxCheckBox* hidden_;
    wxCheckBox* locked_;
    std::vector<std::string> rows_;
    void reselect(); // the rows' selection from the studio's
    bool building_ = false;
    int rebuilds_ = 0;
};

} // namespace chartoon::studio
