// Every editing operation on a face, each one undoable step with a description. They take
// ids (unique face-wide, so a part inside a composite is reached directly) and throw
// chartoon::Error, leaving the document as it was, when the result would be invalid.
#pragma once

#include <chartoon/core/document.hpp>
#include <chartoon/layer.hpp>
#include <chartoon/point.hpp>

#include <optional>
#include <string>
#include <vector>

namespace chartoon {
class Registry;
}

namespace chartoon::core {

using Ids = std::vector<std::string>;

// A component id not used in the face, from `wanted` ("eye" → "eye", "eye-2", …).
std::string uniqueComponentId(const Face& face, const std::string& wanted);

// Components
std::string addComponent(Document& doc, ComponentPtr c); // id made unique; returns it
void removeComponents(Document& doc, const Ids& ids);
void transformComponents(Document& doc, const Ids& ids, const Affine& m, const std::string& description,
                         const std::string& mergeKey = {});
void moveComponents(Document& doc, const Ids& ids, Point delta, const std::string& mergeKey = {});
void scaleComponents(Document& doc, const Ids& ids, double sx, double sy, Point anchor, const std::string& mergeKey = {});
// About the centre of their rest bounds.
void flipComponents(Document& doc, const Ids& ids, bool horizontal);
void setLayer(Document& doc, const Ids& ids, Layer layer);
void raiseComponent(Document& doc, const std::string& id, int steps); // within its layer; negative lowers
void setProperty(Document& doc, const std::string& id, const std::string& key, const std::string& value);
void setBehaviours(Document& doc, const std::string& id, const Behaviours& b);
void runAction(Document& doc, const std::string& id, const std::string& action);
// Renames a component and every reference to it (slaves naming "id/point" anywhere);
// refused when the new id is empty, holds '/' or is taken.
void renameComponent(Document& doc, const std::string& from, const std::string& to);
// Groups top-level components into a new composite; returns its id.
std::string group(Document& doc, const Ids& ids, const std::string& id, const Registry& registry);
// Dissolves a top-level composite; its parts take its placement; returns their ids.
Ids ungroup(Document& doc, const std::string& compositeId);

// Copy and paste go through text (a .ctpart document), as a system clipboard would hold it.
std::string copyComponents(const Document& doc, const Ids& ids);
Ids pasteComponents(Document& doc, const std::string& clipboard, Point offset, const Registry& registry);
Ids duplicateComponents(Document& doc, const Ids& ids, Point offset, const Registry& registry);
Ids cutComponents(Document& doc, const Ids& ids, std::string& clipboard);

// Points (index into the component's points)
void addPoint(Document& doc, const std::string& id, std::size_t index, const ControlPoint& p);
// Moves the rest position; a master's ranges move with it.
void movePoint(Document& doc, const std::string& id, std::size_t index, Point rest, const std::string& mergeKey = {});
void deletePoint(Document& doc, const std::string& id, std::size_t index);
// A point of a list the type names (Component::editableLists(); "" is the own points).
void addListPoint(Document& doc, const std::string& id, const std::string& list, std::size_t index, const ControlPoint& p);
void deleteListPoint(Document& doc, const std::string& id, const std::string& list, std::size_t index);
void moveListPoint(Document& doc, const std::string& id, const std::string& list, std::size_t index, Point rest,
                   const std::string& mergeKey = {});
// To master: no drives yet; to slave: `master` names it; to frozen or fixed: drives dropped.
void setPointKind(Document& doc, const std::string& id, std::size_t index, PointKind kind, const std::string& master = {});
// axis 'x' or 'y'; a drive without a parameter removes it.
void setPointDrive(Document& doc, const std::string& id, std::size_t index, char axis, const Drive& d,
                   const std::string& mergeKey = {});
// Makes a point a master driven along one axis by a parameter (made first when `create`
// holds it), its range [atMin, atMax] around the rest: one undo step.
struct MasterSetup {
    std::optional<Parameter> create; // a new parameter, added to the profile
    std::string parameter;           // the parameter's id (create->id when creating)
    char axis = 'y';
    double atMin = 0, atMax = 0;     // where the point is at the parameter's min and max
};
void makeMaster(Document& doc, const std::string& id, std::size_t index, const MasterSetup& setup);
void setPointGranularity(Document& doc, const std::string& id, std::size_t index, double step);
void setPointLabel(Document& doc, const std::string& id, std::size_t index, const std::string& label);
void setPointId(Document& doc, const std::string& id, std::size_t index, const std::string& pointId);
// Segment `segment` of a list (joining its points segment and segment+1) smooth or
// invisible; refused for types without segments there.
void setSegmentFlag(Document& doc, const std::string& id, const std::string& list, int segment, SegmentFlag flag, bool on);

// The face itself: name, canvas size, background (none: transparent).
void setFaceInfo(Document& doc, const std::string& name, double width, double height, std::optional<Colour> background);

// Parameters
void addParameter(Document& doc, const Parameter& p);
// Several at once, one undoable step (the lip-sync's mouth parameters for a face with none).
void addParameters(Document& doc, const std::vector<Parameter>& ps, const std::string& description);
// Refused while anything still uses it.
void removeParameter(Document& doc, const std::string& id);
// Renames it and every reference to it.
void renameParameter(Document& doc, const std::string& from, const std::string& to);
void setParameterRange(Document& doc, const std::string& id, double min, double neutral, double max, double step);
void setParameterInfo(Document& doc, const std::string& id, const std::string& label, const std::string& group);

} // namespace chartoon::core
