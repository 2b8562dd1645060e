// The Face document: canvas, parameters and components in 10 background and 10
// foreground layers.
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/export.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/style.hpp>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace chartoon {

// One component of the tree in a bound face: top-level components and, depth first, the
// components inside composites.
struct CHARTOON_API FaceNode {
    Component* component = nullptr;
    int parent = -1;   // node index, -1 at top level
    int topLevel = -1; // index in Face::components() of the top-level ancestor (or itself)
    int depth = 0;
};

class CHARTOON_API Face {
public:
    Face() = default;
    Face(const Face& other); // deep: every component is cloned
    Face& operator=(const Face& other);
    Face(Face&&) noexcept = default;
    Face& operator=(Face&&) noexcept = default;

    std::string name;
    double width = 400, height = 500;  // the canvas, in drawing units
    std::optional<Colour> background;  // none: transparent
    Profile profile;
    std::string sourceFile;            // where it was read from, for messages

    const std::vector<ComponentPtr>& components() const noexcept { return components_; }
    // Adds at the end of its layer's drawing order. Call bind() after changes.
    void add(ComponentPtr c);
    void insert(std::size_t index, ComponentPtr c);
    ComponentPtr removeAt(std::size_t index);
    // Anywhere in the tree (ids are unique face-wide).
    const Component* find(std::string_view id) const;
    Component* find(std::string_view id);
    // Top level only; -1 when absent or nested.
    int indexOf(std::string_view id) const;
    // The top-level component holding (or being) `id`; -1 when absent.
    int topLevelIndexOf(std::string_view id) const;
    // Nothing nested: the components a face has directly.
    std::vector<ComponentPtr>& mutableComponents() { bound_ = false; return components_; }

    // Checks every rule of docs/architecture.md ("Model: faces") — unique ids, parameters that exist, ranges that
    // contain their rest values, slaves with masters, no animated component in a background
    // layer, each type's own rules — and resolves references for posing. Throws Error (or
    // ErrorList) naming sourceFile and the lines; on failure the face may not be posed.
    void bind();
    // The same checks without throwing; warnings (steps that do not divide their ranges) go
    // to out's warnings.
    void check(Diagnostics& out);
    // Parameters and components named in alreadyReported had a problem reported while they
    // were read: what refers to them is not blamed again.
    void check(Diagnostics& out, const std::set<std::string>& alreadyReported);
    bool bound() const noexcept { return bound_; }

    // Node indices of the leaves in drawing order: background 0–9, foreground 0–9,
    // insertion order within a layer, depth first inside composites.
    const std::vector<int>& drawingOrder() const noexcept { return order_; }
    // The tree, flattened (valid after bind()).
    const std::vector<FaceNode>& nodes() const noexcept { return nodes_; }
    int nodeIndex(std::string_view id) const;

private:
    std::vector<ComponentPtr> components_;
    std::vector<FaceNode> nodes_;
    std::vector<int> order_;
    bool bound_ = false;
};

} // namespace chartoon
