// The undo history: every step has a description; consecutive steps of one gesture (a drag)
// merge into one.
#pragma once

#include <chartoon/core/change_set.hpp>
#include <chartoon/core/face_state.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace chartoon::core {

struct UndoStep {
    std::string description;
    std::string mergeKey; // steps with the same non-empty key merge until breakMerge()
    FaceState before, after;
    std::uint64_t serial = 0;
    ChangeSet changes; // from before to after
};

class History {
public:
    void push(UndoStep step);
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    std::string undoDescription() const { return undo_.empty() ? std::string() : undo_.back().description; }
    std::string redoDescription() const { return redo_.empty() ? std::string() : redo_.back().description; }
    // What changed goes to `changes` when given.
    bool undo(Face& face, ChangeSet* changes = nullptr);
    bool redo(Face& face, ChangeSet* changes = nullptr);
    // Undoes the last step and forgets it: a step only tried (a dialog's preview) that Redo
    // must not bring back.
    bool withdraw(Face& face, ChangeSet* changes = nullptr);
    // Ends the current gesture: the next step will not merge into this one.
    void breakMerge() { mergeOpen_ = false; }
    void clear();
    std::size_t undoCount() const { return undo_.size(); }
    // Identifies the state the face is in now (0 for the state before any step).
    std::uint64_t currentSerial() const { return undo_.empty() ? 0 : undo_.back().serial; }

private:
    std::vector<UndoStep> undo_, redo_;
    bool mergeOpen_ = false;
    std::uint64_t nextSerial_ = 1;
};

} // namespace chartoon::core
