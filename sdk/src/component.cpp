#include <chartoon/component.hpp>
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/property.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon {

Component::~Component() = default;

const std::string& Component::typeId() const { return type_->id; }
int Component::typeVersion() const { return type_->version; }

void Component::check(const XmlReader&, Diagnostics&) const {}

bool Component::animated() const {
    if (behaviours.animated()) return true;
    for (const auto& c : children())
        if (c->animated()) return true;
    for (const auto& p : points)
        if ((p.kind == PointKind::Master && p.driven()) || p.kind == PointKind::Slave) return true;
    return false;
}

std::vector<std::string> Component::editableLists() const { return {}; }
std::vector<ControlPoint>* Component::editablePoints(std::string_view list) { return list.empty() ? &points : nullptr; }
void Component::editedPoint(std::string_view, std::size_t) {}

namespace {

std::string listName(std::string_view list) { return list.empty() ? std::string("points") : std::string(list) + " points"; }

} // namespace

void Component::insertPoint(std::string_view list, std::size_t index, const ControlPoint& p) {
    std::vector<ControlPoint>* pts = editablePoints(list);
    if (!pts) throw Error("component '" + id + "' has no " + listName(list));
    if (pts->size() >= limits::pointCount)
        throw Error("component '" + id + "' already has " + std::to_string(pts->size()) + " " + listName(list) + ", the most a component may have");
    index = std::min(index, pts->size());
    pts->insert(pts->begin() + static_cast<std::ptrdiff_t>(index), p);
}

void Component::removePoint(std::string_view list, std::size_t index) {
    std::vector<ControlPoint>* pts = editablePoints(list);
    if (!pts) throw Error("component '" + id + "' has no " + listName(list));
    if (index >= pts->size())
        throw Error("component '" + id + "' has no point " + std::to_string(index) + " in its " + listName(list) + " (it has " +
                    std::to_string(pts->size()) + ")");
    pts->erase(pts->begin() + static_cast<std::ptrdiff_t>(index));
}

bool Component::hasSegments(std::string_view) const { return false; }
int Component::segmentCount(std::string_view) const { return 0; }
bool Component::segmentFlag(std::string_view, int, SegmentFlag) const { return false; }

void Component::setSegmentFlag(std::string_view list, int, SegmentFlag, bool) {
    throw Error("component '" + id + "' (" + type().displayName + ") has no segments in its " + listName(list));
}

std::string Component::placeDefault(Point centre, double) {
    if (points.empty()) return "the " + type().displayName + " type offers no shape to start from";
    double x0 = points.front().rest.x, x1 = x0, y0 = points.front().rest.y, y1 = y0;
    for (const auto& p : points) {
        x0 = std::min(x0, p.rest.x), x1 = std::max(x1, p.rest.x);
        y0 = std::min(y0, p.rest.y), y1 = std::max(y1, p.rest.y);
    }
    transformRest(Affine::translation(centre.x - (x0 + x1) / 2, centre.y - (y0 + y1) / 2));
    return {};
}

std::vector<ComponentAction> Component::actions() const { return {}; }
bool Component::runAction(std::string_view) { return false; }

std::span<const ComponentPtr> Component::children() const { return {}; }
std::vector<ComponentPtr>* Component::mutableChildren() { return nullptr; }
Affine Component::childTransform() const { return {}; }

void Component::transformRest(const Affine& m) {
    const bool axisAligned = m.b == 0 && m.c == 0;
    auto mapX = [&](double x) { return m.a * x + m.e; };
    auto mapY = [&](double y) { return m.d * y + m.f; };
    for (auto& p : points) {
        if (!axisAligned && p.driven())
            throw Error("component '" + id + "' has driven points; it can be moved, scaled and flipped but not rotated or sheared");
        p.rest = m.apply(p.rest);
        if (p.x.active()) { p.x.atMin = mapX(p.x.atMin); p.x.atMax = mapX(p.x.atMax); }
        if (p.y.active()) { p.y.atMin = mapY(p.y.atMin); p.y.atMax = mapY(p.y.atMax); }
        p.step *= std::sqrt(std::abs(m.determinant()));
    }
    Behaviours& b = behaviours;
    if (!axisAligned && (b.translateX.active() || b.translateY.active() || b.scaleX.active() || b.scaleY.active()))
        throw Error("component '" + id + "' moves or scales by parameter; it can be moved, scaled and flipped but not rotated or sheared");
    // Offsets scale with the map; scale factors are ratios and stay.
    b.translateX.atMin *= m.a; b.translateX.atMax *= m.a;
    b.translateY.atMin *= m.d; b.translateY.atMax *= m.d;
    // The anchor is the scale behaviour's: without one it means nothing and stays where it is
    // (moved with every edit it would wander off to numbers nobody chose).
    if (b.scaleX.active() || b.scaleY.active()) b.scaleAnchor = m.apply(b.scaleAnchor);
}

void Component::renameReferences(const Renamer& r) {
    auto param = [&](std::string& p) {
        if (!p.empty() && r.parameter) p = r.parameter(p);
    };
    for (auto& p : points) {
        param(p.x.parameter);
        param(p.y.parameter);
        if (p.kind == PointKind::Slave && r.component) {
            auto slash = p.master.find('/');
            if (slash != std::string::npos) p.master = r.component(p.master.substr(0, slash)) + p.master.substr(slash);
        }
    }
    param(behaviours.translateX.parameter);
    param(behaviours.translateY.parameter);
    param(behaviours.scaleX.parameter);
    param(behaviours.scaleY.parameter);
    param(behaviours.visibility.parameter);
}

void Component::collectParameters(std::vector<std::string>& out) const {
    auto add = [&](const std::string& p) {
        if (!p.empty() && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    };
    for (const auto& p : points) {
        add(p.x.parameter);
        add(p.y.parameter);
    }
    add(behaviours.translateX.parameter);
    add(behaviours.translateY.parameter);
    add(behaviours.scaleX.parameter);
    add(behaviours.scaleY.parameter);
    add(behaviours.visibility.parameter);
    for (const auto& c : children()) c->collectParameters(out);
}

const ControlPoint* Component::findPoint(std::string_view pointId) const {
    int i = indexOfPoint(pointId);
    return i < 0 ? nullptr : &points[static_cast<std::size_t>(i)];
}

int Component::indexOfPoint(std::string_view pointId) const {
    for (std::size_t i = 0; i < points.size(); ++i)
        if (points[i].id == pointId) return static_cast<int>(i);
    return -1;
}

std::vector<PropertySpec> styleProperties() {
    using K = PropertySpec::Kind;
    return {
        {"filled", "Filled", K::Boolean, 0, 0, {}, "Fill the inside of the outline"},
        {"fill", "Fill colour", K::Colour, 0, 0, {}, ""},
        {"stroke", "Line colour", K::Colour, 0, 0, {}, ""},
        {"stroke-width", "Line width", K::Number, 0, 100, {}, "0 draws no outline"},
        {"opacity", "Opacity", K::Number, 0, 1, {}, ""},
        {"hidden", "Hidden for good", K::Boolean, 0, 0, {}, "Kept in the file but never drawn (shown faintly in the editor)"},
    };
}

std::optional<std::string> Component::property(std::string_view key) const {
    if (key == "filled") return std::string(style.filled ? "true" : "false");
    if (key == "fill") return style.fill.toString();
    if (key == "stroke") return style.stroke.toString();
    if (key == "stroke-width") return formatNumber(style.strokeWidth);
    if (key == "opacity") return formatNumber(style.opacity);
    if (key == "hidden") return std::string(hidden ? "true" : "false");
    return std::nullopt;
}

bool Component::setProperty(std::string_view key, std::string_view value) {
    if (key == "filled" || key == "hidden") {
        if (value != "true" && value != "false") return false;
        (key == "filled" ? style.filled : hidden) = value == "true";
        return true;
    }
    if (key == "fill" || key == "stroke") {
        auto c = Colour::parse(value);
        if (!c) return false;
        (key == "fill" ? style.fill : style.stroke) = *c;
        return true;
    }
    if (key == "stroke-width" || key == "opacity") {
        auto v = parseNumber(value);
        if (!v || *v < 0 || (key == "opacity" && *v > 1)) return false;
        (key == "opacity" ? style.opacity : style.strokeWidth) = *v;
        return true;
    }
    return false;
}

namespace {

// The deleter runs `delete` (the plugin's destructor) first and only then lets go of the
// type, which may hold the last reference to the plugin's library.
ComponentPtr adopt(Component* raw, std::shared_ptr<const ComponentType> type) {
    return ComponentPtr(raw, [keep = std::move(type)](Component* c) mutable {
        delete c;
        keep.reset();
    });
}

} // namespace

ComponentPtr clone(const Component& c) {
    Component* raw = guarded(c, "copying", [&] { return c.cloneRaw(); });
    if (!raw) throw Error("component type '" + c.typeId() + "' failed to copy a component");
    raw->type_ = c.type_;
    return adopt(raw, c.type_);
}

ComponentPtr Registry::createGroup() const {
    for (const auto& [id, t] : componentTypes_)
        if (t->groupsComponents) return create(id);
    throw Error("no loaded plugin provides a component type that groups components (is the composite plugin missing?)");
}

ComponentPtr Registry::create(std::string_view typeId) const {
    auto it = componentTypes_.find(typeId);
    if (it == componentTypes_.end()) throw Error("unknown component type '" + std::string(typeId) + "'");
    Component* raw = nullptr;
    try {
        raw = it->second->create();
    } catch (const std::exception& e) {
        throw Error("component type '" + std::string(typeId) + "' failed to create a component: " + e.what());
    } catch (...) {
        throw Error("component type '" + std::string(typeId) + "' failed to create a component");
    }
    if (!raw) throw Error("component type '" + std::string(typeId) + "' created nothing");
    raw->type_ = it->second;
    return adopt(raw, it->second);
}

} // namespace chartoon

namespace chartoon {

void rethrowFromComponentType(const Component& c, std::string_view what) {
    const ComponentType& type = c.type();
    const std::string who = "component type '" + type.id + "'" + (type.pluginId.empty() ? std::string() : " (plugin '" + type.pluginId + "')");
    try {
        throw;
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(who + " failed while " + std::string(what) + " '" + c.id + "': " + e.what());
    } catch (...) {
        throw Error(who + " failed while " + std::string(what) + " '" + c.id + "' (with an exception that is not a std::exception)");
    }
}

} // namespace chartoon
