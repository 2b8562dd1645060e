#include "score_panel.hpp"

#include <chartoon/error.hpp>

#include <wx/filedlg.h>
#include <wx/msgdlg.h>
#include <wx/sizer.h>

namespace chartoon::studio {

ScorePanel::ScorePanel(wxWindow* parent, StudioState& state) : wxPanel(parent, wxID_ANY), state_(state) {
    SetName("score-panel");
    tabs_ = new wxAuiNotebook(this, wxID_ANY, wxDefaultPosition, wxDefaultSize, wxAUI_NB_TOP | wxAUI_NB_TAB_MOVE | wxAUI_NB_SCROLL_BUTTONS);
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    sizer->Add(tabs_, 1, wxEXPAND);
    SetSizer(sizer);
    tabs_->Bind(wxEVT_AUINOTEBOOK_PAGE_CLOSE, [this](wxAuiNotebookEvent& e) {
        e.Veto(); // closed here, after asking
        if (auto* c = canvas(static_cast<std::size_t>(e.GetSelection()))) close(c);
    });
    tabs_->Bind(wxEVT_AUINOTEBOOK_PAGE_CHANGED, [this](wxAuiNotebookEvent&) {
        if (auto* c = current()) preview(c->cursor());
    });
    // The face's profile gives the staves; another face (or an edit of this one) changes it.
    state_.listen([this](int changes) {
        if (!(changes & static_cast<int>(Change::Document)) || !state_.hasDocument()) return;
        for (std::size_t i = 0; i < count(); ++i) canvas(i)->setProfile(&state_.document().face().profile);
    });
}

std::size_t ScorePanel::count() const { return tabs_->GetPageCount(); }

ScoreCanvas* ScorePanel::canvas(std::size_t i) const {
    return i < count() ? static_cast<ScoreCanvas*>(tabs_->GetPage(i)) : nullptr;
}

ScoreCanvas* ScorePanel::current() const {
    const int i = tabs_->GetSelection();
    return i < 0 ? nullptr : canvas(static_cast<std::size_t>(i));
}

void ScorePanel::select(std::size_t i) {
    if (i < count()) tabs_->SetSelection(i);
}

void ScorePanel::showError(const std::string& m) {
    lastError = m;
    if (state_.onError) state_.onError(m);
}

ScoreCanvas* ScorePanel::add(core::AnimationDocument doc) {
    auto* c = new ScoreCanvas(tabs_, state_.registry(), std::move(doc));
    c->clip = &clip;
    if (state_.hasDocument()) c->setProfile(&state_.document().face().profile);
    c->onCursor = [this, c](double t) {
        if (c == current()) preview(t);
    };
    c->onChange = [this, c] { updateTab(c); };
    c->onError = [this](const std::string& m) { showError(m); };
    tabs_->AddPage(c, "", true);
    updateTab(c);
    c->fitAll();
    return c;
}

void ScorePanel::updateTab(ScoreCanvas* c) {
    const int i = tabs_->GetPageIndex(c);
    if (i < 0) return;
    const auto& f = c->document().file();
    tabs_->SetPageText(static_cast<std::size_t>(i), wxString::FromUTF8((c->document().modified() ? "\u2022 " : "") +
                                                                       (f.empty() ? std::string("untitled animation") : f.filename().string())));
}

// The face shows the animation at t: the Face Editor's canvas poses it, as in Test Mode.
void ScorePanel::preview(double t) {
    ScoreCanvas* c = current();
    if (!c || !state_.hasDocument()) return;
    const Profile& profile = state_.document().face().profile;
    ParameterValues v(profile);
    c->document().animation().valuesAt(t, v);
    if (!state_.testMode) state_.testMode = true;
    state_.setValues(v);
    state_.changed(Change::Values);
}

ScoreCanvas* ScorePanel::newAnimation() {
    AnimationFile f;
    f.animation.name = "animation";
    return add(core::AnimationDocument(std::move(f)));
}

ScoreCanvas* ScorePanel::openAnimation(const std::filesystem::path& file) {
    try {
        if (file.extension() == ".ctanim") return add(core::AnimationDocument::open(file));
        // Anything else an importer reads opens as knots, saved as a new .ctanim.
        ImportedData d = state_.registry().importFile(file);
        AnimationFile f{d.toAnimation(), d.labels, {}};
        auto* c = add(core::AnimationDocument(std::move(f)));
        return c;
    } catch (const Error& e) {
        showError(e.what());
        return nullptr;
    }
}

bool ScorePanel::save(ScoreCanvas* c) {
    if (!c) return false;
    if (c->document().file().empty()) {
        wxFileDialog d(this, "Save animation", "", "animation.ctanim", "CharToon animations (*.ctanim)|*.ctanim", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
        if (d.ShowModal() != wxID_OK) return false;
        return saveAs(c, d.GetPath().utf8_string());
    }
    return saveAs(c, c->document().file());
}

bool ScorePanel::saveAs(ScoreCanvas* c, const std::filesystem::path& file) {
    try {
        c->document().saveAs(file);
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
    updateTab(c);
    return true;
}

bool ScorePanel::close(ScoreCanvas* c) {
    if (!c) return false;
    if (c->document().modified()) {
        const auto& f = c->document().file();
        const std::string message = "The animation " + (f.empty() ? std::string("(untitled)") : f.filename().string()) + " has unsaved changes. Save them?";
        const int answer = state_.ask ? state_.ask(message, "Unsaved changes", wxYES_NO | wxCANCEL)
                                      : wxMessageBox(wxString::FromUTF8(message), "Unsaved changes", wxYES_NO | wxCANCEL | wxICON_WARNING, this);
        if (answer == wxCANCEL) return false;
        if (answer == wxYES && !save(c)) return false;
    }
    tabs_->DeletePage(static_cast<std::size_t>(tabs_->GetPageIndex(c)));
    return true;
}

bool ScorePanel::confirmDiscardAll() {
    for (std::size_t i = 0; i < count(); ++i) {
        ScoreCanvas* c = canvas(i);
        if (!c->document().modified()) continue;
        const auto& f = c->document().file();
        const std::string message = "The animation " + (f.empty() ? std::string("(untitled)") : f.filename().string()) + " has unsaved changes. Save them?";
        const int answer = state_.ask ? state_.ask(message, "Unsaved changes", wxYES_NO | wxCANCEL)
                                      : wxMessageBox(wxString::FromUTF8(message), "Unsaved changes", wxYES_NO | wxCANCEL | wxICON_WARNING, this);
        if (answer == wxCANCEL) return false;
        if (answer == wxYES && !save(c)) return false;
    }
    return true;
}

} // namespace chartoon::studio
