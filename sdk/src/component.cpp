#include <chartoon/component.hpp>
#include <chartoon/error.hpp>
#include <chartoon/property.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

namespace chartoon {

Component::~Component() = default;

const std::string& Component::typeId() const { return type_->id; }
int Component::typeVersion() const { return type_->version; }

void Component::check(const XmlReader&, Diagnostics&) const {}

bool Component::animated() const {
    if (behaviours.animated()) return true;
    for (const auto& p : points)
        if ((p.kind == PointKind::Master && p.driven()) || p.kind == PointKind::Slave) return true;
    return false;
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
    };
}

std::optional<std::string> Component::property(std::string_view key) const {
    if (key == "filled") return std::string(style.filled ? "true" : "false");
    if (key == "fill") return style.fill.toString();
    if (key == "stroke") return style.stroke.toString();
    if (key == "stroke-width") return formatNumber(style.strokeWidth);
    if (key == "opacity") return formatNumber(style.opacity);
    return std::nullopt;
}

bool Component::setProperty(std::string_view key, std::string_view value) {
    if (key == "filled") {
        if (value != "true" && value != "false") return false;
        style.filled = value == "true";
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
    Component* raw = c.cloneRaw();
    if (!raw) throw Error("component type '" + c.typeId() + "' failed to copy a component");
    raw->type_ = c.type_;
    return adopt(raw, c.type_);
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
