#include <chartoon/core/commit.hpp>
#include <chartoon/error.hpp>

namespace chartoon::core {

Commit::Commit(Document& doc) : doc_(doc), outer_(doc.openCommit_), before_(captureState(doc.face())) {
    doc.openCommit_ = this;
}

Commit::~Commit() {
    doc_.openCommit_ = outer_;
    if (done_) return;
    // The state being restored was bound before, so this does not fail; were it to, a
    // destructor must not throw, and the components are back in place either way.
    try {
        restoreState(doc_.face(), before_);
    } catch (...) {
    }
}

Component& Commit::modify(std::string_view id) {
    Face& f = doc_.face();
    int top = f.topLevelIndexOf(id);
    if (top < 0) throw Error("the face has no component '" + std::string(id) + "'");
    ComponentPtr& slot = f.mutableComponents()[static_cast<std::size_t>(top)];
    if (!fresh_.count(slot.get())) {
        slot = clone(*slot);
        fresh_.insert(slot.get());
    }
    return *f.find(id);
}

std::vector<ComponentPtr>& Commit::modifyAll() {
    auto& all = doc_.face().mutableComponents();
    for (auto& slot : all) {
        if (fresh_.count(slot.get())) continue;
        slot = clone(*slot);
        fresh_.insert(slot.get());
    }
    return all;
}

void Commit::add(ComponentPtr c, std::size_t index) {
    fresh_.insert(c.get());
    doc_.face().insert(index, std::move(c));
}

ComponentPtr Commit::remove(std::string_view id) {
    int i = doc_.face().indexOf(id);
    if (i < 0) throw Error("the face has no top-level component '" + std::string(id) + "'");
    return doc_.face().removeAt(static_cast<std::size_t>(i));
}

void Commit::push(std::string description, std::string mergeKey) {
    Face& f = doc_.face();
    try {
        f.bind();
    } catch (const Error&) {
        restoreState(f, before_);
        done_ = true;
        throw;
    }
    done_ = true;
    if (outer_) return; // part of the outer step
    FaceState after = captureState(f);
    ChangeSet changes = diffStates(before_, after);
    doc_.history().push({std::move(description), std::move(mergeKey), std::move(before_), std::move(after), 0, changes});
    doc_.notify(changes);
}

} // namespace chartoon::core
