#include "layers_panel.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/face.hpp>
#include <chartoon/registry.hpp>

#include <wx/button.h>
#include <wx/checkbox.h>
#include <wx/choice.h>
#include <wx/listctrl.h>
#include <wx/sizer.h>

namespace chartoon::studio {

LayersPanel::LayersPanel(wxWindow* parent, StudioState& state) : wxPanel(parent, wxID_ANY), state_(state) {
    SetName("layers");
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    auto* bar = new wxBoxSizer(wxHORIZONTAL);
    layer_ = new wxChoice(this, wxID_ANY);
    for (int i = 0; i < 10; ++i) layer_->Append(wxString::Format("bg%d", i));
    for (int i = 0; i < 10; ++i) layer_->Append(wxString::Format("fg%d", i));
    layer_->SetSelection(10);
    hidden_ = new wxCheckBox(this, wxID_ANY, "Hide");
    locked_ = new wxCheckBox(this, wxID_ANY, "Lock");
    auto* move = new wxButton(this, wxID_ANY, "Move here", wxDefaultPosition, wxDefaultSize, wxBU_EXACTFIT);
    bar->Add(layer_, 0, wxALL, 2);
    bar->Add(hidden_, 0, wxALIGN_CENTER_VERTICAL | wxALL, 2);
    bar->Add(locked_, 0, wxALIGN_CENTER_VERTICAL | wxALL, 2);
    bar->Add(move, 0, wxALL, 2);
    list_ = new wxListCtrl(this, wxID_ANY, wxDefaultPosition, wxDefaultSize, wxLC_REPORT);
    list_->AppendColumn("Layer", wxLIST_FORMAT_LEFT, 50);
    list_->AppendColumn("Component", wxLIST_FORMAT_LEFT, 150);
    list_->AppendColumn("Type", wxLIST_FORMAT_LEFT, 100);
    sizer->Add(bar, 0, wxEXPAND);
    sizer->Add(list_, 1, wxEXPAND);
    SetSizer(sizer);
    auto syncChecks = [this] {
        const auto i = static_cast<std::size_t>(layer_->GetSelection());
        hidden_->SetValue(state_.hiddenLayers[i]);
        locked_->SetValue(state_.lockedLayers[i]);
    };
    layer_->Bind(wxEVT_CHOICE, [syncChecks](wxCommandEvent&) { syncChecks(); });
    hidden_->Bind(wxEVT_CHECKBOX, [this](wxCommandEvent&) {
        state_.hiddenLayers[static_cast<std::size_t>(layer_->GetSelection())] = hidden_->GetValue();
        state_.changed(Change::View);
    });
    locked_->Bind(wxEVT_CHECKBOX, [this](wxCommandEvent&) {
        state_.lockedLayers[static_cast<std::size_t>(layer_->GetSelection())] = locked_->GetValue();
        state_.changed(Change::View);
    });
    move->Bind(wxEVT_BUTTON, [this](wxCommandEvent&) {
        const int order = layer_->GetSelection();
        const Layer l{order < 10 ? Layer::Kind::Background : Layer::Kind::Foreground, order % 10};
        state_.run([&] { core::setLayer(state_.document(), state_.selection().ids(), l); });
    });
    list_->Bind(wxEVT_LIST_ITEM_SELECTED, [this](wxListEvent& e) {
        if (building_) return;
        const auto i = static_cast<std::size_t>(e.GetIndex());
        if (i < rows_.size()) {
            state_.selection().set({rows_[i]});
            state_.selectedPoint().reset();
            state_.changed(Change::Selection);
        }
    });
    state_.listen([this](int changes) {
        // The list shows ids, nesting, layers and drawing order: a drag (points only) leaves it.
        const core::ChangeSet* cs = state_.documentChanges();
        const bool document = (changes & static_cast<int>(Change::Document)) && (!cs || cs->structure());
        if (document) rebuild();
        else if (changes & static_cast<int>(Change::Selection)) reselect();
    });
}

void LayersPanel::reselect() {
    building_ = true;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        const long row = static_cast<long>(i);
        const bool on = state_.selection().contains(rows_[i]);
        if (on != ((list_->GetItemState(row, wxLIST_STATE_SELECTED) & wxLIST_STATE_SELECTED) != 0))
            list_->SetItemState(row, on ? wxLIST_STATE_SELECTED : 0, wxLIST_STATE_SELECTED);
    }
    building_ = false;
}

void LayersPanel::rebuild() {
    if (!state_.hasDocument()) return;
    ++rebuilds_;
    building_ = true;
    list_->DeleteAllItems();
    rows_.clear();
    const Face& face = state_.document().face();
    // Top-level components in drawing order, their parts indented below them.
    std::vector<int> tops(face.components().size());
    for (std::size_t i = 0; i < tops.size(); ++i) tops[i] = static_cast<int>(i);
    std::stable_sort(tops.begin(), tops.end(), [&](int a, int b) {
        return face.components()[static_cast<std::size_t>(a)]->layer.order() < face.components()[static_cast<std::size_t>(b)]->layer.order();
    });
    for (int t : tops)
        for (const auto& n : face.nodes()) {
            if (n.topLevel != t) continue;
            const Component& c = *n.component;
            const long row = list_->InsertItem(list_->GetItemCount(), n.depth == 0 ? wxString::FromUTF8(c.layer.toString()) : wxString());
            list_->SetItem(row, 1, wxString(' ', static_cast<std::size_t>(n.depth) * 3) + wxString::FromUTF8(c.id));
            list_->SetItem(row, 2, wxString::FromUTF8(c.type().displayName));
            if (state_.selection().contains(c.id)) list_->SetItemState(row, wxLIST_STATE_SELECTED, wxLIST_STATE_SELECTED);
            rows_.push_back(c.id);
        }
    building_ = false;
}

} // namespace chartoon::studio
