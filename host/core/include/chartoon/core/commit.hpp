// Staging changes to a document, then pushing them as one undo step (as KiCad's COMMIT).
// A commit that is not pushed, or whose result does not bind, leaves the document exactly
// as it was. Commits compose: a commit made while another is open on the same document
// (a command called inside a gesture) becomes part of it, so the gesture is one undo step,
// and the listeners hear of it once, with everything it changed.
#pragma once

#include <chartoon/core/document.hpp>

#include <set>
#include <string>
#include <string_view>

namespace chartoon::core {

class Commit {
public:
    explicit Commit(Document& doc);
    ~Commit();
    Commit(const Commit&) = delete;
    Commit& operator=(const Commit&) = delete;

    // The component (anywhere in the tree) ready to be edited: its top-level ancestor is
    // cloned first, so earlier states keep theirs. Throws chartoon::Error for an unknown id.
    Component& modify(std::string_view id);
    // Every top-level component, each ready to be edited.
    std::vector<ComponentPtr>& modifyAll();
    void add(ComponentPtr c, std::size_t index = static_cast<std::size_t>(-1));
    ComponentPtr remove(std::string_view topLevelId);
    // Profile, canvas and other face fields may be changed through this directly.
    Face& face() { return doc_.face(); }

    // Binds the face and records the step. On a bind failure everything is put back and the
    // chartoon::Error (naming what is wrong) is rethrown. Inside another commit it only
    // binds: the outer one records the step.
    void push(std::string description, std::string mergeKey = {});
    bool nested() const { return outer_ != nullptr; }

private:
    Document& doc_;
    Commit* outer_;
    FaceState before_;
    std::set<const Component*> fresh_; // made or cloned by this commit
    bool done_ = false;
};

} // namespace chartoon::core
