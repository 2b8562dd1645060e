// The Animation Editor's pane of the studio: the open animations as tabs, each a score with its
// own undo history, sharing one clip; moving a score's cursor poses the face in the Face
// Editor's canvas (docs/animation-editor.md, "In the studio").
#pragma once

#include "score_canvas.hpp"
#include "studio_state.hpp"

#include <wx/aui/auibook.h>
#include <wx/panel.h>

#include <filesystem>

namespace chartoon::studio {

class ScorePanel : public wxPanel {
public:
    ScorePanel(wxWindow* parent, StudioState& state);

    std::size_t count() const;
    ScoreCanvas* canvas(std::size_t i) const;
    ScoreCanvas* current() const; // nullptr when none is open
    void select(std::size_t i);

    ScoreCanvas* newAnimation();
    // Opens an animation (or a movie script, or any file an importer reads, as knots);
    // problems are shown and nothing opens.
    ScoreCanvas* openAnimation(const std::filesystem::path& file);
    bool save(ScoreCanvas* c);
    bool saveAs(ScoreCanvas* c, const std::filesystem::path& file);
    // Asks about unsaved changes first; false when the user cancels.
    bool close(ScoreCanvas* c);
    bool confirmDiscardAll();

    Animation clip; // what Copy and Cut put, for any tab to paste
    std::string lastError;

private:
    ScoreCanvas* add(core::AnimationDocument doc);
    void updateTab(ScoreCanvas* c);
    void preview(double t);
    void showError(const std::string& m);

    StudioState& state_;
    wxAuiNotebook* tabs_;
};

} // namespace chartoon::studio
