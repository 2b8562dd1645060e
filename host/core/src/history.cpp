#include <chartoon/core/history.hpp>

namespace chartoon::core {

void History::push(UndoStep step) {
    redo_.clear();
    if (mergeOpen_ && !step.mergeKey.empty() && !undo_.empty() && undo_.back().mergeKey == step.mergeKey) {
        undo_.back().after = std::move(step.after);
        undo_.back().changes.merge(step.changes);
        undo_.back().serial = nextSerial_++;
        return;
    }
    step.serial = nextSerial_++;
    mergeOpen_ = !step.mergeKey.empty();
    undo_.push_back(std::move(step));
}

bool History::undo(Face& face, ChangeSet* changes) {
    if (undo_.empty()) return false;
    restoreState(face, undo_.back().before);
    if (changes) *changes = undo_.back().changes.reversed();
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    mergeOpen_ = false;
    return true;
}

bool History::withdraw(Face& face, ChangeSet* changes) {
    if (!undo(face, changes)) return false;
    redo_.pop_back();
    return true;
}

bool History::redo(Face& face, ChangeSet* changes) {
    if (redo_.empty()) return false;
    restoreState(face, redo_.back().after);
    if (changes) *changes = redo_.back().changes;
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    mergeOpen_ = false;
    return true;
}

void History::clear() {
    undo_.clear();
    redo_.clear();
    mergeOpen_ = false;
}

} // namespace chartoon::core
