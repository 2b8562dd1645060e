#include <chartoon/core/selection.hpp>
#include <chartoon/raster_image.hpp>

#include <algorithm>

namespace chartoon::core {

std::string hitTest(const Pose& pose, Point p, double tolerance) {
    for (auto it = pose.components.rbegin(); it != pose.components.rend(); ++it) {
        if (!it->visible) continue;
        for (const auto& d : it->drawables) {
            if (d.kind == Drawable::Kind::Image && d.image && d.imageToDrawing.invertible()) {
                Point q = d.imageToDrawing.inverse().apply(p);
                if (q.x >= 0 && q.y >= 0 && q.x <= d.image->width() && q.y <= d.image->height()) return it->component->id;
                continue;
            }
            if (d.style.filled && d.fill.fillContains(p)) return it->component->id;
            if (d.outline().strokeContains(p, d.style.strokeWidth / 2 + tolerance)) return it->component->id;
        }
    }
    return {};
}

std::vector<std::string> ancestry(const Face& face, const std::string& id) {
    std::vector<std::string> chain;
    for (int n = face.nodeIndex(id); n >= 0; n = face.nodes()[static_cast<std::size_t>(n)].parent)
        chain.insert(chain.begin(), face.nodes()[static_cast<std::size_t>(n)].component->id);
    return chain;
}

bool Selection::contains(const std::string& id) const { return std::find(ids_.begin(), ids_.end(), id) != ids_.end(); }

void Selection::toggle(const std::string& id) {
    auto it = std::find(ids_.begin(), ids_.end(), id);
    if (it == ids_.end()) ids_.push_back(id);
    else ids_.erase(it);
}

void Selection::click(const Face& face, const std::string& hit, bool extend) {
    if (hit.empty()) {
        if (!extend) clear();
        return;
    }
    std::vector<std::string> chain = ancestry(face, hit);
    std::string pick = chain.front();
    // Clicking again on what is selected alone reaches one level further in.
    if (ids_.size() == 1)
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            if (chain[i] == ids_.front()) pick = chain[i + 1];
    if (extend) toggle(pick);
    else ids_ = {pick};
}

void Selection::prune(const Face& face) {
    ids_.erase(std::remove_if(ids_.begin(), ids_.end(), [&](const std::string& id) { return !face.find(id); }), ids_.end());
}

} // namespace chartoon::core
