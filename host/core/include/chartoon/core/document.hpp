// An open face with its file, its undo history and whether it has unsaved changes.
#pragma once

#include <chartoon/core/history.hpp>
#include <chartoon/face.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace chartoon {
class Diagnostics;
class Registry;
}

namespace chartoon::core {

class Commit;

class Document {
public:
    explicit Document(Face face, std::filesystem::path file = {});
    // Throws chartoon::Error (with file:line) when the face cannot be read.
    // What it warns about (a missing image, unknown attributes) goes to `warnings` when given.
    static Document open(const std::filesystem::path& file, const Registry& registry, Diagnostics* warnings = nullptr);

    Face& face() { return face_; }
    const Face& face() const { return face_; }
    History& history() { return history_; }
    const History& history() const { return history_; }
    const std::filesystem::path& file() const { return file_; }

    bool modified() const { return history_.currentSerial() != savedSerial_; }
    // A document recovered from an autosave differs from its file until it is saved: it
    // stays modified whatever is undone (no serial ever equals this one).
    void markUnsaved() { savedSerial_ = ~std::uint64_t{0}; }
    // Atomic saves; the document is unchanged when writing fails.
    void save();
    void saveAs(const std::filesystem::path& file);

    bool undo();
    bool redo();
    // Undoes the last step and forgets it (History::withdraw).
    bool withdraw();

    // Views listen for what each step, undo and redo changed (the document's own view of
    // itself: listeners move with it).
    using Listener = std::function<void(const ChangeSet&)>;
    void listen(Listener l) { listeners_.push_back(std::move(l)); }
    void notify(const ChangeSet& changes);

    // Where the parts of a composite grouped in this session were, so that ungrouping it puts
    // them back: not part of the face (nor of its undo history), only a hint ungroup checks.
    struct GroupOrigin {
        std::string id;
        Layer layer;
        std::string previous; // the top-level component it was drawn after ("" : first)
    };
    std::map<std::string, std::vector<GroupOrigin>>& groupOrigins() { return groupOrigins_; }

private:
    std::map<std::string, std::vector<GroupOrigin>> groupOrigins_;
    friend class Commit;
    Commit* openCommit_ = nullptr; // the outermost commit being made, if any
    std::vector<Listener> listeners_;
    Face face_;
    std::filesystem::path file_;
    History history_;
    std::uint64_t savedSerial_ = 0;
};

} // namespace chartoon::core
