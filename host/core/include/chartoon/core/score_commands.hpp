// The Animation Editor's edits of knots, slices, label tracks and the sound, each one
// undoable step of an AnimationDocument (docs/animation-editor.md). They take the face's
// profile, when there is one, for ranges, granularities and neutrals, and throw
// chartoon::Error, leaving the document as it was, when asked for what cannot be.
#pragma once

#include <chartoon/core/animation_document.hpp>
#include <chartoon/parameter.hpp>

#include <compare>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace chartoon {
class Registry;
}

namespace chartoon::core {

// A knot by its channel and its place in it.
struct KnotRef {
    std::string parameter;
    std::size_t index = 0;
    friend auto operator<=>(const KnotRef&, const KnotRef&) = default;
};

// The nearest frame at `fps` (0: unchanged), never before 0.
double snapTime(double t, double fps);
// Clamped to the parameter's range and snapped to its granularity; unchanged without one.
double snapValue(const Parameter* p, double v);
// What a gesture meant: v to the power of ten at or below `perPixel` (what one pixel tells
// apart), as the nearest double to that decimal, so files read 1.09, not 1.0900000000000001.
double roundToPixel(double v, double perPixel);

// Adds a knot (value clamped to the range), after any already at its time: a second knot at
// one time makes a jump. Returns where it went.
KnotRef addKnot(AnimationDocument& doc, const Profile* profile, const std::string& parameter, Knot k,
                const std::string& mergeKey = {});
// Puts knots exactly where asked (a typed time and value; a drag placing them from where it
// started): values clamped to the range, times to 0 and later and to the gap between the
// knots' unselected neighbours, so that no knot passes another (it may reach a neighbour's
// time: a jump). Returns the knots' places afterwards, in the order given.
std::vector<KnotRef> setKnots(AnimationDocument& doc, const Profile* profile, const std::vector<std::pair<KnotRef, Knot>>& placed,
                              const std::string& description, const std::string& mergeKey = {});
// Moves the knots by dt (one dt for all, shortened so that none passes an unselected
// neighbour or 0) and dv (each clamped to its range).
std::vector<KnotRef> moveKnots(AnimationDocument& doc, const Profile* profile, const std::vector<KnotRef>& knots, double dt,
                               double dv, const std::string& mergeKey = {});
void deleteKnots(AnimationDocument& doc, const std::vector<KnotRef>& knots);
// The knots of one channel inside a box of time and value (a rubber band over its staff).
std::vector<KnotRef> knotsIn(const Animation& a, const std::string& parameter, double t0, double t1, double v0, double v1);

// Time slices. The operators come from the registry; `channels` empty means every channel.
struct PasteOptions {
    bool insert = false; // push what is there later instead of overwriting it
    bool mirror = false; // left channels onto right ones and back
    std::string map;     // src=dst,… onto other channels (another face's)
};
Animation copySlice(const AnimationDocument& doc, const Registry& registry, const std::vector<std::string>& channels, double t0, double t1);
Animation cutSlice(AnimationDocument& doc, const Registry& registry, const Profile* profile, const std::vector<std::string>& channels,
                   double t0, double t1);
// Pastes the clip at `at` onto `channels` (empty: wherever the clip's channels land).
void pasteSlice(AnimationDocument& doc, const Registry& registry, const Profile* profile, const Animation& clip, double at,
                const PasteOptions& options, const std::vector<std::string>& channels = {});

// Label tracks, by place; a label by its track and its place in it.
struct LabelRef {
    std::size_t track = 0, index = 0;
    friend auto operator<=>(const LabelRef&, const LabelRef&) = default;
};
// A new, empty track named `name` (made unique: "words", "words 2"); returns its place.
std::size_t addLabelTrack(AnimationDocument& doc, const std::string& name);
void renameLabelTrack(AnimationDocument& doc, std::size_t track, const std::string& name);
void removeLabelTrack(AnimationDocument& doc, std::size_t track);
// Kept in time order; returns where it went.
// Labels of one track follow one another: one that would overlap another (they may touch) is
// refused, naming the other.
LabelRef addLabel(AnimationDocument& doc, std::size_t track, Label label);
// Moves, retimes or renames a label (refused when it would start before 0, end before it
// starts or overlap another of its track).
LabelRef setLabel(AnimationDocument& doc, LabelRef at, Label label, const std::string& mergeKey = {});
// The span a label may take without overlapping the others of its track (all but `except`):
// from the end of the last one before `around` to the start of the first one after it.
std::pair<double, double> labelRoom(const LabelTrack& track, double around, std::size_t except = SIZE_MAX);
void deleteLabels(AnimationDocument& doc, const std::vector<LabelRef>& labels);
// Adds every label track of a file any importer reads (Audacity labels, Rhubarb, Papagayo,
// …) as one step; returns how many. Refused when the file has no labels. A file's track whose
// labels overlap (Audacity allows it) is split: the overlapping ones go to a track of their own
// ("words 2"), so that no track overlaps.
std::size_t importLabels(AnimationDocument& doc, const Registry& registry, const std::filesystem::path& file);
// Audacity's label text: "start<TAB>end<TAB>text" a line, seconds.
std::string audacityLabelText(const LabelTrack& track);
void exportAudacityLabels(const LabelTrack& track, const std::filesystem::path& file);

} // namespace chartoon::core
