#include <chartoon/plugin_call.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <chartoon/face_io.hpp>
#include <chartoon/input_file.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

namespace chartoon {

Face::Face(const Face& o)
    : name(o.name), width(o.width), height(o.height), background(o.background), profile(o.profile),
      sourceFile(o.sourceFile) {
    components_.reserve(o.components_.size());
    for (const auto& c : o.components_) components_.push_back(clone(*c));
    // The node list points into the components, so the copy binds anew.
    if (o.bound_) bind();
}

Face& Face::operator=(const Face& o) {
    if (this != &o) {
        Face copy(o);
        *this = std::move(copy);
    }
    return *this;
}

void Face::add(ComponentPtr c) { insert(components_.size(), std::move(c)); }

void Face::insert(std::size_t index, ComponentPtr c) {
    components_.insert(components_.begin() + static_cast<std::ptrdiff_t>(std::min(index, components_.size())), std::move(c));
    bound_ = false;
}

ComponentPtr Face::removeAt(std::size_t index) {
    ComponentPtr c = components_.at(index);
    components_.erase(components_.begin() + static_cast<std::ptrdiff_t>(index));
    bound_ = false;
    return c;
}

int Face::indexOf(std::string_view id) const {
    for (std::size_t i = 0; i < components_.size(); ++i)
        if (components_[i]->id == id) return static_cast<int>(i);
    return -1;
}

namespace {

const Component* findIn(const Component& c, std::string_view id) {
    if (c.id == id) return &c;
    for (const auto& child : c.children())
        if (const Component* found = findIn(*child, id)) return found;
    return nullptr;
}

} // namespace

const Component* Face::find(std::string_view id) const {
    for (const auto& c : components_)
        if (const Component* found = findIn(*c, id)) return found;
    return nullptr;
}

Component* Face::find(std::string_view id) { return const_cast<Component*>(std::as_const(*this).find(id)); }

int Face::topLevelIndexOf(std::string_view id) const {
    for (std::size_t i = 0; i < components_.size(); ++i)
        if (findIn(*components_[i], id)) return static_cast<int>(i);
    return -1;
}

int Face::nodeIndex(std::string_view id) const {
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        if (nodes_[i].component->id == id) return static_cast<int>(i);
    return -1;
}

namespace {

struct Checker {
    Face& face;
    Diagnostics& out;
    XmlReader reader;
    std::vector<FaceNode>& nodes;
    const std::set<std::string>& unreadable; // declarations whose problem was reported already
    std::set<std::string> reportedUnknown;

    // What a type refers to beyond the drives the SDK knows (a skeleton drawn while a
    // parameter is in a range) must exist too.
    // Asked of top-level components only (a holder's list includes its parts'), so a deep
    // tree is walked once; an unknown name is then traced down to the part that uses it.
    static std::vector<std::string> parametersOf(const Component& c) {
        std::vector<std::string> used;
        guarded(c, "listing the parameters of", [&] { c.collectParameters(used); });
        return used;
    }
    static const Component& userOf(const Component& c, const std::string& p) {
        for (const auto& child : c.children()) {
            auto used = parametersOf(*child);
            if (std::find(used.begin(), used.end(), p) != used.end()) return userOf(*child, p);
        }
        return c;
    }
    void checkOtherReferences(const Component& c) {
        for (const auto& p : parametersOf(c)) {
            if (face.profile.find(p) || unreadable.count(p) || reportedUnknown.count(p)) continue;
            const Component& user = userOf(c, p);
            problem(user.line, "component '" + user.id + "' refers to the unknown parameter '" + p + "'");
            reportedUnknown.insert(p);
        }
    }

    void problem(int line, const std::string& message) { out.add(face.sourceFile, line, message); }

    void resolve(Drive& d, int line, const std::string& what, double rest) {
        d.parameterIndex = -1;
        if (!d.active()) return;
        auto idx = face.profile.indexOf(d.parameter);
        if (!idx) {
            if (!unreadable.count(d.parameter)) problem(line, what + " refers to the unknown parameter '" + d.parameter + "'");
            reportedUnknown.insert(d.parameter);
            return;
        }
        d.parameterIndex = static_cast<int>(*idx);
        if (!d.contains(rest))
            problem(line, what + ": the range [" + formatNumber(d.low()) + ", " + formatNumber(d.high()) +
                              "] does not contain its rest value " + formatNumber(rest));
    }

