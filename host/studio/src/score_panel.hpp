// The Animation Editor's pane of the studio: the open animations as tabs, each a score with its
// own undo history, sharing one clip; moving a score's cursor poses the face in the Face
// Editor's canvas (docs/animation-editor.md, "In the studio").
#pragma once

#include "score_canvas.hpp"
#include "studio_state.hpp"

#include <chartoon/core/lipsync.hpp>
#include <chartoon/player/playback_clock.hpp>

#include <wx/aui/auibook.h>
#include <wx/panel.h>
#include <wx/timer.h>

#include <filesystem>
#include <optional>
#include <map>
#include <memory>
#include <vector>

class wxButton;
class wxCheckBox;
class wxChoice;
class wxStaticText;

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

    // Playing the current animation in real time in the Face Editor's canvas, the sound heard
    // (the clock follows it), from the cursor or through the slice, looping or not, at ½×, 1× or 2×.
    void play(bool sliceOnly = false);
    void pause();
    bool playing() const;
    void setLoop(bool on);
    void setRate(double rate); // 0.5, 1 or 2
    // Whether the current sound plays (false: no output device; time is kept on the wall clock).
    bool soundHeard() const;
    // Plays a grain of the sound at t (scrubbing), when not playing.
    void grain(double t);

    // The current animation's sound (empty: none), label files in and out, exports.
    bool setSound(const std::filesystem::path& file);
    bool importLabels(const std::filesystem::path& file);
    // The mouth's motion from a label track of shapes or phonemes (the "mouth" track of a
    // lip-sync file by default), one undoable step; false (and said) when it cannot.
    bool lipsync(std::optional<std::size_t> track = std::nullopt);
    // The mouth's motion from the animation's sound: its phonemes recognised (aligned to the
    // transcript when one is given), kept as the tracks "phonemes" and "mouth", and spoken —
    // one undoable step. A progress dialog while it listens, unless quiet.
    bool lipsyncFromSound(const std::string& transcript = {}, bool quiet = false);

    // What to do when the repertoire's mouth shapes fit no part of the face: add their
    // parameters to the face (the user then attaches the mouth's points to them), or take a
    // map of the shapes onto the face's own parameters (docs/lipsync.md). Replaceable for tests.
    enum class MouthChoice { AddParameters, UseMap, Cancel };
    std::function<std::pair<MouthChoice, std::filesystem::path>(const std::string& why)> askMouth;
    bool exportLabels(std::size_t track, const std::filesystem::path& file);
    bool exportMovieScript(const std::filesystem::path& file, double fps);
    // Through the exporters `chartoon render` uses, with the sound; a progress dialog unless quiet.
    bool exportVideo(const std::filesystem::path& file, double fps, bool quiet = false);

    // Every 30 s each modified animation is copied beside the face's autosave; opening a file
    // whose copy is newer offers to recover it.
    std::filesystem::path autosaveFile(ScoreCanvas* c);
    void autosaveNow();

    Animation clip; // what Copy and Cut put, for any tab to paste
    std::string lastError;

    // Said of what went well (the studio's status bar); problems go to StudioState::onError.
    std::function<void(const std::string&)> onStatus;
    // Something in an animation changed, or another tab was chosen (the menus' undo names it).
    std::function<void()> onDocumentChange;
    std::function<void(const std::string&)> onPointer;
    std::function<void()> onEdit; // an edit in a score worked

private:
    double lengthOf(ScoreCanvas* c, bool withLabels);
    int askToSave(ScoreCanvas* c); // wxYES, wxNO or wxCANCEL
    void buildControls();
    void tick();
    player::PlaybackClock& clockFor(ScoreCanvas* c);
    void updateControls();
    ScoreCanvas* add(core::AnimationDocument doc);
    void updateTab(ScoreCanvas* c);
    void preview(double t);
    void showError(const std::string& m);
    // The shapes to speak with on the open face: the repertoire's, or a map's; asks (askMouth)
    // when the repertoire's fit nothing. Empty when the user cancels; throws Error.
    std::optional<core::VisemeSet> mouthShapes(Diagnostics& warnings);
    std::pair<MouthChoice, std::filesystem::path> askMouthByDialog(const std::string& why);

    StudioState& state_;
    struct FaceBefore {
        bool testMode = false;
        std::map<std::string, double> values;
    };
    std::optional<FaceBefore> faceBefore_; // the editor's face before a score posed it
    // The map chosen for a face's mouth, once asked, and the face it was chosen for.
    std::filesystem::path visemeMap_, visemeMapFace_;
    const void* visemeMapDocument_ = nullptr; // and which document: untitled faces share a path
    wxAuiNotebook* tabs_;
    wxButton* playButton_ = nullptr;
    wxCheckBox* loopBox_ = nullptr;
    wxChoice* rateChoice_ = nullptr;
    wxStaticText* hint_ = nullptr;
    std::vector<wxWindow*> controls_; // disabled while no animation is open
    // The clock of the animation being played (made again when another plays, or its sound changes).
    struct Playback {
        ScoreCanvas* canvas = nullptr;
        std::filesystem::path audio;
        double duration = 0;
        std::unique_ptr<player::PlaybackClock> clock;
    };
    Playback playback_;
    wxTimer tick_, grainEnd_, autosave_;
    std::map<ScoreCanvas*, int> untitled_;
    std::map<std::filesystem::path, double> soundLengths_; // seconds, by file
    int nextUntitled_ = 1;
    bool loop_ = false;
    double rate_ = 1;
};

} // namespace chartoon::studio
