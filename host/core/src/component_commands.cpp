#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/mirroring.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>

namespace chartoon::core {
namespace {

std::string describe(const std::string& verb, const Ids& ids) {
    if (ids.size() == 1) return verb + " " + ids.front();
    return verb + " " + std::to_string(ids.size()) + " components";
}

void requireAny(const Ids& ids) {
    if (ids.empty()) throw Error("nothing is selected");
}

Bounds restBoundsOf(const Face& face, const Ids& ids) {
    ParameterValues neutral(face.profile);
    Pose p = pose(face, neutral);
    Bounds b;
    for (const auto& pc : p.components) {
        // A leaf counts when it, or an ancestor of it, is among the ids.
        for (int n = pc.node; n >= 0; n = face.nodes()[static_cast<std::size_t>(n)].parent) {
            if (std::find(ids.begin(), ids.end(), face.nodes()[static_cast<std::size_t>(n)].component->id) != ids.end()) {
                b.include(pc.bounds());
                break;
            }
        }
    }
    return b;
}

// The ids of every component in c's subtree.
void subtreeIds(const Component& c, std::vector<std::string>& out) {
    out.push_back(c.id);
    for (const auto& k : c.children()) subtreeIds(*k, out);
}

// Gives a component (and its subtree) ids unused in the face, keeping slave references
// inside the subtree pointing at the renamed components.
void makeIdsUnique(const Face& face, Component& c, std::vector<std::string>& taken) {
    std::vector<std::string> ids;
    subtreeIds(c, ids);
    std::map<std::string, std::string> renamed;
    for (const auto& id : ids) {
        std::string fresh = id;
        for (int n = 2; face.find(fresh) || std::find(taken.begin(), taken.end(), fresh) != taken.end(); ++n)
            fresh = id + "-" + std::to_string(n);
        taken.push_back(fresh);
        renamed[id] = fresh;
    }
    std::function<void(Component&)> apply = [&](Component& x) {
        x.id = renamed.count(x.id) ? renamed[x.id] : x.id;
        if (auto* kids = x.mutableChildren())
            for (auto& k : *kids) apply(*k);
    };
    apply(c);
    c.renameReferences({{}, [&](const std::string& id) { return renamed.count(id) ? renamed[id] : id; }});
}

} // namespace

std::string uniqueComponentId(const Face& face, const std::string& wanted) {
    std::string base = wanted.empty() ? std::string("component") : wanted;
    std::string id = base;
    for (int n = 2; face.find(id); ++n) id = base + "-" + std::to_string(n);
    return id;
}

std::string addComponent(Document& doc, ComponentPtr c) {
    Commit commit(doc);
    std::vector<std::string> taken;
    makeIdsUnique(doc.face(), *c, taken);
    std::string id = c->id;
    commit.add(std::move(c));
    commit.push("Add " + id);
    return id;
}

void removeComponents(Document& doc, const Ids& ids) {
    requireAny(ids);
    Commit commit(doc);
    for (const auto& id : ids) {
        Face& f = commit.face();
        if (f.indexOf(id) >= 0) {
            commit.remove(id);
            continue;
        }
        // A part inside a composite: remove it from its holder.
        int node = f.nodeIndex(id);
        if (node < 0) throw Error("the face has no component '" + id + "'");
        std::string holder = f.nodes()[static_cast<std::size_t>(f.nodes()[static_cast<std::size_t>(node)].parent)].component->id;
        Component& h = commit.modify(holder);
        auto* kids = h.mutableChildren();
        kids->erase(std::remove_if(kids->begin(), kids->end(), [&](const ComponentPtr& k) { return k->id == id; }), kids->end());
        Diagnostics ignored; // the node list changed; problems are for push() to report
        f.check(ignored);
    }
    commit.push(describe("Delete", ids));
}

void transformComponents(Document& doc, const Ids& ids, const Affine& m, const std::string& description,
                         const std::string& mergeKey) {
    requireAny(ids);
    Commit commit(doc);
    for (const auto& id : ids) {
        // A part inside a composite moves in the composite's frame.
        const Face& f = commit.face();
        const int node = f.nodeIndex(id);
        if (node < 0) throw Error("the face has no component '" + id + "'");
        Affine outer;
        for (int n = f.nodes()[static_cast<std::size_t>(node)].parent; n >= 0; n = f.nodes()[static_cast<std::size_t>(n)].parent)
            outer = f.nodes()[static_cast<std::size_t>(n)].component->childTransform() * outer;
        const Affine local = outer.isIdentity() ? m : outer.inverse() * m * outer;
        Component& c = commit.modify(id);
        c.transformRest(local);
        keepScreenDirections(c, local, [&](const std::string& param) {
            const Parameter* p = f.profile.find(param);
            return p && p->direction == Parameter::Direction::Screen;
        });
    }
    commit.push(description, mergeKey);
}

void moveComponents(Document& doc, const Ids& ids, Point d, const std::string& mergeKey) {
    transformComponents(doc, ids, Affine::translation(d.x, d.y), describe("Move", ids), mergeKey);
}

void scaleComponents(Document& doc, const Ids& ids, double sx, double sy, Point anchor, const std::string& mergeKey) {
    if (sx == 0 || sy == 0) throw Error("a scale of 0 would flatten the selection");
    transformComponents(doc, ids, Affine::scalingAbout(anchor, sx, sy), describe("Scale", ids), mergeKey);
}

void flipComponents(Document& doc, const Ids& ids, bool horizontal) {
    requireAny(ids);
    Bounds b = restBoundsOf(doc.face(), ids);
    Point c = b.empty() ? Point{} : Point{(b.minX + b.maxX) / 2, (b.minY + b.maxY) / 2};
    transformComponents(doc, ids, Affine::scalingAbout(c, horizontal ? -1 : 1, horizontal ? 1 : -1),
                        describe(horizontal ? "Flip left-right" : "Flip upside down", ids));
}

void setLayer(Document& doc, const Ids& ids, Layer layer) {
    requireAny(ids);
    Commit commit(doc);
    for (const auto& id : ids) {
        if (commit.face().indexOf(id) < 0) throw Error("'" + id + "' is inside a composite; its layer is the composite's");
        commit.modify(id).layer = layer;
    }
    commit.push(describe("Move to layer " + layer.toString() + ":", ids));
}

void raiseComponent(Document& doc, const std::string& id, int steps) {
    Commit commit(doc);
    auto& all = commit.face().mutableComponents();
    int i = commit.face().indexOf(id);
    if (i < 0) throw Error("the face has no top-level component '" + id + "'");
    Layer layer = all[static_cast<std::size_t>(i)]->layer;
    // Swap with the next (or previous) component of the same layer, `steps` times.
    for (int s = 0; s < std::abs(steps); ++s) {
        int j = i;
        do j += steps > 0 ? 1 : -1;
        while (j >= 0 && j < static_cast<int>(all.size()) && !(all[static_cast<std::size_t>(j)]->layer == layer));
        if (j < 0 || j >= static_cast<int>(all.size())) break;
        std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(j)]);
        i = j;
    }
    commit.push((steps > 0 ? "Raise " : "Lower ") + id);
}