    void flatten(Component& c, int parent, int topLevel, int depth) {
        int self = static_cast<int>(nodes.size());
        nodes.push_back({&c, parent, topLevel, depth});
        auto* kids = c.mutableChildren();
        if (!kids || kids->empty()) return;
        // Loading refuses deeper files; this catches faces built deeper in memory, before
        // posing recurses through them.
        if (depth + 1 > limits::compositeDepth) {
            problem(c.line, "component '" + c.id + "': composites are nested more than " +
                                std::to_string(limits::compositeDepth) + " deep");
            return;
        }
        for (auto& k : *kids) flatten(*k, self, topLevel, depth + 1);
    }

    // A step that does not divide the way from the rest to an end cannot reach that end.
    void warnAboutPointStep(const ControlPoint& p, const Drive& d, int line, const std::string& what) {
        if (!(p.step > 0) || !d.active()) return;
        const double rest = &d == &p.x ? p.rest.x : p.rest.y;
        for (double side : {d.high() - rest, rest - d.low()}) {
            const double steps = side / p.step;
            if (std::abs(steps - std::round(steps)) > 1e-6) {
                out.warn(Error(what + ": its step " + formatNumber(p.step) + " does not divide its range [" +
                                   formatNumber(d.low()) + ", " + formatNumber(d.high()) + "] from the rest value " +
                                   formatNumber(rest) + "; the end is not reached",
                               face.sourceFile, line));
                return;
            }
        }
    }

    int nodeOf(const std::string& id) const {
        for (std::size_t i = 0; i < nodes.size(); ++i)
            if (nodes[i].component->id == id) return static_cast<int>(i);
        return -1;
    }

    void checkPoints(Component& c) {
        const std::string who = "component '" + c.id + "'";
        std::unordered_map<std::string, int> pointLines;
        for (auto& p : c.points) {
            int line = p.line ? p.line : c.line;
            std::string what = who + " point" + (p.id.empty() ? "" : " '" + p.id + "'");
            if (!p.id.empty()) {
                if (p.id.find('/') != std::string::npos) problem(line, what + ": a point id cannot contain '/'");
                if (auto [it, fresh] = pointLines.emplace(p.id, line); !fresh)
                    problem(line, "duplicate point id '" + p.id + "' in " + who + " (first at line " + std::to_string(it->second) + ")");
            }
            if (p.kind != PointKind::Master && p.driven())
                problem(line, what + " is " + std::string(toString(p.kind)) + " but driven by a parameter; only a master point can be");
            resolve(p.x, line, what + " x", p.rest.x);
            resolve(p.y, line, what + " y", p.rest.y);
            warnAboutPointStep(p, p.x, line, what + " x");
            warnAboutPointStep(p, p.y, line, what + " y");
        }
    }

    void checkSlaves(Component& c, int self) {
        const std::string who = "component '" + c.id + "'";
        for (auto& p : c.points) {
            p.masterNode = p.masterPoint = -1;
            if (p.kind != PointKind::Slave) continue;
            int line = p.line ? p.line : c.line;
            std::string what = who + " slave point" + (p.id.empty() ? "" : " '" + p.id + "'");
            if (p.master.empty()) {
                problem(line, what + " has no master");
                continue;
            }
            std::string compId = c.id, pointId = p.master;
            if (auto slash = p.master.find('/'); slash != std::string::npos) {
                compId = p.master.substr(0, slash);
                pointId = p.master.substr(slash + 1);
            }
            int mn = compId == c.id ? self : nodeOf(compId);
            if (mn < 0) {
                if (!unreadable.count(compId))
                    problem(line, what + ": its master '" + p.master + "' names no component '" + compId + "'");
                continue;
            }
            const Component& owner = *nodes[static_cast<std::size_t>(mn)].component;
            int mp = owner.indexOfPoint(pointId);
            if (mp < 0) {
                problem(line, what + ": its master '" + p.master + "' is not a point of component '" + compId + "'");
                continue;
            }
            PointKind mk = owner.points[static_cast<std::size_t>(mp)].kind;
            if (mk != PointKind::Master) {
                problem(line, what + ": its master '" + p.master + "' is a " + std::string(toString(mk)) + " point, not a master");
                continue;
            }
            p.masterNode = mn;
            p.masterPoint = mp;
        }
    }

