// Lip-sync: a track of mouth shapes — Rhubarb's nine, A–H and X, as the lip-sync importers
// make them from Rhubarb, Papagayo and Audacity files — turned into a face's mouth motion
// through its viseme expressions, each shape blending into the next (docs/lipsync.md).
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/core/animation_document.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/label_track.hpp>
#include <chartoon/parameter.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace chartoon {
class Diagnostics;
}

namespace chartoon::core {

// The nine shapes, each an expression of the mouth's parameters.
struct VisemeSet {
    std::map<std::string, Expression> shapes; // "A" … "H", "X"
    // The targets are the face's own ids (a map's), not a feature's to be found under a prefix.
    bool exactIds = false;
};

// The shapes' names, in Rhubarb's order.
const std::vector<std::string>& visemeNames();

// A.ctexpr … H.ctexpr and X.ctexpr from the folder. Throws chartoon::Error naming every one
// missing or unreadable.
VisemeSet loadVisemes(const std::filesystem::path& folder);

struct LipsyncOptions {
    // Seconds a shape takes to become the next, centred on their boundary, so that the next
    // shape's onset overlaps the last one's offset. Shortened where a shape is brief, so that
    // every shape is held at its full value for at least half its time: none is lost.
    double blend = 0.1;
    double intensity = 1; // 0 … 1: each shape's distance from the neutral
    std::string prefix;   // the mouth's prefix in the face; empty: every mouth the shapes fit
};

// One channel per mouth parameter the shapes drive, from 0 s to the last shape's end; the
// time before the first shape and between shapes is X (rest), and a last shape other than X
// goes back to rest over the blend (at least 0.1 s) after it. A label naming no shape is
// rest, with a warning.
Animation lipsync(const std::vector<Label>& mouth, const VisemeSet& visemes, const Profile& profile, const LipsyncOptions& options,
                  Diagnostics* warnings = nullptr);

// The share of [0, duration] over which two tracks of mouth shapes show the same shape (the
// time neither covers is rest, X): how well a recognised lip-sync agrees with a known one.
// By group, shapes of one group count as the same: closed (A, X), B, open (C, D), rounded
// (E, F), and G with H — what a viewer tells apart at a glance.
double shapeAgreement(const std::vector<Label>& a, const std::vector<Label>& b, double duration, bool byGroup = false);
// The group of a shape, as shapeAgreement counts them ("A" and "X" are "closed").
std::string shapeGroup(const std::string& shape);

// The animation with the lip-sync's channels in place of its own of the same parameters over
// [from, to] (the speech), its own before and after; the rest of it (brows, eyes, a smile) kept.
Animation mergeChannels(const Animation& base, const Animation& over, double from, double to);

// The Animation Editor's "lip-sync the mouth from a label track", as one undoable step: the
// track's labels — mouth shapes, or phonemes of Preston Blair's or CMU's set, read as shapes —
// become the mouth's motion while they speak, merged into the animation. Returns the channels
// it changed; warnings (a face lacking some of the mouth's parameters) go to `warnings`.
// With a merge key, the step joins the step just before it of the same key (the studio's
// lip-sync from the sound: its new label tracks and the motion, undone as one).
std::vector<std::string> lipsyncTrack(AnimationDocument& doc, const Profile& profile, const VisemeSet& visemes, std::size_t track,
                                      const LipsyncOptions& options = {}, Diagnostics* warnings = nullptr, const std::string& mergeKey = {});

// The parameters the repertoire's shapes drive, with the ranges its mouths give them: what the
// studio offers to add to a face that has no mouth the shapes fit.
std::vector<Parameter> mouthParameters(const VisemeSet& visemes, const std::string& prefix = "");

// Where the mouth shapes speak: from the blend before the first shape that is not rest to the
// blend after the last one. Empty (from > to) when all of it is rest.
std::pair<double, double> speechSpan(const std::vector<Label>& mouth, double blend);

} // namespace chartoon::core
