#include "composite_component.hpp"

#include <chartoon/error.hpp>
#include <chartoon/xml.hpp>

#include <sstream>

namespace chartoon::components {

CompositeComponent::CompositeComponent(const CompositeComponent& o)
    : ComponentBase<CompositeComponent>(o), part(o.part), placement_(o.placement_) {
    parts_.reserve(o.parts_.size());
    for (const auto& p : o.parts_) parts_.push_back(clone(*p));
}

void CompositeComponent::load(const XmlElement& e, const LoadContext& ctx, int) {
    const XmlReader& r = ctx.reader;
    r.rejectOtherChildren(e, {"style", "points", "behaviours", "placement", "components"}, "a composite");
    part = r.string(e, "part");
    if (const XmlElement* c = e.child("placement")) {
        std::istringstream in(r.requireString(*c, "matrix"));
        double v[6];
        for (double& x : v)
            if (!(in >> x)) r.fail(*c, "<placement> matrix needs six numbers: a b c d e f");
        placement_ = {v[0], v[1], v[2], v[3], v[4], v[5]};
        if (!placement_.invertible()) r.fail(*c, "<placement> matrix is not invertible (it would flatten the parts)");
    }
    if (const XmlElement* list = e.child("components"))
        for (const auto& ce : list->children) parts_.push_back(ctx.readComponent(ce));
}

void CompositeComponent::save(XmlElement& e, const SaveContext& ctx) const {
    if (!part.empty()) e.set("part", part);
    if (!placement_.isIdentity()) {
        const Affine& m = placement_;
        e.addChild("placement").set("matrix", formatNumber(m.a) + " " + formatNumber(m.b) + " " + formatNumber(m.c) + " " +
                                                  formatNumber(m.d) + " " + formatNumber(m.e) + " " + formatNumber(m.f));
    }
    XmlElement& list = e.addChild("components");
    for (const auto& p : parts_) list.add(ctx.writeComponent(*p));
}

void CompositeComponent::check(const XmlReader& r, Diagnostics& out) const {
    if (parts_.empty()) out.add(r.file(), line, "composite '" + id + "' holds no components");
    if (!points.empty()) out.add(r.file(), line, "composite '" + id + "' has points of its own; its parts hold the points");
}

void CompositeComponent::pose(const PoseContext&, std::span<const Point>, PosedComponent&) const {}

void CompositeComponent::transformRest(const Affine& m) {
    Component::transformRest(m);
    placement_ = m * placement_;
}

void CompositeComponent::renameReferences(const Renamer& r) {
    Component::renameReferences(r);
    for (auto& p : parts_) p->renameReferences(r);
}

std::optional<std::string> CompositeComponent::property(std::string_view key) const {
    if (key == "part") return part;
    return Component::property(key);
}

bool CompositeComponent::setProperty(std::string_view key, std::string_view value) {
    if (key == "part") {
        part = std::string(value);
        return true;
    }
    return Component::setProperty(key, value);
}

ComponentType compositeType() {
    ComponentType t;
    t.id = "chartoon.composite";
    t.version = 1;
    t.displayName = "Composite";
    t.category = "Composite";
    t.icon = "composite";
    t.description = "Components grouped to move, scale and flip as one; the parts stay editable";
    t.properties = {{"part", "From part", PropertySpec::Kind::Text, 0, 0, {}, "The library part it was inserted from"}};
    t.create = []() -> Component* { return new CompositeComponent(); };
    t.groupsComponents = true;
    return t;
}

} // namespace chartoon::components
