// One animation's score in the studio: host/score-view draws it, this window turns the mouse
// and keys into host/core's score commands (docs/animation-editor.md, "In the studio").
#pragma once

#include <chartoon/core/animation_document.hpp>
#include <chartoon/core/score_commands.hpp>
#include <chartoon/score/score_layout.hpp>
#include <chartoon/score/score_painter.hpp>

#include <wx/panel.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace chartoon {
class Registry;
}

namespace chartoon::studio {

class ScoreCanvas : public wxPanel {
public:
    ScoreCanvas(wxWindow* parent, const Registry& registry, core::AnimationDocument doc);

    core::AnimationDocument& document() { return doc_; }
    // The face's profile, for ranges, groups and neutrals (nullptr: the channels alone).
    void setProfile(const Profile* profile);
    const Profile* profile() const { return profile_; }
    score::ScoreView& view() { return view_; }
    score::ScoreLayout layout() const;

    // The playback cursor, in seconds: moving it poses the face (onCursor).
    double cursor() const { return cursor_; }
    void setCursor(double t);
    std::function<void(double)> onCursor;
    // Anything in the document changed (for the title, the menus, autosave).
    std::function<void()> onChange;
    // Space pressed in the score; the cursor dragged in the ruler (a grain of sound to hear).
    std::function<void()> onPlayToggle;
    std::function<void(double)> onScrub;
    // What is under the pointer, or being dragged: time, frame, staff and value (the status bar).
    std::function<void(const std::string&)> onPointer;

    const std::vector<core::LabelRef>& selectedLabels() const { return labels_; }
    void selectLabels(std::vector<core::LabelRef> l);
    // Asks for a line of text (a label's); tests answer it themselves. nullopt: cancelled.
    std::function<std::optional<std::string>(const std::string& prompt, const std::string& initial)> askText;

    const std::vector<core::KnotRef>& selectedKnots() const { return knots_; }
    void selectKnots(std::vector<core::KnotRef> k);
    std::optional<std::pair<double, double>> slice() const { return slice_; }
    const std::vector<std::string>& sliceChannels() const { return sliceChannels_; }
    void setSlice(double t0, double t1, std::vector<std::string> channels); // channels empty: every staff
    void clearSlice();

    // Edits, also callable by tests and menus; each runs one command and says what failed.
    bool run(const std::function<void()>& command);
    void deleteSelection();
    void undo();
    void redo();
    void fitAll();
    // Taller (factor > 1) or shorter staves.
    void zoomValues(double factor);
    // Shows [0, seconds] across the staves, now or, before the score has its size, when it
    // gets it (a new animation opens showing its first 5 s).
    void showFirstSeconds(double seconds);
    void fitSlice();
    void zoomTime(double factor, double aroundX);
    // Runs an operator on the slice (or the whole animation) with the given arguments.
    bool applyOperator(const std::string& id, std::map<std::string, std::string> args);
    // Asks for the operator's arguments in a dialog made from its schema, then runs it.
    void runOperatorDialog(const std::string& id);
    // The slice into the clip (cut: out of the animation too); the clip pasted at the slice's
    // start, or at the cursor.
    void copySliceToClip(bool cut);
    void pasteClip(const core::PasteOptions& options);
    // Inserts the expression in the file at the cursor, on every part of the face it fits, as one step.
    bool insertExpression(const std::filesystem::path& file);
    // The slice's channels (every staff's when none are chosen).
    std::vector<std::string> sliceTargets() const;

    // The picture as drawn now (screenshots, tests).
    wxImage snapshot();
    std::string lastError;
    std::function<void(const std::string&)> onError;
    // Asks for operator arguments (tests answer it themselves): nullopt when cancelled.
    std::function<std::optional<std::map<std::string, std::string>>(const OperatorType&)> askArguments;
    // The clip shared by every open animation (copy here, paste there).
    Animation* clip = nullptr;

private:
    double showSeconds_ = 0; // > 0: the span to show once the score is sized
    void paint(wxPaintEvent&);
    void render(wxImage& out, int w, int h);
    void mouse(wxMouseEvent& e);
    void key(wxKeyEvent& e);
    void contextMenu(wxPoint at);
    void changed();
    const Parameter* parameter(const std::string& id) const;
    // The value a pointer at y means on the staff: within a few pixels of the min, neutral or
    // max it is that; else snapped to the granularity and rounded to what a pixel tells apart.
    double valueUnder(const score::ScoreLayout& L, const score::Staff& s, double y) const;
    void tellPointer(const score::ScoreLayout& L, wxPoint p);
    std::optional<std::string> ask(const std::string& prompt, const std::string& initial);
    const score::Waveform* waveform();

    const Registry& registry_;
    core::AnimationDocument doc_;
    const Profile* profile_ = nullptr;
    score::ScoreView view_;
    double cursor_ = 0;
    std::vector<core::KnotRef> knots_;
    std::optional<std::pair<double, double>> slice_;
    std::vector<std::string> sliceChannels_;

    // The gesture under way.
    enum class Gesture { None, Cursor, RulerSlice, Overview, MoveKnots, Pending, Band, MoveLabel };
    Gesture gesture_ = Gesture::None;
    wxPoint pressAt_, lastDragAt_; // where the press was, and where the drag was last applied
    bool moved_ = false;
    std::string pressStaff_;
    std::vector<core::KnotRef> dragRefs_;
    std::vector<Knot> dragFrom_;
    core::KnotRef grabbed_;
    std::optional<score::Rect> band_;
    int dragSerial_ = 0;
    std::vector<core::LabelRef> labels_;
    core::LabelRef grabbedLabel_;
    Label labelFrom_;
    int labelEdge_ = 0; // −1 its start, +1 its end, 0 the whole label
    // The sound's outline, read when the animation's sound changes.
    score::Waveform wave_;
    std::filesystem::path waveOf_;
};

} // namespace chartoon::studio
