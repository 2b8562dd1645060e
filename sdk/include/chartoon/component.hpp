// The Component interface that every component type implements, in the SDK or a plugin.
#pragma once

#include <chartoon/behaviours.hpp>
#include <chartoon/export.hpp>
#include <chartoon/layer.hpp>
#include <chartoon/point.hpp>
#include <chartoon/style.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace chartoon {

class Component;
class Diagnostics;
class Face;
class XmlReader;
struct ComponentType;
struct PoseContext;
struct PosedComponent;
struct XmlElement;

// Components are shared pointers whose deleter keeps the plugin that made them loaded
// until they are gone.
using ComponentPtr = std::shared_ptr<Component>;

struct CHARTOON_API LoadContext {
    const XmlReader& reader;
    std::filesystem::path baseDirectory; // of the file being read, for relative paths
    // Reads a nested <component> (for types that hold other components).
    std::function<ComponentPtr(const XmlElement&)> readComponent;
};

struct CHARTOON_API SaveContext {
    std::filesystem::path baseDirectory; // of the file being written
    // Writes a nested component as a <component> element.
    std::function<XmlElement(const Component&)> writeComponent;
};

// Renames what a component refers to by id: parameters, and components named by slaves'
// masters ("component/point"). Either function may be empty (no renaming of that kind).
struct CHARTOON_API Renamer {
    std::function<std::string(const std::string&)> parameter;
    std::function<std::string(const std::string&)> component;
};

// What a segment (joining point i to point i+1 of a list) can be: drawn as a spline through
// its points, or not stroked.
enum class SegmentFlag { Smooth, Invisible };

// An operation a component type offers editors (a context-menu entry).
struct CHARTOON_API ComponentAction {
    std::string key;
    std::string label;
};

class CHARTOON_API Component {
public:
    virtual ~Component();

    const ComponentType& type() const { return *type_; }
    const std::string& typeId() const;
    int typeVersion() const;

    // The type-specific part of the file. The SDK reads and writes what every component has
    // (id, layer, style, points, behaviours); a type reads its own attributes and children.
    // `version` is the type version the file was written with.
    virtual void load(const XmlElement& element, const LoadContext& ctx, int version) = 0;
    virtual void save(XmlElement& element, const SaveContext& ctx) const = 0;
    // Type-specific rules (e.g. how many points); reported with the component's line.
    virtual void check(const XmlReader& reader, Diagnostics& out) const;

    // Builds the posed drawables from the posed points (before behaviours; the SDK applies
    // the behaviour transform to the result). Must not change the component.
    virtual void pose(const PoseContext& ctx, std::span<const Point> posedPoints,
                      PosedComponent& out) const = 0;

    // Animated: something in it is driven by a parameter. Such components may not live in a
    // background layer.
    virtual bool animated() const;

    // Components that hold others (composites) expose them here; the SDK poses, checks and
    // searches the whole tree. Children's points are in the holder's local frame, which
    // childTransform() maps into the holder's own (parent's) frame.
    virtual std::span<const ComponentPtr> children() const;
    virtual std::vector<ComponentPtr>* mutableChildren();
    virtual Affine childTransform() const;

    // Moves, scales or flips the rest geometry (points, ranges, behaviours) by m. Components
    // with driven points accept only maps without rotation or shear; throws chartoon::Error
    // otherwise. Types with more geometry override and call the base.
    virtual void transformRest(const Affine& m);

    // Renames referenced parameters and components (see Renamer); types holding more
    // references override and call the base.
    virtual void renameReferences(const Renamer& r);

    // The typed capabilities editors use (docs/architecture.md, "Contracts between host and
    // plugins"): the host knows no type's property keys or action names.
    //
    // Point lists are named: "" is the component's own points; a type may offer further
    // lists (a skeleton's "body"), named as the PosedPointSet it reports.
    virtual std::vector<std::string> editableLists() const;
    // nullptr when there is no such list ("" gives the own points).
    virtual std::vector<ControlPoint>* editablePoints(std::string_view list);
    const std::vector<ControlPoint>* editablePoints(std::string_view list) const {
        return const_cast<Component*>(this)->editablePoints(list); // only looks
    }
    // Called after an editor moved point `index` of a list (a skeleton binds it anew).
    virtual void editedPoint(std::string_view list, std::size_t index);
    // Inserts p before point `index` (clamped to the end) of a list, or removes point
    // `index`, keeping what the type attaches to points in step: segment flags stay on their
    // segments (both halves of a split segment keep its flags), bindings follow. Throws
    // chartoon::Error for an unknown list or index.
    virtual void insertPoint(std::string_view list, std::size_t index, const ControlPoint& p);
    virtual void removePoint(std::string_view list, std::size_t index);

    // Whether consecutive points of a list are joined by segments that take flags (a
    // contour's are; an ellipse's or an image's points are not).
    virtual bool hasSegments(std::string_view list) const;
    virtual int segmentCount(std::string_view list) const; // 0 without segments
    virtual bool segmentFlag(std::string_view list, int segment, SegmentFlag flag) const;
    // Throws chartoon::Error when the list has no such segment.
    virtual void setSegmentFlag(std::string_view list, int segment, SegmentFlag flag, bool on);

    // Gives a new component (fresh from the factory) the shape an editor's palette makes,
    // centred on `centre` and about `size` units across. Returns an empty string when done,
    // or why this type has no such shape ("made by grouping components"). The base keeps
    // the points the factory made, moved to `centre`, and refuses when there are none.
    virtual std::string placeDefault(Point centre, double size);

    // The type's own operations, and running one by key (false: unknown key).
    virtual std::vector<ComponentAction> actions() const;
    virtual bool runAction(std::string_view key);

    // Every parameter this component (and its children) refers to.
    virtual void collectParameters(std::vector<std::string>& out) const;

    // Generic property access for editors; the base class handles the style keys.
    virtual std::optional<std::string> property(std::string_view key) const;
    virtual bool setProperty(std::string_view key, std::string_view value);

    std::string id;
    Layer layer;
    Style style;
    std::vector<ControlPoint> points;
    Behaviours behaviours;
    // Hidden for good (the paper's visibility "set forever"): kept in the file and posed, but
    // never drawn; editors show it ghosted. Visibility by a parameter is in behaviours.
    bool hidden = false;
    int line = 0; // where it was read from, for messages; not part of the document

    const ControlPoint* findPoint(std::string_view pointId) const;
    int indexOfPoint(std::string_view pointId) const;

protected:
    Component() = default;
    Component(const Component&) = default;
    Component& operator=(const Component&) = default;
    virtual Component* cloneRaw() const = 0;

private:
    friend class Registry;
    friend CHARTOON_API ComponentPtr clone(const Component& c);
    std::shared_ptr<const ComponentType> type_;
};

// A deep copy made by the same type (and keeping the same plugin loaded).
CHARTOON_API ComponentPtr clone(const Component& c);

// Implements cloneRaw() for a concrete type.
template <class Derived>
class ComponentBase : public Component {
protected:
    Component* cloneRaw() const override { return new Derived(static_cast<const Derived&>(*this)); }
};

} // namespace chartoon
