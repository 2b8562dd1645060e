#include <chartoon/error.hpp>
#include <chartoon/face.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <unordered_map>

namespace chartoon {

Face::Face(const Face& o)
    : name(o.name), width(o.width), height(o.height), background(o.background), profile(o.profile),
      sourceFile(o.sourceFile), order_(o.order_), bound_(o.bound_) {
    components_.reserve(o.components_.size());
    for (const auto& c : o.components_) components_.push_back(clone(*c));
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

const Component* Face::find(std::string_view id) const {
    int i = indexOf(id);
    return i < 0 ? nullptr : components_[static_cast<std::size_t>(i)].get();
}

Component* Face::find(std::string_view id) {
    int i = indexOf(id);
    return i < 0 ? nullptr : components_[static_cast<std::size_t>(i)].get();
}

namespace {

struct Checker {
    Face& face;
    Diagnostics& out;
    XmlReader reader;

    void problem(int line, const std::string& message) { out.add(face.sourceFile, line, message); }

    void resolve(Drive& d, int line, const std::string& what, double rest) {
        d.parameterIndex = -1;
        if (!d.active()) return;
        auto idx = face.profile.indexOf(d.parameter);
        if (!idx) {
            problem(line, what + " refers to the unknown parameter '" + d.parameter + "'");
            return;
        }
        d.parameterIndex = static_cast<int>(*idx);
        if (!d.contains(rest))
            problem(line, what + ": the range [" + formatNumber(d.low()) + ", " + formatNumber(d.high()) +
                              "] does not contain its rest value " + formatNumber(rest));
    }
};

} // namespace

void Face::check(Diagnostics& out) {
    bound_ = false;
    Checker ck{*this, out, XmlReader(sourceFile)};
    if (!(width > 0) || !(height > 0)) ck.problem(0, "the canvas needs a positive width and height");

    std::unordered_map<std::string, int> firstLine;
    for (auto& cp : components_) {
        Component& c = *cp;
        if (c.id.empty()) ck.problem(c.line, "a component of type '" + c.typeId() + "' has no id");
        else if (auto [it, fresh] = firstLine.emplace(c.id, c.line); !fresh)
            ck.problem(c.line, "duplicate component id '" + c.id + "' (first used at line " + std::to_string(it->second) + ")");
    }

    for (std::size_t ci = 0; ci < components_.size(); ++ci) {
        Component& c = *components_[ci];
        const std::string who = "component '" + c.id + "'";
        std::unordered_map<std::string, int> pointLines;
        for (auto& p : c.points) {
            int line = p.line ? p.line : c.line;
            std::string what = who + " point" + (p.id.empty() ? "" : " '" + p.id + "'");
            if (!p.id.empty()) {
                if (p.id.find('/') != std::string::npos) ck.problem(line, what + ": a point id cannot contain '/'");
                if (auto [it, fresh] = pointLines.emplace(p.id, line); !fresh)
                    ck.problem(line, "duplicate point id '" + p.id + "' in " + who + " (first at line " + std::to_string(it->second) + ")");
            }
            if (p.kind != PointKind::Master && p.driven())
                ck.problem(line, what + " is " + std::string(toString(p.kind)) + " but driven by a parameter; only a master point can be");
            ck.resolve(p.x, line, what + " x", p.rest.x);
            ck.resolve(p.y, line, what + " y", p.rest.y);
        }
        // Slaves, once every point id is known.
        for (auto& p : c.points) {
            p.masterComponent = p.masterPoint = -1;
            if (p.kind != PointKind::Slave) continue;
            int line = p.line ? p.line : c.line;
            std::string what = who + " slave point" + (p.id.empty() ? "" : " '" + p.id + "'");
            if (p.master.empty()) {
                ck.problem(line, what + " has no master");
                continue;
            }
            std::string compId = c.id, pointId = p.master;
            if (auto slash = p.master.find('/'); slash != std::string::npos) {
                compId = p.master.substr(0, slash);
                pointId = p.master.substr(slash + 1);
            }
            int mc = compId == c.id ? static_cast<int>(ci) : indexOf(compId);
            if (mc < 0) {
                ck.problem(line, what + ": its master '" + p.master + "' names no component '" + compId + "'");
                continue;
            }
            const Component& owner = *components_[static_cast<std::size_t>(mc)];
            int mp = owner.indexOfPoint(pointId);
            if (mp < 0) {
                ck.problem(line, what + ": its master '" + p.master + "' is not a point of component '" + compId + "'");
                continue;
            }
            if (owner.points[static_cast<std::size_t>(mp)].kind != PointKind::Master) {
                ck.problem(line, what + ": its master '" + p.master + "' is a " +
                                     std::string(toString(owner.points[static_cast<std::size_t>(mp)].kind)) +
                                     " point, not a master");
                continue;
            }
            p.masterComponent = mc;
            p.masterPoint = mp;
        }
        Behaviours& b = c.behaviours;
        ck.resolve(b.translateX, c.line, who + " translate x", 0);
        ck.resolve(b.translateY, c.line, who + " translate y", 0);
        ck.resolve(b.scaleX, c.line, who + " scale x", 1);
        ck.resolve(b.scaleY, c.line, who + " scale y", 1);
        b.visibility.parameterIndex = -1;
        if (b.visibility.active()) {
            if (auto idx = profile.indexOf(b.visibility.parameter))
                b.visibility.parameterIndex = static_cast<int>(*idx);
            else
                ck.problem(c.line, who + " visibility refers to the unknown parameter '" + b.visibility.parameter + "'");
        }
        if (c.layer.background() && c.animated())
            ck.problem(c.line, who + " is animated but sits in background layer " + c.layer.toString() +
                                   "; background layers hold static components only (use a foreground layer fg0–fg9)");
        try {
            c.check(ck.reader, out);
        } catch (const Error& e) {
            out.add(e);
        } catch (const std::exception& e) {
            ck.problem(c.line, who + ": its type failed to check it: " + e.what());
        }
    }

    order_.resize(components_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
        return components_[static_cast<std::size_t>(a)]->layer.order() < components_[static_cast<std::size_t>(b)]->layer.order();
    });
    bound_ = out.empty();
}

void Face::bind() {
    Diagnostics d;
    check(d);
    d.throwIfAny();
}

} // namespace chartoon