    void checkBehaviours(Component& c) {
        const std::string who = "component '" + c.id + "'";
        Behaviours& b = c.behaviours;
        resolve(b.translateX, c.line, who + " translate x", 0);
        resolve(b.translateY, c.line, who + " translate y", 0);
        resolve(b.scaleX, c.line, who + " scale x", 1);
        resolve(b.scaleY, c.line, who + " scale y", 1);
        b.visibility.parameterIndex = -1;
        if (b.visibility.active()) {
            if (auto idx = face.profile.indexOf(b.visibility.parameter))
                b.visibility.parameterIndex = static_cast<int>(*idx);
            else if (!unreadable.count(b.visibility.parameter)) {
                reportedUnknown.insert(b.visibility.parameter);
                problem(c.line, who + " visibility refers to the unknown parameter '" + b.visibility.parameter + "'");
            }
        }
    }
};

} // namespace

void Face::check(Diagnostics& out) { check(out, {}); }

void Face::check(Diagnostics& out, const std::set<std::string>& alreadyReported) {
    bound_ = false;
    nodes_.clear();
    Checker ck{*this, out, XmlReader(sourceFile), nodes_, alreadyReported, {}};
    for (const auto& p : profile.parameters()) warnAboutStep(p, sourceFile, out);
    if (!(width > 0) || !(height > 0)) ck.problem(0, "the canvas needs a positive width and height");
    for (std::size_t i = 0; i < components_.size(); ++i) ck.flatten(*components_[i], -1, static_cast<int>(i), 0);

    std::size_t pointTotal = 0;
    for (const auto& n : nodes_) pointTotal += n.component->points.size();
    if (pointTotal > limits::pointCount)
        ck.problem(0, "the face has " + std::to_string(pointTotal) + " points; at most " + std::to_string(limits::pointCount) +
                          " are allowed");
    std::unordered_map<std::string, int> firstLine;
    for (const auto& n : nodes_) {
        const Component& c = *n.component;
        if (c.id.empty()) ck.problem(c.line, "a component of type '" + c.typeId() + "' has no id");
        else if (c.id.find('/') != std::string::npos) ck.problem(c.line, "component id '" + c.id + "' cannot contain '/'");
        else if (auto [it, fresh] = firstLine.emplace(c.id, c.line); !fresh)
            ck.problem(c.line, "duplicate component id '" + c.id + "' (first used at line " + std::to_string(it->second) + ")");
    }

    for (std::size_t ni = 0; ni < nodes_.size(); ++ni) {
        Component& c = *nodes_[ni].component;
        ck.checkPoints(c);
        ck.checkSlaves(c, static_cast<int>(ni));
        ck.checkBehaviours(c);
        if (nodes_[ni].parent < 0) ck.checkOtherReferences(c);
        if (nodes_[ni].parent < 0 && c.layer.background() && c.animated())
            ck.problem(c.line, "component '" + c.id + "' is animated but sits in background layer " + c.layer.toString() +
                                   "; background layers hold static components only (use a foreground layer fg0–fg9)");
        try {
            c.check(ck.reader, out);
        } catch (const Error& e) {
            out.add(e);
        } catch (const std::exception& e) {
            ck.problem(c.line, "component '" + c.id + "': its type failed to check it: " + e.what());
        }
    }

    // Leaves in drawing order: top-level components by layer, each one's subtree depth first.
    std::vector<int> tops(components_.size());
    for (std::size_t i = 0; i < tops.size(); ++i) tops[i] = static_cast<int>(i);
    std::stable_sort(tops.begin(), tops.end(), [&](int a, int b) {
        return components_[static_cast<std::size_t>(a)]->layer.order() < components_[static_cast<std::size_t>(b)]->layer.order();
    });
    order_.clear();
    for (int t : tops)
        for (std::size_t ni = 0; ni < nodes_.size(); ++ni)
            if (nodes_[ni].topLevel == t && nodes_[ni].component->children().empty()) order_.push_back(static_cast<int>(ni));
    bound_ = out.empty();
}

void Face::bind() {
    Diagnostics d;
    check(d);
    d.throwIfAny();
}

} // namespace chartoon
