#include <chartoon/core/change_set.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/registry.hpp>

#include <algorithm>
#include <map>

namespace chartoon::core {

bool ChangeSet::touches(std::string_view id) const {
    const std::string s(id);
    return added.count(s) || removed.count(s) || modified.count(s);
}

bool ChangeSet::touchesAny(const std::vector<std::string>& ids) const {
    return std::any_of(ids.begin(), ids.end(), [&](const std::string& id) { return touches(id); });
}

void ChangeSet::merge(const ChangeSet& later) {
    for (const auto& id : later.added) {
        if (removed.erase(id)) modified.insert(id); // removed, then back: changed at most
        else added.insert(id);
    }
    for (const auto& id : later.removed) {
        if (added.erase(id)) continue; // made and gone within the step: nothing to show
        modified.erase(id);
        removed.insert(id);
    }
    for (const auto& id : later.modified)
        if (!added.count(id)) modified.insert(id);
    aspects.insert(later.aspects.begin(), later.aspects.end());
    order = order || later.order;
    profile = profile || later.profile;
    face = face || later.face;
}

ChangeSet ChangeSet::reversed() const {
    ChangeSet r = *this;
    std::swap(r.added, r.removed);
    return r;
}

namespace {

void collect(const std::vector<ComponentPtr>& list, std::map<std::string, const Component*>& out) {
    for (const auto& c : list) {
        out.emplace(c->id, c.get());
        const auto kids = c->children();
        if (!kids.empty()) collect(std::vector<ComponentPtr>(kids.begin(), kids.end()), out);
    }
}

std::vector<std::string> idsOf(std::span<const ComponentPtr> list) {
    std::vector<std::string> ids;
    for (const auto& c : list) ids.push_back(c->id);
    return ids;
}

// The aspects in which two versions of one component differ (empty: the same).
std::set<std::string> differences(const Component& a, const Component& b) {
    std::set<std::string> out;
    if (&a.type() != &b.type()) out.insert("type");
    if (a.points != b.points) out.insert("points");
    if (!(a.style == b.style)) out.insert("style");
    if (!(a.layer == b.layer)) out.insert("layer");
    if (a.behaviours != b.behaviours) out.insert("behaviours");
    if (a.hidden != b.hidden) out.insert("hidden");
    if (idsOf(a.children()) != idsOf(b.children())) out.insert("parts");
    if (&a.type() == &b.type())
        for (const auto& spec : a.type().properties) {
            auto va = guarded(a, "reading a property of", [&] { return a.property(spec.key); });
            auto vb = guarded(b, "reading a property of", [&] { return b.property(spec.key); });
            if (va != vb) out.insert(spec.key);
        }
    if (&a.type() == &b.type())
        for (const auto& list : a.editableLists()) {
            const auto* pa = a.editablePoints(list);
            const auto* pb = b.editablePoints(list);
            if (pa && pb && *pa != *pb) out.insert("points");
        }
    return out;
}

} // namespace

ChangeSet diffStates(const FaceState& before, const FaceState& after) {
    ChangeSet cs;
    cs.face = before.name != after.name || before.width != after.width || before.height != after.height ||
              before.background != after.background;
    cs.profile = !(before.profile == after.profile);
    std::map<std::string, const Component*> was, now;
    collect(before.components, was);
    collect(after.components, now);
    for (const auto& [id, c] : now) {
        auto it = was.find(id);
        if (it == was.end()) {
            cs.added.insert(id);
            continue;
        }
        if (it->second == c) continue;
        auto d = differences(*it->second, *c);
        if (d.empty()) continue;
        cs.modified.insert(id);
        cs.aspects.insert(d.begin(), d.end());
    }
    for (const auto& [id, c] : was)
        if (!now.count(id)) cs.removed.insert(id);
    // The order of what is in both.
    std::vector<std::string> a, b;
    for (const auto& c : before.components)
        if (now.count(c->id)) a.push_back(c->id);
    for (const auto& c : after.components)
        if (was.count(c->id)) b.push_back(c->id);
    cs.order = a != b;
    return cs;
}

} // namespace chartoon::core
