// An open face with its file, its undo history and whether it has unsaved changes.
#pragma once

#include <chartoon/core/history.hpp>
#include <chartoon/face.hpp>

#include <filesystem>

namespace chartoon {
class Registry;
}

namespace chartoon::core {

class Document {
public:
    explicit Document(Face face, std::filesystem::path file = {});
    // Throws chartoon::Error (with file:line) when the face cannot be read.
    static Document open(const std::filesystem::path& file, const Registry& registry);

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

    bool undo() { return history_.undo(face_); }
    bool redo() { return history_.redo(face_); }

private:
    Face face_;
    std::filesystem::path file_;
    History history_;
    std::uint64_t savedSerial_ = 0;
};

} // namespace chartoon::core
