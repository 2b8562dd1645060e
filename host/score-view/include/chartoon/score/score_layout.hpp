// Where everything of the score lies in a window of a given size: the overview strip, the
// ruler, one staff per parameter grouped by the parameter's group, the label tracks, and the
// conversions between pixels and time or value; and what lies under a pointer
// (docs/animation-editor.md, "The score").
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/core/score_commands.hpp>
#include <chartoon/label_track.hpp>
#include <chartoon/parameter.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace chartoon::score {

// What the user chose to see.
struct ScoreView {
    double timeStart = 0;         // seconds at the staves' left edge
    double pixelsPerSecond = 100; // time zoom
    double valueZoom = 1;         // staff height, times the usual
    int scrollY = 0;              // pixels the staves are scrolled up
    std::set<std::string> collapsedGroups, hiddenStaves;
    std::string solo;             // a parameter shown alone; empty: all
    double fps = 25;              // the ruler's frames and the snapping
};

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
    bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
    int right() const { return x + width; }
    int bottom() const { return y + height; }
};

struct Staff {
    std::string parameter, label, group;
    double min = -1, neutral = 0, max = 1;
    bool inFace = true; // false: a channel the face has no parameter for
    Rect area;          // the staff's plot, right of the header column
};

struct GroupRow {
    std::string group;
    bool collapsed = false;
    int staves = 0;
    Rect area; // the header bar across the window
};

struct LabelRow {
    std::size_t track = 0;
    Rect area;
};

class ScoreLayout {
public:
    static constexpr int headerWidth = 168, overviewHeight = 18, rulerHeight = 30, groupHeight = 20, staffHeight = 52,
                         labelHeight = 26, waveHeight = 40, knotRadius = 4;

    ScoreLayout(const Animation& animation, const Profile* profile, const std::vector<LabelTrack>& labels, const ScoreView& view,
                int width, int height, bool hasSound = false);

    int width() const { return width_; }
    int height() const { return height_; }
    const ScoreView& view() const { return view_; }
    Rect overview() const { return overview_; }
    Rect ruler() const { return ruler_; }
    Rect staves() const { return staves_; }   // where staves and label rows scroll, right of the headers
    Rect wave() const { return wave_; }       // the sound's waveform, under the ruler (height 0 without sound)
    const std::vector<Staff>& staffList() const { return stafflist_; }
    const std::vector<GroupRow>& groups() const { return groups_; }
    const std::vector<LabelRow>& labelRows() const { return labelRows_; }
    double duration() const { return duration_; } // of the animation and its labels, at least 1 s
    int contentHeight() const { return contentHeight_; } // of every row, to scroll within

    double timeAt(double x) const { return view_.timeStart + (x - staves_.x) / view_.pixelsPerSecond; }
    double xAt(double t) const { return staves_.x + (t - view_.timeStart) * view_.pixelsPerSecond; }
    double valueAt(const Staff& s, double y) const;
    double yAt(const Staff& s, double v) const;
    // The overview strip maps the whole animation onto its width.
    double overviewX(double t) const;
    double overviewTime(double x) const;

    const Staff* staffAt(int x, int y) const; // in its plot or its header
    const Staff* staffOf(const std::string& parameter) const;
    const GroupRow* groupAt(int x, int y) const;
    const LabelRow* labelRowAt(int x, int y) const;
    // The knot drawn nearest the point, within a few pixels.
    std::optional<core::KnotRef> knotAt(const Animation& a, int x, int y) const;
    // The label under the point, in a label row.
    std::optional<core::LabelRef> labelAt(const std::vector<LabelTrack>& labels, int x, int y) const;

private:
    ScoreView view_;
    int width_, height_;
    Rect overview_, ruler_, wave_, staves_;
    std::vector<Staff> stafflist_;
    std::vector<GroupRow> groups_;
    std::vector<LabelRow> labelRows_;
    double duration_ = 1;
    int contentHeight_ = 0;
};

} // namespace chartoon::score
