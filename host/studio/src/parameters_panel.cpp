#include "parameters_panel.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/xml.hpp>

#include <wx/button.h>
#include <wx/menu.h>
#include <wx/sizer.h>
#include <wx/slider.h>
#include <wx/stattext.h>
#include <wx/textdlg.h>
#include <wx/weakref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace chartoon::studio {

namespace {
constexpr int steps = 1000;
}

ParametersPanel::ParametersPanel(wxWindow* parent, StudioState& state) : wxScrolledWindow(parent, wxID_ANY), state_(state) {
    SetName("parameters");
    SetScrollRate(0, 10);
    state_.listen([this](int changes) {
        // Rows are the parameters: only a change of the profile (or another document) rebuilds.
        const core::ChangeSet* cs = state_.documentChanges();
        if ((changes & static_cast<int>(Change::Document)) && (!cs || cs->profile)) rebuild();
        syncValues();
    });
}

wxSlider* ParametersPanel::slider(const std::string& id) {
    for (auto& r : rows_)
        if (r.id == id) return r.slider;
    return nullptr;
}

void ParametersPanel::rebuild() {
    if (!state_.hasDocument()) return;
    const Profile& prof = state_.document().face().profile;
    ++rebuilds_;
    Freeze();
    DestroyChildren();
    rows_.clear();
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    auto* reset = new wxButton(this, wxID_ANY, "Reset to neutral");
    reset->SetName("reset-neutral");
    reset->Bind(wxEVT_BUTTON, [this](wxCommandEvent&) { state_.resetValues(); });
    auto* add = new wxButton(this, wxID_ANY, wxString::FromUTF8("New parameter…"));
    add->SetName("new-parameter");
    add->Bind(wxEVT_BUTTON, [this](wxCommandEvent&) {
        wxTextEntryDialog d(this, "Id of the new parameter (e.g. brow.left.y):", "New parameter", "");
        if (d.ShowModal() == wxID_OK) addParameter(d.GetValue().utf8_string());
    });
    auto* buttons = new wxBoxSizer(wxHORIZONTAL);
    buttons->Add(reset, 0, wxALL, 4);
    buttons->Add(add, 0, wxALL, 4);
    sizer->Add(buttons, 0);
    // Two eyes made from one feature share labels ("Eye open"): those rows show their ids.
    std::map<std::string, int> labelUses;
    for (const auto& p : prof.parameters()) ++labelUses[p.label];
    // Each group once, where its first parameter is, with all of its parameters: a parameter
    // added later to "mouth" joins the mouth's heading instead of starting a second one.
    std::vector<std::pair<std::string, std::vector<const Parameter*>>> groups;
    for (const auto& p : prof.parameters()) {
        auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == p.group; });
        if (g == groups.end()) groups.push_back({p.group, {&p}});
        else g->second.push_back(&p);
    }
    std::vector<const Parameter*> ordered;
    for (const auto& g : groups) ordered.insert(ordered.end(), g.second.begin(), g.second.end());
    std::string group = "\x01";
    for (const Parameter* pp : ordered) {
        const Parameter& p = *pp;
        if (p.group != group) {
            group = p.group;
            auto* head = new wxStaticText(this, wxID_ANY, group.empty() ? "(no group)" : wxString::FromUTF8(group));
            head->SetFont(head->GetFont().Bold());
            head->SetName(wxString::FromUTF8("group:" + group));
            sizer->Add(head, 0, wxLEFT | wxTOP, 6);
        }
        auto* row = new wxBoxSizer(wxHORIZONTAL);
        const bool ambiguous = p.label.empty() || labelUses[p.label] > 1;
        auto* label = new wxStaticText(this, wxID_ANY, wxString::FromUTF8(ambiguous ? p.id : p.label), wxDefaultPosition, wxSize(130, -1),
                                       wxST_ELLIPSIZE_END);
        label->SetToolTip(wxString::FromUTF8(p.id));
        auto* s = new wxSlider(this, wxID_ANY, 0, 0, steps, wxDefaultPosition, wxSize(140, -1));
        s->SetName(wxString::FromUTF8("slider:" + p.id));
        auto* value = new wxStaticText(this, wxID_ANY, "", wxDefaultPosition, wxSize(44, -1));
        row->Add(label, 0, wxALIGN_CENTER_VERTICAL | wxLEFT, 4);
        row->Add(s, 1, wxEXPAND);
        row->Add(value, 0, wxALIGN_CENTER_VERTICAL | wxRIGHT, 4);
        sizer->Add(row, 0, wxEXPAND);
        const std::string id = p.id;
        s->Bind(wxEVT_SLIDER, [this, id, s](wxCommandEvent&) {
            const Parameter* par = state_.document().face().profile.find(id);
            if (!par) return;
            state_.testValues[id] = par->quantize(par->min + (par->max - par->min) * s->GetValue() / steps);
            for (auto& r : rows_)
                if (r.id == id) r.shown = s->GetValue(); // where the user put it
            // Moving a slider is trying the motion: it enters Test Mode, visibly (the menu, the
            // panel's title and the status bar say so).
            if (!state_.testMode) state_.setTestMode(true);
            else state_.changed(Change::Values);
        });
        auto menu = [this, id](wxMouseEvent&) { editParameter(id); };
        label->Bind(wxEVT_RIGHT_DOWN, menu);
        rows_.push_back({id, s, value, -1});
    }
    SetSizer(sizer);
    FitInside();
    Thaw();
    syncValues();
}

