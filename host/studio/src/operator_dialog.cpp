#include "operator_dialog.hpp"

#include <chartoon/error.hpp>

#include <wx/checkbox.h>
#include <wx/choice.h>
#include <wx/dialog.h>
#include <wx/filepicker.h>
#include <wx/msgdlg.h>
#include <wx/sizer.h>
#include <wx/stattext.h>
#include <wx/textctrl.h>

#include <functional>
#include <vector>

namespace chartoon::studio {

std::optional<std::map<std::string, std::string>> askOperatorArguments(wxWindow* parent, const OperatorType& op) {
    if (op.arguments.empty()) return std::map<std::string, std::string>{};
    wxDialog d(parent, wxID_ANY, wxString::FromUTF8(op.displayName), wxDefaultPosition, wxDefaultSize, wxDEFAULT_DIALOG_STYLE | wxRESIZE_BORDER);
    d.SetName("operator-" + op.id);
    auto* top = new wxBoxSizer(wxVERTICAL);
    auto* about = new wxStaticText(&d, wxID_ANY, wxString::FromUTF8(op.description));
    about->Wrap(420);
    top->Add(about, 0, wxALL, 10);
    auto* grid = new wxFlexGridSizer(2, 6, 10);
    grid->AddGrowableCol(1);
    // Each field reads itself back as text, as the schema's strings are.
    std::vector<std::pair<std::string, std::function<std::string()>>> fields;
    for (const auto& a : op.arguments) {
        grid->Add(new wxStaticText(&d, wxID_ANY, wxString::FromUTF8(a.label.empty() ? a.key : a.label)), 0, wxALIGN_CENTER_VERTICAL);
        wxWindow* field = nullptr;
        using K = OperatorArgument::Kind;
        if (a.kind == K::Boolean) {
            auto* c = new wxCheckBox(&d, wxID_ANY, "");
            c->SetValue(a.defaultValue == "true");
            fields.push_back({a.key, [c] { return std::string(c->GetValue() ? "true" : "false"); }});
            field = c;
        } else if (a.kind == K::Choice) {
            auto* c = new wxChoice(&d, wxID_ANY);
            for (const auto& ch : a.choices) c->Append(wxString::FromUTF8(ch));
            c->SetStringSelection(wxString::FromUTF8(a.defaultValue));
            if (c->GetSelection() == wxNOT_FOUND && !a.choices.empty()) c->SetSelection(0);
            fields.push_back({a.key, [c] { return c->GetStringSelection().utf8_string(); }});
            field = c;
        } else if (a.kind == K::File) {
            auto* c = new wxFilePickerCtrl(&d, wxID_ANY, wxString::FromUTF8(a.defaultValue));
            fields.push_back({a.key, [c] { return c->GetPath().utf8_string(); }});
            field = c;
        } else {
            auto* c = new wxTextCtrl(&d, wxID_ANY, wxString::FromUTF8(a.defaultValue));
            c->SetName(a.key);
            fields.push_back({a.key, [c] { return c->GetValue().utf8_string(); }});
            field = c;
        }
        field->SetToolTip(wxString::FromUTF8(a.description));
        grid->Add(field, 1, wxEXPAND);
    }
    top->Add(grid, 1, wxEXPAND | wxLEFT | wxRIGHT, 10);
    top->Add(d.CreateSeparatedButtonSizer(wxOK | wxCANCEL), 0, wxEXPAND | wxALL, 10);
    d.SetSizerAndFit(top);
    // Asked again until the arguments pass the schema's checks, saying what is wrong.
    while (d.ShowModal() == wxID_OK) {
        std::map<std::string, std::string> args;
        for (const auto& [key, read] : fields) {
            const std::string v = read();
            if (!v.empty()) args[key] = v;
        }
        try {
            checkOperatorArguments(op, args);
            return args;
        } catch (const Error& e) {
            wxMessageBox(wxString::FromUTF8(e.what()), wxString::FromUTF8(op.displayName), wxOK | wxICON_WARNING, &d);
        }
    }
    return std::nullopt;
}

} // namespace chartoon::studio
