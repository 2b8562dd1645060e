// The parameters: a slider per parameter for Test Mode, grouped, with rename, range and
// group on the right-click menu, and a reset to neutral.
#pragma once

#include "studio_state.hpp"

#include <wx/scrolwin.h>

class wxSlider;
class wxStaticText;

namespace chartoon::studio {

class ParametersPanel : public wxScrolledWindow {
public:
    ParametersPanel(wxWindow* parent, StudioState& state);
    void rebuild();
    // How often the panel was built anew: it follows the change sets, so a drag does not.
    int rebuilds() const { return rebuilds_; }
    void syncValues();
    // A new parameter (-1, 0, 1); an id in use is refused with a message.
    bool addParameter(const std::string& id);
    // The slider of a parameter (for tests).
    wxSlider* slider(const std::string& id);

private:
    void editParameter(const std::string& id);
    StudioState& state_;
    struct Row {
        std::string id;
        wxSlider* slider;
        wxStaticText* value;
        int shown = -1; // the position this panel last gave the knob (or the user dragged it to)
    };
    std::vector<Row> rows_;
    int rebuilds_ = 0;
};

} // namespace chartoon::studio
