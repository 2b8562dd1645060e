#include "master_dialog.hpp"

#include <wx/button.h>
#include <wx/combobox.h>
#include <wx/dialog.h>
#include <wx/radiobox.h>
#include <wx/sizer.h>
#include <wx/stattext.h>

namespace chartoon::studio {

core::MasterSetup masterSetupFor(const Face& face, const std::string& componentId, const ControlPoint& p,
                                 const std::string& parameter, char axis, double reach) {
    core::MasterSetup s;
    s.parameter = parameter;
    s.axis = axis;
    Parameter made;
    const Parameter* param = face.profile.find(parameter);
    if (!param) {
        made.id = parameter;
        made.label = parameter;
        made.group = componentId;
        s.create = made;
        param = &made;
    }
    const double rest = axis == 'x' ? p.rest.x : p.rest.y;
    s.atMin = param->min < param->neutral ? rest - reach : rest;
    s.atMax = param->max > param->neutral ? rest + reach : rest;
    return s;
}

std::optional<core::MasterSetup> askMasterSetup(wxWindow* parent, const Face& face, const std::string& componentId,
                                                const ControlPoint& p, char axis) {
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
    sizer->Add(d.CreateButtonSizer(wxOK | wxCANCEL), 0, wxEXPAND | wxALL, 8);
    d.SetSizerAndFit(sizer);
    if (d.ShowModal() != wxID_OK) return std::nullopt;
    const std::string id = combo->GetValue().Trim().Trim(false).utf8_string();
    if (id.empty()) return std::nullopt;
    return masterSetupFor(face, componentId, p, id, axisBox->GetSelection() == 1 ? 'x' : 'y');
}

} // namespace chartoon::studio
