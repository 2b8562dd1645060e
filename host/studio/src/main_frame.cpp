#include "main_frame.hpp"

#include "autosave_path.hpp"
#include "layers_panel.hpp"
#include "palette_panel.hpp"
#include "parameters_panel.hpp"
#include "properties_panel.hpp"
#include "score_panel.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/xml.hpp>

#include <wx/config.h>
#include <wx/display.h>
#include <wx/dnd.h>
#include <wx/filedlg.h>
#include <wx/infobar.h>
#include <wx/menu.h>
#include <wx/msgdlg.h>
#include <wx/statusbr.h>
#include <wx/textdlg.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <unistd.h>

namespace chartoon::studio {

namespace {

enum Id {
    IdRevert = wxID_HIGHEST + 500,
    IdSavePart,
    IdDuplicate,
    IdGroup,
    IdUngroup,
    IdFlipH,
    IdFlipV,
    IdZoomIn,
    IdZoomOut,
    IdFit,
    IdGrid,
    IdSnap,
    IdRanges,
    IdSkeletons,
    IdKinds,
    IdToolSelect,
    IdToolPolygon,
    IdToolPolyline,
    IdTestMode,
    IdResetNeutral,
    IdPlugins,
    IdAnimNew,
    IdAnimOpen,
    IdAnimSave,
    IdAnimSaveAs,
    IdAnimClose,
    IdStavesTaller,
    IdStavesShorter,
    IdAnimUndo,
    IdAnimRedo,
    IdPanePalette, // View ▸ Panels, in panes() order
    IdPaneLayers,
    IdPaneParameters,
    IdPaneProperties,
    IdPaneScore,
    IdResetLayout,
    IdAnimRecent, // and the 8 after it
};

// The panes View ▸ Panels brings back, with their menu entries.
const std::vector<std::pair<const char*, const char*>>& panes() {
    static const std::vector<std::pair<const char*, const char*>> p{
        {"palette", "&Components"}, {"layers", "&Layers"}, {"parameters", "&Parameters"}, {"properties", "P&roperties"}, {"score", "&Animation Editor"}};
    return p;
}

// Palette items dropped on the canvas are inserted where they land.
class CanvasDrop : public wxTextDropTarget {
public:
    CanvasDrop(FaceCanvas* c, PalettePanel* p) : canvas_(c), palette_(p) {}
    bool OnDropText(wxCoord x, wxCoord y, const wxString& text) override {
        return palette_->insert(text.utf8_string(), canvas_->toDrawing({x, y}), canvas_);
    }

private:
    FaceCanvas* canvas_;
    PalettePanel* palette_;
};

} // namespace

MainFrame::MainFrame(StudioState& state, const std::filesystem::path& file)
    : wxFrame(nullptr, wxID_ANY, "CharToon Studio", wxDefaultPosition, wxSize(1280, 800)), state_(state),
      animationHistory_(9, IdAnimRecent), autosave_(this) {
    SetName("chartoon-studio");
    aui_.SetManagedWindow(this);
    auto* centre = new wxPanel(this);
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    canvas_ = new FaceCanvas(centre, state_);
    // The info bar lies over the canvas's top, outside the sizer: shown or dismissed, it does
    // not move the drawing under the pointer.
    info_ = new wxInfoBar(centre);
    sizer->Add(canvas_, 1, wxEXPAND);
    centre->SetSizer(sizer);
    centre->Bind(wxEVT_SIZE, [this](wxSizeEvent& e) {
        placeInfo();
        e.Skip();
    });
    parameters_ = new ParametersPanel(this, state_);
    properties_ = new PropertiesPanel(this, state_);
    layers_ = new LayersPanel(this, state_);
    palette_ = new PalettePanel(this, state_);
    score_ = new ScorePanel(this, state_);
    aui_.AddPane(centre, wxAuiPaneInfo().Name("canvas").CenterPane());
    aui_.AddPane(palette_, wxAuiPaneInfo().Name("palette").Caption("Components").Left().BestSize(300, 400).MinSize(240, 200));
    aui_.AddPane(layers_, wxAuiPaneInfo().Name("layers").Caption("Layers").Left().BestSize(300, 300));
    aui_.AddPane(parameters_, wxAuiPaneInfo().Name("parameters").Caption("Parameters: at neutral (a slider starts Test Mode)").Right().BestSize(340, 400));
    aui_.AddPane(properties_, wxAuiPaneInfo().Name("properties").Caption("Properties").Right().BestSize(340, 300));
    aui_.AddPane(score_, wxAuiPaneInfo().Name("score").Caption("Animation Editor: the score").Bottom().BestSize(900, 320).MinSize(300, 220).Hide());
    defaultLayout_ = aui_.SavePerspective();
    // The panes as the user left them last time (the score's height among them), brought onto
    // this screen if it was left on a bigger one.
    wxString perspective;
    if (wxConfig::Get()->Read("/layout/perspective", &perspective) && !perspective.empty()) aui_.LoadPerspective(perspective, false);
    fitLayoutToScreen();
    aui_.Update();
    canvas_->SetDropTarget(new CanvasDrop(canvas_, palette_));

    CreateStatusBar(3);
    const int widths[] = {300, -1, 160};
    GetStatusBar()->SetStatusWidths(3, widths);
    canvas_->onPointer = [this](Point p) { SetStatusText(wxString::Format("x %.1f  y %.1f", p.x, p.y), 0); };
    score_->onPointer = [this](const std::string& t) { SetStatusText(wxString::FromUTF8(t), 0); };
    score_->onStatus = [this](const std::string& m) {
        info_->Dismiss(); // an earlier problem is not this one's
        SetStatusText(wxString::FromUTF8(m), 1);
    };
    score_->onDocumentChange = [this] { updateMenus(); };
    // An edit that worked: a problem shown before is past.
    score_->onEdit = [this] { info_->Dismiss(); };
    state_.onError = [this](const std::string& m) { showError(m); };
    state_.listen([this](int) {
        updateTitle();
        updateMenus();
        std::string sel;
        for (const auto& id : state_.selection().ids()) sel += (sel.empty() ? "" : ", ") + id;
        if (auto pt = state_.selectedPoint()) {
            // In Test Mode a control point is grabbed without selecting its component: name it.
            std::string name = "point " + std::to_string(pt->index);
            if (const Component* c = state_.hasDocument() ? state_.document().face().find(pt->component) : nullptr;
                c && pt->index < c->points.size() && !c->points[pt->index].id.empty())
                name += " (" + c->points[pt->index].id + ")";
            sel = (state_.selection().contains(pt->component) ? sel : pt->component) + "  · " + name;
        }
        SetStatusText(wxString::FromUTF8(sel.empty() ? "nothing selected" : sel), 1);
        SetStatusText(state_.testMode ? "Test Mode" : (canvas_->tool() == FaceCanvas::Tool::Select ? "Edit" : "Drawing"), 2);
        // The Parameters panel says whether its sliders pose the face.
        wxAuiPaneInfo& pane = aui_.GetPane("parameters");
        const wxString caption = state_.testMode ? "Parameters: Test Mode (the sliders pose the face)" : "Parameters: at neutral (a slider starts Test Mode)";
        if (pane.IsOk() && pane.caption != caption) {
            pane.Caption(caption);
            aui_.Update();
        }
    });
    buildMenus();
    history_.Load(*wxConfig::Get());
    wxConfig::Get()->SetPath("/animations");
    animationHistory_.Load(*wxConfig::Get());
    wxConfig::Get()->SetPath("/");
    Bind(wxEVT_CLOSE_WINDOW, &MainFrame::onClose, this);
    Bind(wxEVT_TIMER, [this](wxTimerEvent&) { autosaveNow(); });
    autosave_.Start(30000);
    open(file);
}

MainFrame::~MainFrame() {
    history_.Save(*wxConfig::Get());
    wxConfig::Get()->Write("/layout/perspective", aui_.SavePerspective());
    wxConfig::Get()->SetPath("/animations");
    animationHistory_.Save(*wxConfig::Get());
    wxConfig::Get()->SetPath("/");
    aui_.UnInit();
}

void MainFrame::showError(const std::string& message) {
    lastError_ = message;
    info_->ShowMessage(wxString::FromUTF8(message), wxICON_WARNING);
    placeInfo();
}

void MainFrame::placeInfo() {
    if (!info_ || !info_->IsShown()) return;
    wxWindow* centre = info_->GetParent();
    // As tall as its text needs at the canvas's width, so that a long message is not cut.
    const int width = centre->GetClientSize().x;
    const int height = std::min(info_->GetBestHeight(width), std::max(40, centre->GetClientSize().y / 2));
    info_->SetSize(0, 0, width, height);
    info_->Raise();
}

void MainFrame::resetLayout() {
    aui_.LoadPerspective(defaultLayout_, false);
    // The first start's layout hides the score until it is wanted: an animation open wants it.
    if (score_ && score_->count() > 0) aui_.GetPane("score").Show();
    // A layout keeps captions too: the Parameters panel's says the mode the studio is in now.
    aui_.GetPane("parameters").Caption(state_.testMode ? "Parameters: Test Mode (the sliders pose the face)" : "Parameters: at neutral (a slider starts Test Mode)");
    aui_.Update();
}

void MainFrame::fitLayoutToScreen() {
    const wxRect screen = wxDisplay(static_cast<unsigned>(std::max(0, wxDisplay::GetFromWindow(this)))).GetClientArea();
    wxAuiPaneInfoArray& all = aui_.GetAllPanes();
    for (std::size_t i = 0; i < all.GetCount(); ++i) {
        wxAuiPaneInfo& p = all.Item(i);
        // A pane left floating beyond this screen's edges comes back to its dock.
        if (p.IsFloating() && !screen.Contains(wxRect(p.floating_pos, wxSize(std::max(1, std::min(p.floating_size.x, 60)), 20)))) p.Dock();
    }
    // Docks no bigger than a share of this screen: a score a third of its height, side panels
    // a quarter of its width each (they were sized on the screen they were left on).
    wxString layout = aui_.SavePerspective();
    bool changed = false;
    wxString out;
    for (const wxString& part : wxSplit(layout, '|')) {
        wxString piece = part;
        if (part.StartsWith("dock_size(")) {
            const int close = part.Find(')');
            long dir = 0, size = 0;
            part.Mid(10, 1).ToLong(&dir);
            part.Mid(close + 2).ToLong(&size);
            const long most = dir == wxAUI_DOCK_BOTTOM || dir == wxAUI_DOCK_TOP ? screen.height / 3 : screen.width / 4;
            if (size > most) {
                piece = part.Left(close + 2) + wxString::Format("%ld", most);
                changed = true;
            }
        }
        out += (out.empty() ? "" : "|") + piece;
    }
    if (changed) aui_.LoadPerspective(out, false);
}

std::filesystem::path MainFrame::autosaveFile() const { return autosavePath(state_.document().file(), ".ctface"); }

void MainFrame::autosaveNow() {
    if (!state_.hasDocument() || !state_.document().modified()) return;
    try {
        std::filesystem::create_directories(autosaveFile().parent_path());
        saveFace(state_.document().face(), autosaveFile());
    } catch (const std::exception& e) {
        SetStatusText(wxString::FromUTF8(std::string("autosave failed: ") + e.what()), 1);
    }
}

namespace {

// A new face is white, as the canvas shows it: exported over nothing it would be drawn over
// black in a video, which has no transparency. A designer who wants none says so (Properties).
Face newFace() {
    Face f;
    f.background = Colour{255, 255, 255, 255};
    return f;
}

} // namespace

bool MainFrame::open(const std::filesystem::path& file) {
    Diagnostics warnings;
    try {
        core::Document doc = file.empty() ? core::Document(newFace()) : core::Document::open(file, state_.registry(), &warnings);
        state_.setDocument(std::move(doc));
    } catch (const Error& e) {
        showError(e.what());
        if (!state_.hasDocument()) state_.setDocument(core::Document(newFace()));
        return false;
    }
    if (!file.empty()) history_.AddFileToHistory(wxString::FromUTF8(std::filesystem::absolute(file).string()));
    // Opened, with something to say (a missing image is drawn as a placeholder until its
    // file is set again in the properties).
    if (!warnings.warnings().empty()) {
        std::string text = "Opened, with warnings:";
        for (const auto& w : warnings.warnings()) text += std::string("\n") + w.what();
        showError(text);
    }
    // A newer autosave of this face means the last session ended without saving.
    std::error_code ec;
    const auto auto_ = autosaveFile();
    if (!file.empty() && std::filesystem::exists(auto_, ec) && std::filesystem::last_write_time(auto_, ec) > std::filesystem::last_write_time(file, ec)) {
        const int answer = askUser("An autosaved copy of this face is newer than the file: the last session may have ended "
                                   "without saving.\n\nRecover it? (No keeps the autosave until you save or close.)",
                                   "Recover", wxYES_NO | wxICON_QUESTION);
        if (answer == wxYES) {
            try {
                core::Document recovered(loadFace(auto_, state_.registry()), file);
                // Unsaved until saved: closing asks, and the autosave stays until then.
                recovered.markUnsaved();
                state_.setDocument(std::move(recovered));
                showError("Recovered the autosaved copy; save to keep it.");
            } catch (const Error& e) {
                showError(e.what());
            }
        }
    }
    canvas_->fit();
    return true;
}

bool MainFrame::save() {
    if (state_.document().file().empty()) {
        wxFileDialog d(this, "Save face", "", "face.ctface", "CharToon faces (*.ctface)|*.ctface", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
        if (d.ShowModal() != wxID_OK) return false;
        return saveAs(d.GetPath().utf8_string());
    }
    return saveAs(state_.document().file());
}

bool MainFrame::saveAs(const std::filesystem::path& file) {
    const auto previousAutosave = autosaveFile(); // named after the file it was saved as before
    try {
        state_.document().saveAs(file);
    } catch (const Error& e) {
        showError(e.what());
        return false;
    }
    std::error_code ec;
    std::filesystem::remove(previousAutosave, ec);
    std::filesystem::remove(autosaveFile(), ec);
    history_.AddFileToHistory(wxString::FromUTF8(std::filesystem::absolute(file).string()));
    state_.changed(Change::View);
    return true;
}

int MainFrame::askUser(const std::string& message, const std::string& title, long style) {
    if (state_.ask) return state_.ask(message, title, style);
    return wxMessageBox(wxString::FromUTF8(message), wxString::FromUTF8(title), style, this);
}

bool MainFrame::confirmDiscard() {
    if (!state_.hasDocument() || !state_.document().modified()) return true;
    const int answer = askUser("The face has unsaved changes. Save them?", "Unsaved changes", wxYES_NO | wxCANCEL | wxICON_WARNING);
    if (answer == wxCANCEL) return false;
    if (answer == wxYES) return save();
    // Discarded on purpose: the autosave of those changes goes too.
    std::error_code ec;
    std::filesystem::remove(autosaveFile(), ec);
    return true;
}

void MainFrame::showScore() { showPane("score", true); }

void MainFrame::showPane(const wxString& name, bool show) {
    wxAuiPaneInfo& pane = aui_.GetPane(name);
    if (!pane.IsOk() || pane.IsShown() == show) return;
    pane.Show(show);
    aui_.Update();
}

bool MainFrame::paneShown(const wxString& name) { return aui_.GetPane(name).IsShown(); }

void MainFrame::onClose(wxCloseEvent& e) {
    if (e.CanVeto() && (!confirmDiscard() || !score_->confirmDiscardAll())) {
        e.Veto();
        return;
    }
    std::error_code ec;
    if (state_.hasDocument() && !state_.document().modified()) std::filesystem::remove(autosaveFile(), ec);
    e.Skip();
}

void MainFrame::updateTitle() {
    if (!state_.hasDocument()) return;
    const auto& f = state_.document().file();
    SetTitle(wxString::FromUTF8((state_.document().modified() ? "• " : "") + (f.empty() ? std::string("untitled") : f.filename().string()) +
                                " — CharToon Studio"));
}

void MainFrame::updateMenus() {
    wxMenuBar* bar = GetMenuBar();
    if (!bar || !state_.hasDocument()) return;
    auto& h = state_.document().history();
    bar->SetLabel(wxID_UNDO, wxString::FromUTF8(h.canUndo() ? "Undo " + h.undoDescription() : std::string("Undo")) + "\tCtrl+Z");
    bar->SetLabel(wxID_REDO, wxString::FromUTF8(h.canRedo() ? "Redo " + h.redoDescription() : std::string("Redo")) + "\tCtrl+Shift+Z");
    bar->Enable(wxID_UNDO, h.canUndo());
    bar->Enable(wxID_REDO, h.canRedo());
    bar->Check(IdTestMode, state_.testMode);
    // The score's undo names its step, as the face's does.
    ScoreCanvas* c = score_ ? score_->current() : nullptr;
    const bool canUndo = c && c->document().canUndo(), canRedo = c && c->document().canRedo();
    bar->SetLabel(IdAnimUndo, wxString::FromUTF8(canUndo ? "&Undo " + c->document().undoDescription() + " (Ctrl+Z in the score)" : std::string("&Undo in the score")));
    bar->SetLabel(IdAnimRedo, wxString::FromUTF8(canRedo ? "&Redo " + c->document().redoDescription() + " (Ctrl+Shift+Z in the score)" : std::string("&Redo in the score")));
    bar->Enable(IdAnimUndo, canUndo);
    bar->Enable(IdAnimRedo, canRedo);
}

void MainFrame::buildMenus() {
    auto* file = new wxMenu;
    file->Append(wxID_NEW, "&New\tCtrl+N");
    file->Append(wxID_OPEN, wxString::FromUTF8("&Open…\tCtrl+O"));
    auto* recent = new wxMenu;
    file->AppendSubMenu(recent, "Open &recent");
    history_.UseMenu(recent);
    file->Append(wxID_SAVE, "&Save\tCtrl+S");
    file->Append(wxID_SAVEAS, wxString::FromUTF8("Save &as…\tCtrl+Shift+S"));
    file->Append(IdRevert, "&Revert to saved");
    file->AppendSeparator();
    file->Append(IdSavePart, wxString::FromUTF8("Save selection as a &part…"));
    file->AppendSeparator();
    file->Append(wxID_EXIT, "&Quit\tCtrl+Q");
    auto* edit = new wxMenu;
    edit->Append(wxID_UNDO, "Undo\tCtrl+Z");
    edit->Append(wxID_REDO, "Redo\tCtrl+Shift+Z");
    edit->AppendSeparator();
    edit->Append(wxID_CUT, "Cu&t\tCtrl+X");
    edit->Append(wxID_COPY, "&Copy\tCtrl+C");
    edit->Append(wxID_PASTE, "&Paste\tCtrl+V");
    edit->Append(IdDuplicate, "&Duplicate\tCtrl+D");
    edit->Append(wxID_DELETE, "De&lete\tDel");
    edit->AppendSeparator();
    edit->Append(IdGroup, "&Group\tCtrl+G");
    edit->Append(IdUngroup, "&Ungroup\tCtrl+Shift+G");
    edit->Append(IdFlipH, "Flip &left-right\tCtrl+H");
    edit->Append(IdFlipV, "Flip upside &down\tCtrl+Shift+H");
    auto* view = new wxMenu;
    view->Append(IdZoomIn, "Zoom &in\tCtrl+=");
    view->Append(IdZoomOut, "Zoom &out\tCtrl+-");
    view->Append(IdFit, "&Fit\tCtrl+0");
    view->AppendSeparator();
    view->AppendCheckItem(IdGrid, "&Grid\tCtrl+'");
    view->AppendCheckItem(IdSnap, "&Snap to grid\tCtrl+Shift+'");
    view->AppendCheckItem(IdRanges, "Show &ranges")->Check(true);
    view->AppendCheckItem(IdSkeletons, "Show s&keletons")->Check(true);
    view->AppendCheckItem(IdKinds, "Show &point kinds")->Check(true);
    view->AppendSeparator();
    auto* panels = new wxMenu;
    for (std::size_t i = 0; i < panes().size(); ++i) panels->AppendCheckItem(IdPanePalette + static_cast<int>(i), panes()[i].second);
    view->AppendSubMenu(panels, "&Panels");
    view->Append(IdResetLayout, "&Reset layout");
    auto* tools = new wxMenu;
    tools->Append(IdToolSelect, "&Select\tEsc");
    tools->Append(IdToolPolygon, "Draw a &polygon (click points, double-click to end)\tP");
    tools->Append(IdToolPolyline, "Draw a poly&line\tL");
    tools->AppendSeparator();
    tools->AppendCheckItem(IdTestMode, "&Test Mode\tCtrl+T");
    tools->Append(IdResetNeutral, "&Reset to neutral\tCtrl+R");
    auto* anim = new wxMenu;
    anim->Append(IdAnimNew, "&New animation\tCtrl+Alt+N");
    anim->Append(IdAnimOpen, wxString::FromUTF8("&Open animation…\tCtrl+Alt+O"));
    auto* recentAnimations = new wxMenu;
    anim->AppendSubMenu(recentAnimations, "Open &recent animation");
    animationHistory_.UseMenu(recentAnimations);
    anim->Append(IdAnimSave, "&Save animation\tCtrl+Alt+S");
    anim->Append(IdAnimSaveAs, wxString::FromUTF8("Save animation &as…"));
    anim->Append(IdAnimClose, "&Close animation");
    anim->AppendSeparator();
    // Also Ctrl+↑ and Ctrl+↓ (or Ctrl+Shift+wheel) in the score, which takes them there.
    anim->Append(IdStavesTaller, wxString::FromUTF8("&Taller staves (Ctrl+\u2191 in the score)"));
    anim->Append(IdStavesShorter, wxString::FromUTF8("S&horter staves (Ctrl+\u2193 in the score)"));
    anim->AppendSeparator();
    anim->Append(IdAnimUndo, "&Undo in the score (Ctrl+Z there)");
    anim->Append(IdAnimRedo, "&Redo in the score (Ctrl+Shift+Z there)");
    auto* help = new wxMenu;
    help->Append(IdPlugins, wxString::FromUTF8("&Plugins…"));
    auto* bar = new wxMenuBar;
    bar->Append(file, "&File");
    bar->Append(edit, "&Edit");
    bar->Append(view, "&View");
    bar->Append(tools, "&Tools");
    bar->Append(anim, "&Animation");
    bar->Append(help, "&Help");
    SetMenuBar(bar);

    auto on = [this](int id, std::function<void()> fn) { Bind(wxEVT_MENU, [fn](wxCommandEvent&) { fn(); }, id); };
    auto& s = state_;
    on(wxID_NEW, [this] {
        if (confirmDiscard()) open({});
    });
    on(wxID_OPEN, [this] {
        if (!confirmDiscard()) return;
        wxFileDialog d(this, "Open face", "", "", "CharToon faces (*.ctface)|*.ctface", wxFD_OPEN | wxFD_FILE_MUST_EXIST);
        if (d.ShowModal() == wxID_OK) open(d.GetPath().utf8_string());
    });
    Bind(wxEVT_MENU, [this](wxCommandEvent& e) {
        const wxString f = history_.GetHistoryFile(static_cast<size_t>(e.GetId() - wxID_FILE1));
        if (confirmDiscard()) open(f.utf8_string());
    }, wxID_FILE1, wxID_FILE9);
    on(wxID_SAVE, [this] { save(); });
    on(wxID_SAVEAS, [this] {
        wxFileDialog d(this, "Save face as", "", "face.ctface", "CharToon faces (*.ctface)|*.ctface", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
        if (d.ShowModal() == wxID_OK) saveAs(d.GetPath().utf8_string());
    });
    on(IdRevert, [this] {
        const auto f = state_.document().file();
        if (!f.empty() && askUser("Throw away every change since the last save?", "Revert", wxYES_NO) == wxYES) open(f);
    });
    on(IdSavePart, [this, &s] {
        if (s.selection().empty()) return showError("Select what the part is made of first.");
        wxTextEntryDialog d(this, "Name of the part (it goes into your library):", "Save as part", "my part");
        if (d.ShowModal() != wxID_OK) return;
        try {
            auto saved = s.library().saveToUser(makePart(s.document().face(), s.selection().ids(), d.GetValue().utf8_string()));
            s.library().scan(s.registry());
            palette_->rebuild();
            SetStatusText(wxString::FromUTF8("saved " + saved.string()), 1);
        } catch (const Error& e) {
            showError(e.what());
        }
    });
    on(wxID_EXIT, [this] { Close(); });
    on(wxID_UNDO, [&s] {
        s.document().undo();
        s.changed(Change::Document | Change::Selection);
    });
    on(wxID_REDO, [&s] {
        s.document().redo();
        s.changed(Change::Document | Change::Selection);
    });
    on(wxID_COPY, [this, &s] { s.run([&] { clipboard_ = core::copyComponents(s.document(), s.selection().ids()); }); });
    on(wxID_CUT, [this, &s] { s.run([&] { core::cutComponents(s.document(), s.selection().ids(), clipboard_); }); });
    on(wxID_PASTE, [this, &s] {
        if (clipboard_.empty()) return;
        s.run([&] { s.selection().set(core::pasteComponents(s.document(), clipboard_, {10, 10}, s.registry())); });
    });
    on(IdDuplicate, [&s] { s.run([&] { s.selection().set(core::duplicateComponents(s.document(), s.selection().ids(), {10, 10}, s.registry())); }); });
    on(wxID_DELETE, [&s] {
        if (auto pt = s.selectedPoint()) s.run([&] { core::deletePoint(s.document(), pt->component, pt->index); });
        else s.run([&] { core::removeComponents(s.document(), s.selection().ids()); });
    });
    on(IdGroup, [&s] { s.run([&] { s.selection().set({core::group(s.document(), s.selection().ids(), "group", s.registry())}); }); });
    on(IdUngroup, [&s] {
        if (s.selection().ids().size() == 1) s.run([&] { s.selection().set(core::ungroup(s.document(), s.selection().ids().front())); });
    });
    on(IdFlipH, [&s] { s.run([&] { core::flipComponents(s.document(), s.selection().ids(), true); }); });
    on(IdFlipV, [&s] { s.run([&] { core::flipComponents(s.document(), s.selection().ids(), false); }); });
    on(IdZoomIn, [this] { canvas_->zoomBy(1.25); });
    on(IdZoomOut, [this] { canvas_->zoomBy(0.8); });
    on(IdFit, [this] { canvas_->fit(); });
    for (std::size_t i = 0; i < panes().size(); ++i)
        on(IdPanePalette + static_cast<int>(i), [this, i] { showPane(panes()[i].first, !aui_.GetPane(panes()[i].first).IsShown()); });
    on(IdResetLayout, [this] { resetLayout(); });
    // The Panels entries are ticked for the panes shown, however they were closed.
    Bind(wxEVT_MENU_OPEN, [this](wxMenuEvent& e) {
        if (wxMenuBar* menus = GetMenuBar())
            for (std::size_t i = 0; i < panes().size(); ++i) menus->Check(IdPanePalette + static_cast<int>(i), aui_.GetPane(panes()[i].first).IsShown());
        e.Skip();
    });
    on(IdGrid, [this] { canvas_->overlay().grid = GetMenuBar()->IsChecked(IdGrid); canvas_->Refresh(); });
    on(IdSnap, [this] { canvas_->snap = GetMenuBar()->IsChecked(IdSnap); });
    on(IdRanges, [this] { canvas_->overlay().ranges = GetMenuBar()->IsChecked(IdRanges); canvas_->Refresh(); });
    on(IdSkeletons, [this] { canvas_->overlay().skeletons = GetMenuBar()->IsChecked(IdSkeletons); canvas_->Refresh(); });
    on(IdKinds, [this] { canvas_->overlay().pointKinds = GetMenuBar()->IsChecked(IdKinds); canvas_->Refresh(); });
    on(IdToolSelect, [this] { canvas_->setTool(FaceCanvas::Tool::Select); });
    on(IdToolPolygon, [this] { canvas_->setTool(FaceCanvas::Tool::Polygon); });
    on(IdToolPolyline, [this] { canvas_->setTool(FaceCanvas::Tool::Polyline); });
    on(IdTestMode, [this, &s] { s.setTestMode(GetMenuBar()->IsChecked(IdTestMode)); });
    on(IdResetNeutral, [&s] { s.resetValues(); });
    on(IdAnimNew, [this] {
        showScore();
        score_->newAnimation()->SetFocus();
    });
    on(IdAnimOpen, [this] {
        wxFileDialog d(this, "Open animation", "", "", "Animations (*.ctanim)|*.ctanim|Anything CharToon imports|*", wxFD_OPEN | wxFD_FILE_MUST_EXIST);
        if (d.ShowModal() != wxID_OK) return;
        showScore();
        if (auto* c = score_->openAnimation(d.GetPath().utf8_string())) {
            animationHistory_.AddFileToHistory(d.GetPath());
            c->SetFocus();
        }
    });
    Bind(wxEVT_MENU, [this](wxCommandEvent& e) {
        const wxString f = animationHistory_.GetHistoryFile(static_cast<size_t>(e.GetId() - IdAnimRecent));
        showScore();
        if (auto* c = score_->openAnimation(f.utf8_string())) c->SetFocus();
        else animationHistory_.RemoveFileFromHistory(static_cast<size_t>(e.GetId() - IdAnimRecent));
    }, IdAnimRecent, IdAnimRecent + 8);
    on(IdAnimSave, [this] { score_->save(score_->current()); });
    on(IdAnimSaveAs, [this] {
        if (!score_->current()) return;
        wxFileDialog d(this, "Save animation as", "", "animation.ctanim", "CharToon animations (*.ctanim)|*.ctanim", wxFD_SAVE | wxFD_OVERWRITE_PROMPT);
        if (d.ShowModal() == wxID_OK && score_->saveAs(score_->current(), d.GetPath().utf8_string())) animationHistory_.AddFileToHistory(d.GetPath());
    });
    on(IdAnimClose, [this] { score_->close(score_->current()); });
    for (const auto& [id, by] : {std::pair{IdStavesTaller, 1.25}, std::pair{IdStavesShorter, 0.8}})
        on(id, [this, factor = by] {
            if (auto* c = score_->current()) c->zoomValues(factor);
        });
    on(IdAnimUndo, [this] {
        if (auto* c = score_->current()) c->undo();
    });
    on(IdAnimRedo, [this] {
        if (auto* c = score_->current()) c->redo();
    });
    on(IdPlugins, [this, &s] {
        std::string text;
        for (const auto& p : s.registry().loadedPlugins()) {
            text += p.id + " " + p.version + "\n";
            for (const auto& t : p.types) text += "    " + t + "\n";
            for (const auto& o : p.operators) text += "    operator " + o + "\n";
        }
        for (const auto& r : s.registry().rejectedPlugins()) text += "REFUSED " + r.file + ": " + r.reason + "\n";
        wxMessageBox(wxString::FromUTF8(text), "Plugins", wxOK, this);
    });
}

} // namespace chartoon::studio
