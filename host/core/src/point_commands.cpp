#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/error.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

namespace chartoon::core {
namespace {

ControlPoint& pointOf(Component& c, std::size_t index) {
    if (index >= c.points.size())
        throw Error("component '" + c.id + "' has no point " + std::to_string(index) + " (it has " + std::to_string(c.points.size()) + ")");
    return c.points[index];
}

std::string pointName(const Component& c, std::size_t index) {
    const ControlPoint& p = c.points[index];
    return c.id + " point " + (p.id.empty() ? std::to_string(index) : p.id);
}

} // namespace

void addPoint(Document& doc, const std::string& id, std::size_t index, const ControlPoint& p) {
    addListPoint(doc, id, "", index, p);
}

void addListPoint(Document& doc, const std::string& id, const std::string& list, std::size_t index, const ControlPoint& p) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    guarded(c, "adding a point to", [&] { c.insertPoint(list, index, p); });
    commit.push("Add a " + std::string(toString(p.kind)) + " point to " + id + (list.empty() ? "" : " (" + list + ")"));
}

void movePoint(Document& doc, const std::string& id, std::size_t index, Point rest, const std::string& mergeKey) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    ControlPoint& p = pointOf(c, index);
    Point d = rest - p.rest;
    p.rest = rest;
    if (p.x.active()) { p.x.atMin += d.x; p.x.atMax += d.x; }
    if (p.y.active()) { p.y.atMin += d.y; p.y.atMax += d.y; }
    commit.push("Move " + pointName(c, index), mergeKey);
}

void moveListPoint(Document& doc, const std::string& id, const std::string& list, std::size_t index, Point rest,
                   const std::string& mergeKey) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    std::vector<ControlPoint>* pts = c.editablePoints(list);
    if (!pts) throw Error("component '" + id + "' has no " + list + " points to edit");
    if (index >= pts->size()) throw Error("component '" + id + "' has no " + list + " point " + std::to_string(index));
    (*pts)[index].rest = rest;
    guarded(c, "moving a point of", [&] { c.editedPoint(list, index); });
    commit.push("Move " + id + " " + list + " point " + std::to_string(index), mergeKey);
}

void deletePoint(Document& doc, const std::string& id, std::size_t index) { deleteListPoint(doc, id, "", index); }

void deleteListPoint(Document& doc, const std::string& id, const std::string& list, std::size_t index) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    const std::string name = list.empty() && index < c.points.size() ? pointName(c, index) : id + " " + list + " point " + std::to_string(index);
    guarded(c, "removing a point from", [&] { c.removePoint(list, index); });
    commit.push("Delete " + name);
}

void setPointKind(Document& doc, const std::string& id, std::size_t index, PointKind kind, const std::string& master) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    ControlPoint& p = pointOf(c, index);
    if (kind != PointKind::Master) p.x = p.y = Drive{};
    p.master = kind == PointKind::Slave ? master : std::string();
    if (kind == PointKind::Slave && master.empty()) throw Error("a slave point needs a master");
    p.kind = kind;
    commit.push("Make " + pointName(c, index) + " " + std::string(toString(kind)));
}

void setPointDrive(Document& doc, const std::string& id, std::size_t index, char axis, const Drive& d,
                   const std::string& mergeKey) {
    if (axis != 'x' && axis != 'y') throw Error("the axis is x or y");
    Commit commit(doc);
    Component& c = commit.modify(id);
    ControlPoint& p = pointOf(c, index);
    if (d.active() && p.kind != PointKind::Master) throw Error(pointName(c, index) + " is not a master point; only masters have ranges");
    (axis == 'x' ? p.x : p.y) = d;
    commit.push(d.active() ? "Set the " + std::string(1, axis) + " range of " + pointName(c, index)
                           : "Remove the " + std::string(1, axis) + " range of " + pointName(c, index),
                mergeKey);
}

void makeMaster(Document& doc, const std::string& id, std::size_t index, const MasterSetup& setup) {
    Commit step(doc);
    if (setup.create) addParameter(doc, *setup.create);
    setPointKind(doc, id, index, PointKind::Master);
    setPointDrive(doc, id, index, setup.axis, Drive{setup.parameter, setup.atMin, setup.atMax});
    const Component& c = *step.face().find(id);
    step.push("Make " + pointName(c, index) + " a master of " + setup.parameter);
}

void setPointGranularity(Document& doc, const std::string& id, std::size_t index, double step) {
    if (step < 0) throw Error("granularity must not be negative");
    Commit commit(doc);
    Component& c = commit.modify(id);
    pointOf(c, index).step = step;
    commit.push("Set the granularity of " + pointName(c, index));
}

void setPointLabel(Document& doc, const std::string& id, std::size_t index, const std::string& label) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    pointOf(c, index).label = label;
    commit.push("Label " + pointName(c, index));
}

void setPointId(Document& doc, const std::string& id, std::size_t index, const std::string& pointId) {
    if (pointId.find('/') != std::string::npos) throw Error("a point id cannot contain '/'");
    Commit commit(doc);
    Component& c = commit.modify(id);
    ControlPoint& p = pointOf(c, index);
    const std::string old = p.id;
    p.id = pointId;
    if (!old.empty()) {
        // Slaves that name it follow: "old" in the same component, "component/old" anywhere.
        for (auto& q : c.points)
            if (q.kind == PointKind::Slave && q.master == old) q.master = pointId;
        const std::string from = id + "/" + old, to = id + "/" + pointId;
        std::vector<std::string> users;
        for (const auto& n : commit.face().nodes())
            for (const auto& q : n.component->points)
                if (q.kind == PointKind::Slave && q.master == from) users.push_back(n.component->id);
        for (const auto& u : users)
            for (auto& q : commit.modify(u).points)
                if (q.kind == PointKind::Slave && q.master == from) q.master = to;
    }
    commit.push("Rename " + id + " point " + (old.empty() ? std::to_string(index) : old) + " to " + pointId);
}

void setSegmentFlag(Document& doc, const std::string& id, const std::string& list, int segment, SegmentFlag flag, bool on) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    if (!c.hasSegments(list))
        throw Error("component '" + id + "' (" + c.type().displayName + ") has no segments" + (list.empty() ? "" : " in its " + list));
    guarded(c, "changing a segment of", [&] { c.setSegmentFlag(list, segment, flag, on); });
    const char* what = flag == SegmentFlag::Smooth ? "smooth" : "invisible";
    commit.push(std::string(on ? "Make" : "Unmake") + " " + (list.empty() ? "" : list + " ") + "segment " + std::to_string(segment) +
                " of " + id + " " + what);
}

} // namespace chartoon::core
