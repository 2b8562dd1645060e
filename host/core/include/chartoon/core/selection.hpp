// What the pointer hits, and a selection that can reach a part inside a composite: the first
// click picks the outermost composite, clicking again inside it picks the part.
#pragma once

#include <chartoon/face.hpp>
#include <chartoon/pose.hpp>

#include <string>
#include <vector>

namespace chartoon::core {

// The id of the topmost visible leaf component under p (drawing coordinates), or "".
std::string hitTest(const Pose& pose, Point p, double tolerance);
// Ids from the top-level component down to `id`.
std::vector<std::string> ancestry(const Face& face, const std::string& id);

class Selection {
public:
    const std::vector<std::string>& ids() const { return ids_; }
    bool empty() const { return ids_.empty(); }
    bool contains(const std::string& id) const;
    void clear() { ids_.clear(); }
    void set(std::vector<std::string> ids) { ids_ = std::move(ids); }
    void toggle(const std::string& id);
    // A click on leaf `hit`: selects the outermost ancestor, or, when that (or an ancestor
    // of the hit) is already selected alone, the next one down.
    void click(const Face& face, const std::string& hit, bool extend);
    // Drops ids that are no longer in the face (after undo, delete, …).
    void prune(const Face& face);

private:
    std::vector<std::string> ids_;
};

} // namespace chartoon::core
