#include "master_dialog.hpp"

#include <wx/button.h>
#include <wx/combobox.h>
#include <wx/dialog.h>
#include <wx/display.h>
#include <wx/radiobox.h>
#include <wx/sizer.h>
#include <wx/spinctrl.h>
#include <wx/stattext.h>

namespace chartoon::studio {

core::MasterSetup masterSetupFor(const Face& face, const std::string& componentId, const ControlPoint& p,
                                 const std::string& parameter, char axis, double reach, bool reversed) {
    core::MasterSetup s;
    s.parameter = parameter;
    s.axis = axis;
    Parameter made;
    const Parameter* param = face.profile.find(parameter);
    if (!param) {
        made.id = parameter;
        made.label = parameter;
        // The group of its kin ("mouth.wide" beside "mouth.open"), so that one group is not
        // split in two; else the component's.
        made.group = componentId;
        const auto dot = parameter.find('.');
        for (const auto& q : face.profile.parameters())
            if (dot != std::string::npos && q.id.compare(0, dot + 1, parameter, 0, dot + 1) == 0 && !q.group.empty()) {
                made.group = q.group;
                break;
            }
        s.create = made;
        param = &made;
    }
    const double rest = axis == 'x' ? p.rest.x : p.rest.y;
    // Up the screen is y decreasing: a max that rises is below the rest in numbers.
    const double towardsMax = (axis == 'y' ? -reach : reach) * (reversed ? -1 : 1);
    s.atMin = param->min < param->neutral ? rest - towardsMax : rest;
    s.atMax = param->max > param->neutral ? rest + towardsMax : rest;
    return s;
}

std::optional<core::MasterSetup> askMasterSetup(wxWindow* parent, const Face& face, const std::string& componentId,
                                                const ControlPoint& p, char axis,
                                                const std::function<void(const core::MasterSetup&)>& preview,
                                                std::optional<wxRect> keepClear) {
    wxDialog d(parent, wxID_ANY, "Make a master point");
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    sizer->Add(new wxStaticText(&d, wxID_ANY, "The parameter that moves it (pick one, or type a new id):"), 0, wxALL, 8);
    wxArrayString ids;
    for (const auto& q : face.profile.parameters()) ids.Add(wxString::FromUTF8(q.id));
    const std::string suggestion = componentId + "." + (p.id.empty() ? std::string("move") : p.id);
    auto* combo = new wxComboBox(&d, wxID_ANY, wxString::FromUTF8(suggestion), wxDefaultPosition, wxSize(320, -1), ids);
    combo->SetName("master-parameter");
    sizer->Add(combo, 0, wxEXPAND | wxLEFT | wxRIGHT, 8);
    wxArrayString axes;
    axes.Add("Up and down (y)");
    axes.Add("Left and right (x)");
    auto* axisBox = new wxRadioBox(&d, wxID_ANY, "It moves", wxDefaultPosition, wxDefaultSize, axes, 1);
    axisBox->SetSelection(axis == 'x' ? 1 : 0);
    sizer->Add(axisBox, 0, wxEXPAND | wxALL, 8);
    wxArrayString ways;
    ways.Add("Up, or right");
    ways.Add("Down, or left");
    auto* wayBox = new wxRadioBox(&d, wxID_ANY, "At the parameter's max it goes", wxDefaultPosition, wxDefaultSize, ways, 1);
    wayBox->SetName("master-direction");
    sizer->Add(wayBox, 0, wxEXPAND | wxLEFT | wxRIGHT, 8);
    auto* reachRow = new wxBoxSizer(wxHORIZONTAL);
    reachRow->Add(new wxStaticText(&d, wxID_ANY, "How far from its rest (units):"), 0, wxALIGN_CENTER_VERTICAL | wxRIGHT, 6);
    auto* reach = new wxSpinCtrlDouble(&d, wxID_ANY, "", wxDefaultPosition, wxDefaultSize, wxSP_ARROW_KEYS, 0.5, 1000, 10, 0.5);
    reach->SetName("master-reach");
    reachRow->Add(reach, 0);
    sizer->Add(reachRow, 0, wxALL, 8);
    sizer->Add(new wxStaticText(&d, wxID_ANY, "The canvas shows where the point goes at the parameter's min and max."), 0, wxLEFT | wxRIGHT, 8);
    sizer->Add(d.CreateButtonSizer(wxOK | wxCANCEL), 0, wxEXPAND | wxALL, 8);
    d.SetSizerAndFit(sizer);
    // Beside the point, not over it: the preview is for looking at.
    if (keepClear) {
        d.CentreOnParent();
        wxRect r = d.GetScreenRect();
        if (r.Intersects(*keepClear)) {
            const wxRect screen = wxDisplay(static_cast<unsigned>(std::max(0, wxDisplay::GetFromWindow(parent)))).GetClientArea();
            const int right = keepClear->GetRight() + 40, left = keepClear->GetLeft() - 40 - r.width;
            r.x = right + r.width <= screen.GetRight() ? right : std::max(screen.x, left);
            if (r.Intersects(*keepClear)) r.y = keepClear->GetBottom() + 40 + r.height <= screen.GetBottom() ? keepClear->GetBottom() + 40 : std::max(screen.y, keepClear->GetTop() - 40 - r.height);
            d.Move(r.GetPosition());
        }
    }
    auto current = [&]() -> std::optional<core::MasterSetup> {
        const std::string id = combo->GetValue().Trim().Trim(false).utf8_string();
        if (id.empty()) return std::nullopt;
        return masterSetupFor(face, componentId, p, id, axisBox->GetSelection() == 1 ? 'x' : 'y', reach->GetValue(), wayBox->GetSelection() == 1);
    };
    auto show = [&] {
        if (!preview) return;
        if (auto s = current()) preview(*s);
    };
    combo->Bind(wxEVT_TEXT, [&](wxCommandEvent&) { show(); });
    combo->Bind(wxEVT_COMBOBOX, [&](wxCommandEvent&) { show(); });
    axisBox->Bind(wxEVT_RADIOBOX, [&](wxCommandEvent&) { show(); });
    wayBox->Bind(wxEVT_RADIOBOX, [&](wxCommandEvent&) { show(); });
    reach->Bind(wxEVT_SPINCTRLDOUBLE, [&](wxSpinDoubleEvent&) { show(); });
    // A distance typed in is shown as it is typed, not only once the arrows are used.
    reach->Bind(wxEVT_TEXT, [&](wxCommandEvent&) {
        double typed = 0;
        if (reach->GetTextValue().ToDouble(&typed) && typed > 0) {
            reach->SetValue(typed);
            show();
        }
    });
    show();
    if (d.ShowModal() != wxID_OK) return std::nullopt;
    return current();
}

} // namespace chartoon::studio