void ParametersPanel::syncValues() {
    if (!state_.hasDocument()) return;
    const ParameterValues v = state_.values();
    const Profile& prof = state_.document().face().profile;
    for (auto& r : rows_) {
        const Parameter* p = prof.find(r.id);
        if (!p) continue;
        const double value = p->quantize(v.get(r.id));
        const int pos = static_cast<int>(std::lround((value - p->min) / (p->max - p->min) * steps));
        if (pos != r.shown) {
            r.slider->SetValue(pos);
            // GTK can leave the knob drawn where the user dragged it (until the pointer
            // passes over it) when only the value is set: draw it again once GTK has placed it.
            // (Weakly: the panel may be rebuilt, its sliders gone, before then.)
            CallAfter([slider = wxWeakRef<wxSlider>(r.slider)] {
                if (!slider) return;
                slider->Refresh();
                slider->Update();
            });
            r.shown = pos;
        }
        r.value->SetLabel(wxString::FromUTF8(formatNumber(std::round(value * 100) / 100)));
    }
}

bool ParametersPanel::addParameter(const std::string& id) {
    Parameter p;
    p.id = id;
    return state_.run([&] { core::addParameter(state_.document(), p); });
}

void ParametersPanel::editParameter(const std::string& id) {
    wxMenu menu;
    menu.Append(1, wxString::FromUTF8("Rename…"));
    menu.Append(2, wxString::FromUTF8("Range (min neutral max step)…"));
    menu.Append(3, wxString::FromUTF8("Label and group…"));
    menu.Append(4, "Delete (when nothing uses it)");
    const int chosen = GetPopupMenuSelectionFromUser(menu);
    auto& doc = state_.document();
    const Parameter* p = doc.face().profile.find(id);
    if (!p) return;
    if (chosen == 1) {
        wxTextEntryDialog d(this, "New id (every use is renamed):", "Rename parameter", wxString::FromUTF8(id));
        if (d.ShowModal() == wxID_OK) state_.run([&] { core::renameParameter(doc, id, d.GetValue().utf8_string()); });
    } else if (chosen == 2) {
        wxTextEntryDialog d(this, "min neutral max step:", "Parameter range",
                            wxString::FromUTF8(formatNumber(p->min) + " " + formatNumber(p->neutral) + " " + formatNumber(p->max) + " " + formatNumber(p->step)));
        if (d.ShowModal() != wxID_OK) return;
        std::istringstream in(d.GetValue().utf8_string());
        double mn, ne, mx, st = 0;
        if (!(in >> mn >> ne >> mx)) {
            if (state_.onError) state_.onError("give min, neutral and max (and optionally a step), e.g. -1 0 1 0.1");
            return;
        }
        in >> st;
        state_.run([&] { core::setParameterRange(doc, id, mn, ne, mx, st); });
    } else if (chosen == 4) {
        state_.run([&] { core::removeParameter(doc, id); });
    } else if (chosen == 3) {
        wxTextEntryDialog d(this, "label | group:", "Describe parameter", wxString::FromUTF8(p->label + " | " + p->group));
        if (d.ShowModal() != wxID_OK) return;
        std::string text = d.GetValue().utf8_string();
        auto bar = text.find('|');
        auto trim = [](std::string s) {
            while (!s.empty() && s.back() == ' ') s.pop_back();
            while (!s.empty() && s.front() == ' ') s.erase(0, 1);
            return s;
        };
        state_.run([&] { core::setParameterInfo(doc, id, trim(text.substr(0, bar)), bar == std::string::npos ? "" : trim(text.substr(bar + 1))); });
    }
}

} // namespace chartoon::studio
