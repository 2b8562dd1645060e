// The studio's window: menus and shortcuts over the core's commands, the canvas and the
// docked panels, files (open, save, recent, revert, autosave and recovery) and the status bar.
#pragma once

#include "face_canvas.hpp"
#include "studio_state.hpp"

#include <wx/aui/aui.h>
#include <wx/filehistory.h>
#include <wx/frame.h>
#include <wx/timer.h>

class wxInfoBar;

namespace chartoon::studio {

class ParametersPanel;
class PropertiesPanel;
class LayersPanel;
class PalettePanel;
class ScorePanel;

class MainFrame : public wxFrame {
public:
    MainFrame(StudioState& state, const std::filesystem::path& file);
    ~MainFrame() override;

    FaceCanvas* canvas() { return canvas_; }
    ParametersPanel* parameters() { return parameters_; }
    PropertiesPanel* properties() { return properties_; }
    PalettePanel* palette() { return palette_; }
    LayersPanel* layers() { return layers_; }
    ScorePanel* score() { return score_; }
    void showScore();
    // View ▸ Panels: a pane by name ("palette", "layers", "parameters", "properties", "score").
    void showPane(const wxString& name, bool show);
    bool paneShown(const wxString& name);
    // View ▸ Reset layout: every pane where it was on the first start.
    void resetLayout();
    wxInfoBar* infoBar() { return info_; }
    wxString paneCaption(const wxString& pane) { return aui_.GetPane(pane).caption; }
    // Opens a face; problems are shown, the current document stays as it was.
    bool open(const std::filesystem::path& file);
    bool save();
    bool saveAs(const std::filesystem::path& file);
    void showError(const std::string& message);
    std::filesystem::path autosaveFile() const;
    void autosaveNow();
    std::string lastError() const { return lastError_; }
    // Asks through StudioState::ask when set (tests), otherwise with a message box.
    int askUser(const std::string& message, const std::string& title, long style);
    // Asks about unsaved changes; false when the user cancels.
    bool confirmDiscard();

private:
    void buildMenus();
    void updateTitle();
    void updateMenus();
    void onClose(wxCloseEvent& e);
    void placeInfo();
    // Docks larger than a share of this screen (left so on a bigger one) are made to fit.
    void fitLayoutToScreen();

    StudioState& state_;
    wxAuiManager aui_;
    FaceCanvas* canvas_;
    ParametersPanel* parameters_;
    PropertiesPanel* properties_;
    LayersPanel* layers_;
    PalettePanel* palette_;
    ScorePanel* score_ = nullptr;
    wxInfoBar* info_;
    wxFileHistory history_;
    wxFileHistory animationHistory_;
    wxTimer autosave_;
    std::string clipboard_;
    std::string lastError_;
    wxString defaultLayout_;
};

} // namespace chartoon::studio
