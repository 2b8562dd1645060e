// What one undo step changed, so that views update from it instead of rebuilding or
// comparing fingerprints (docs/architecture.md, "The editing core": change sets).
#pragma once

#include <chartoon/core/face_state.hpp>

#include <set>
#include <string>
#include <string_view>

namespace chartoon::core {

struct ChangeSet {
    // Component ids, anywhere in the tree.
    std::set<std::string> added, removed, modified;
    // What changed on the modified components: "points", "style", "layer", "behaviours",
    // "hidden", "parts" (a holder's children), "type", or a key of the type's properties.
    std::set<std::string> aspects;
    bool order = false;   // the drawing order of the top-level components
    bool profile = false; // the parameters
    bool face = false;    // name, canvas size or background

    bool empty() const { return added.empty() && removed.empty() && modified.empty() && !order && !profile && !face; }
    // Added, removed or modified.
    bool touches(std::string_view id) const;
    bool touchesAny(const std::vector<std::string>& ids) const;
    // Whether the list of components (their ids, nesting or order) changed.
    bool structure() const { return !added.empty() || !removed.empty() || order || aspects.count("parts") || aspects.count("layer"); }
    // `later` happened after this: the two as one change.
    void merge(const ChangeSet& later);
    // The same step undone: what it added is removed and the other way round.
    ChangeSet reversed() const;
};

// Compares two states. Committed components are never edited in place (edits clone), so a
// component kept by pointer is unchanged; only clones are compared field by field.
ChangeSet diffStates(const FaceState& before, const FaceState& after);

} // namespace chartoon::core