void setProperty(Document& doc, const std::string& id, const std::string& key, const std::string& value) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    if (!guarded(c, "setting a property of", [&] { return c.setProperty(key, value); }))
        throw Error("component '" + id + "': '" + value + "' is not a valid " + key);
    commit.push("Set " + key + " of " + id);
}

void renameComponent(Document& doc, const std::string& from, const std::string& to) {
    if (to.empty()) throw Error("a component needs an id");
    if (to.find('/') != std::string::npos) throw Error("a component id cannot contain '/' (it separates component and point)");
    for (char ch : to)
        if (std::isspace(static_cast<unsigned char>(ch)) || ch == '"' || ch == '<' || ch == '>' || ch == '&')
            throw Error("a component id cannot contain spaces, quotes or <>&");
    if (from == to) return;
    Commit commit(doc);
    if (!commit.face().find(from)) throw Error("the face has no component '" + from + "'");
    if (commit.face().find(to)) throw Error("the face already has a component '" + to + "'");
    Component& c = commit.modify(from);
    c.id = to;
    const Renamer r{nullptr, [&](const std::string& id) { return id == from ? to : id; }};
    const std::string prefix = from + "/";
    std::vector<std::string> users;
    for (const auto& n : commit.face().nodes())
        for (const auto& p : n.component->points)
            if (p.kind == PointKind::Slave && p.master.starts_with(prefix)) {
                users.push_back(n.component->id);
                break;
            }
    for (const auto& u : users) {
        Component& user = commit.modify(u);
        guarded(user, "renaming the references of", [&] { user.renameReferences(r); });
    }
    commit.push("Rename " + from + " to " + to);
    auto& origins = doc.groupOrigins();
    if (auto it = origins.find(from); it != origins.end()) {
        origins[to] = std::move(it->second);
        origins.erase(from);
    }
    for (auto& [composite, parts] : origins)
        for (auto& o : parts) {
            if (o.id == from) o.id = to;
            if (o.previous == from) o.previous = to;
        }
}

void setBehaviours(Document& doc, const std::string& id, const Behaviours& b) {
    Commit commit(doc);
    commit.modify(id).behaviours = b;
    commit.push("Change behaviours of " + id);
}

void runAction(Document& doc, const std::string& id, const std::string& action) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    std::string label = action;
    for (const auto& a : guarded(c, "listing the operations of", [&] { return c.actions(); }))
        if (a.key == action) label = a.label;
    if (!guarded(c, "running '" + action + "' on", [&] { return c.runAction(action); }))
        throw Error("component '" + id + "' has no operation '" + action + "'");
    commit.push(label + " (" + id + ")");
}

