// A composite: components (and composites) grouped into a tree that moves, scales and flips
// as a unit through its placement, while its parts stay selectable and editable and keep
// their own parameters.
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/registry.hpp>

namespace chartoon::components {

class CompositeComponent final : public ComponentBase<CompositeComponent> {
public:
    CompositeComponent() = default;
    CompositeComponent(const CompositeComponent& other); // deep: the parts are cloned

    void load(const XmlElement& e, const LoadContext& ctx, int version) override;
    void save(XmlElement& e, const SaveContext& ctx) const override;
    void check(const XmlReader& reader, Diagnostics& out) const override;
    void pose(const PoseContext& ctx, std::span<const Point> pts, PosedComponent& out) const override;
    std::span<const ComponentPtr> children() const override { return parts_; }
    std::vector<ComponentPtr>* mutableChildren() override { return &parts_; }
    Affine childTransform() const override { return placement_; }
    void transformRest(const Affine& m) override;
    void renameReferences(const Renamer& r) override;
    std::optional<std::string> property(std::string_view key) const override;
    bool setProperty(std::string_view key, std::string_view value) override;
    std::string placeDefault(Point, double) override {
        return "a composite is made by grouping components: select them and choose Edit ▸ Group";
    }

    const Affine& placement() const { return placement_; }
    void setPlacement(const Affine& m) { placement_ = m; }
    std::string part; // the .ctpart it was inserted from, if any (for the library)

private:
    std::vector<ComponentPtr> parts_;
    Affine placement_;
};

ComponentType compositeType();

} // namespace chartoon::components
