#include <chartoon/core/animation_document.hpp>
#include <chartoon/error.hpp>
#include <chartoon/xml.hpp>

#include <cmath>

namespace chartoon::core {

AnimationDocument::AnimationDocument(Animation a, std::filesystem::path file) : animation_(std::move(a)), file_(std::move(file)) {}

AnimationDocument AnimationDocument::open(const std::filesystem::path& file) { return AnimationDocument(loadAnimation(file), file); }

void AnimationDocument::apply(const OperatorType& op, const OperatorCall& call) {
    Animation next = animation_;
    runOperator(op, next, call);
    std::string what = op.displayName;
    if (op.usesSlice)
        what += " " + formatNumber(call.t0) + "–" + (std::isfinite(call.t1) ? formatNumber(call.t1) : std::string("end")) + " s";
    replace(std::move(next), what);
}

void AnimationDocument::replace(Animation a, std::string description) {
    Step s{std::move(description), std::move(animation_), a, nextSerial_++};
    animation_ = std::move(a);
    serial_ = s.serial;
    undo_.push_back(std::move(s));
    redo_.clear();
}

bool AnimationDocument::undo() {
    if (undo_.empty()) return false;
    animation_ = undo_.back().before;
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    serial_ = undo_.empty() ? 0 : undo_.back().serial;
    return true;
}

bool AnimationDocument::redo() {
    if (redo_.empty()) return false;
    animation_ = redo_.back().after;
    serial_ = redo_.back().serial;
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    return true;
}

void AnimationDocument::save() {
    if (file_.empty()) throw Error("the animation has no file yet; save it under a name first");
    saveAnimation(animation_, file_);
    savedSerial_ = serial_;
}

void AnimationDocument::saveAs(const std::filesystem::path& file) {
    saveAnimation(animation_, file);
    file_ = file;
    savedSerial_ = serial_;
}

} // namespace chartoon::core