std::string group(Document& doc, const Ids& ids, const std::string& wanted, const Registry& registry) {
    if (ids.size() < 1) throw Error("select the components to group");
    Commit commit(doc);
    Face& f = commit.face();
    ComponentPtr composite = registry.createGroup();
    composite->id = uniqueComponentId(f, wanted.empty() ? "group" : wanted);
    std::size_t at = f.components().size();
    auto* kids = composite->mutableChildren();
    if (!kids) throw Error("the " + composite->type().displayName + " type holds no components");
    // Where each part was, so that ungrouping puts it back (see ungroup).
    std::vector<Document::GroupOrigin> origins;
    std::string previous; // the top-level component drawn just before, among those staying
    for (const auto& c : f.components()) {
        if (std::find(ids.begin(), ids.end(), c->id) == ids.end()) {
            previous = c->id;
            continue;
        }
        if (kids->empty()) {
            composite->layer = c->layer;
            at = static_cast<std::size_t>(f.indexOf(c->id));
        }
        origins.push_back({c->id, c->layer, previous});
        kids->push_back(c);
    }
    if (kids->size() != ids.size()) throw Error("only top-level components can be grouped");
    for (const auto& id : ids) commit.remove(id);
    std::string id = composite->id;
    commit.add(std::move(composite), std::min(at, f.components().size()));
    commit.push(describe("Group", ids) + " as " + id);
    doc.groupOrigins()[id] = std::move(origins);
    return id;
}

Ids ungroup(Document& doc, const std::string& compositeId) {
    Commit commit(doc);
    Face& f = commit.face();
    int at = f.indexOf(compositeId);
    if (at < 0) throw Error("the face has no top-level component '" + compositeId + "'");
    ComponentPtr composite = f.components()[static_cast<std::size_t>(at)];
    if (composite->children().empty()) throw Error("'" + compositeId + "' is not a composite");
    if (composite->behaviours.animated())
        throw Error("'" + compositeId + "' moves, scales or hides by parameter; its parts cannot take that over");
    Affine placement = composite->childTransform();
    commit.remove(compositeId);
    // A composite grouped in this session remembers where its parts were: each goes back to
    // its layer, after the component it followed (when that is still there). Otherwise the
    // parts take the composite's layer and place, so that the face looks the same.
    const std::vector<Document::GroupOrigin>* origins = nullptr;
    if (auto it = doc.groupOrigins().find(compositeId); it != doc.groupOrigins().end() && it->second.size() == composite->children().size()) {
        origins = &it->second;
        for (std::size_t i = 0; i < origins->size(); ++i)
            if ((*origins)[i].id != composite->children()[i]->id) origins = nullptr;
        if (!origins) doc.groupOrigins().erase(it);
    }
    Ids out;
    std::size_t index = static_cast<std::size_t>(at);
    for (std::size_t i = 0; i < composite->children().size(); ++i) {
        ComponentPtr copy = clone(*composite->children()[i]);
        if (!placement.isIdentity()) copy->transformRest(placement);
        std::size_t where = index++;
        if (origins) {
            const auto& o = (*origins)[i];
            copy->layer = o.layer;
            const int after = o.previous.empty() ? -1 : f.indexOf(o.previous);
            if (o.previous.empty()) where = 0;
            else if (after >= 0) where = static_cast<std::size_t>(after) + 1;
            index = where + 1;
        } else {
            copy->layer = composite->layer;
        }
        out.push_back(copy->id);
        commit.add(std::move(copy), std::min(where, f.components().size()));
    }
    commit.push("Ungroup " + compositeId);
    return out;
}

std::string copyComponents(const Document& doc, const Ids& ids) {
    requireAny(ids);
    Part part = makePart(doc.face(), ids, "clipboard");
    return writeXmlText(partToXml(part, std::filesystem::current_path()));
}

Ids pasteComponents(Document& doc, const std::string& clipboard, Point offset, const Registry& registry) {
    Part part = readPart(readXmlText(clipboard, "clipboard"), registry, std::filesystem::current_path());
    Commit commit(doc);
    Face& f = commit.face();
    for (const auto& p : part.parameters.parameters()) {
        const Parameter* mine = f.profile.find(p.id);
        if (!mine) f.profile.add(p);
        else if (!(*mine == p)) throw Error("the face's parameter '" + p.id + "' differs from the copied one");
    }
    Ids out;
    std::vector<std::string> taken;
    for (const auto& c : part.components) {
        ComponentPtr copy = clone(*c);
        makeIdsUnique(f, *copy, taken);
        if (offset != Point{}) copy->transformRest(Affine::translation(offset.x, offset.y));
        out.push_back(copy->id);
        commit.add(std::move(copy));
    }
    commit.push(out.size() == 1 ? "Paste " + out.front() : "Paste " + std::to_string(out.size()) + " components");
    return out;
}

Ids duplicateComponents(Document& doc, const Ids& ids, Point offset, const Registry& registry) {
    return pasteComponents(doc, copyComponents(doc, ids), offset, registry);
}

Ids cutComponents(Document& doc, const Ids& ids, std::string& clipboard) {
    clipboard = copyComponents(doc, ids);
    removeComponents(doc, ids);
    return ids;
}

} // namespace chartoon::core
