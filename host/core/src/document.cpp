#include <chartoon/core/document.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>

namespace chartoon::core {

Document::Document(Face face, std::filesystem::path file) : face_(std::move(face)), file_(std::move(file)) {
    if (!face_.bound()) face_.bind();
}

Document Document::open(const std::filesystem::path& file, const Registry& registry, Diagnostics* warnings) {
    return Document(loadFace(file, registry, warnings), file);
}

bool Document::undo() {
    ChangeSet changes;
    if (!history_.undo(face_, &changes)) return false;
    notify(changes);
    return true;
}

bool Document::withdraw() {
    ChangeSet changes;
    if (!history_.withdraw(face_, &changes)) return false;
    notify(changes);
    return true;
}

bool Document::redo() {
    ChangeSet changes;
    if (!history_.redo(face_, &changes)) return false;
    notify(changes);
    return true;
}

void Document::notify(const ChangeSet& changes) {
    for (auto& l : listeners_) l(changes);
}

void Document::save() {
    if (file_.empty()) throw Error("the face has no file yet; save it under a name first");
    saveFace(face_, file_);
    savedSerial_ = history_.currentSerial();
}

void Document::saveAs(const std::filesystem::path& file) {
    saveFace(face_, file);
    file_ = file;
    face_.sourceFile = file.string();
    savedSerial_ = history_.currentSerial();
}

} // namespace chartoon::core
