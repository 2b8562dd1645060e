#include <chartoon/contour.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/error.hpp>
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

// Keeps segment lists (smooth, invisible) attached to the same segments when a point is
// inserted at (or removed from) `index`; segment i joins points i and i+1.
void shiftSegments(Component& c, std::size_t index, bool inserted) {
    for (const char* key : {"smooth", "invisible"}) {
        auto text = c.property(key);
        if (!text) continue;
        auto ranges = IndexRanges::parse(*text);
        if (!ranges) continue;
        IndexRanges out;
        const int at = static_cast<int>(index);
        for (int s = 0; s <= ranges->maxIndex(); ++s) {
            if (!ranges->contains(s)) continue;
            if (inserted) {
                if (s < at - 1) out.add(s, s);
                else if (s == at - 1) out.add(s, s + 1); // the split segment keeps its look on both halves
                else out.add(s + 1, s + 1);
            } else {
                if (s < at - 1) out.add(s, s);
                else if (s == at - 1 || s == at) { if (at - 1 >= 0) out.add(at - 1, at - 1); }
                else out.add(s - 1, s - 1);
            }
        }
        // Segments past the end (a polyline's last point removed) are dropped.
        const int n = static_cast<int>(c.points.size());
        IndexRanges kept;
        for (int s = 0; s <= out.maxIndex(); ++s)
            if (out.contains(s) && s < n) kept.add(s, s);
        c.setProperty(key, kept.toString());
    }
}

} // namespace

// A component whose points drive another list (a skeleton and its body): its segment lists
// belong to that list, and its binding names its points by number, so a point added or
// removed means binding anew.
bool drivesAnotherList(Component& c) { return c.editablePoints("body") != nullptr; }

void addPoint(Document& doc, const std::string& id, std::size_t index, const ControlPoint& p) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    if (index > c.points.size()) index = c.points.size();
    c.points.insert(c.points.begin() + static_cast<std::ptrdiff_t>(index), p);
    const bool skeleton = drivesAnotherList(c);
    if (skeleton) c.runAction("rebind");
    else shiftSegments(c, index, true);
    commit.push("Add a " + std::string(toString(p.kind)) + " point to " + id + (skeleton ? " (its body bound anew)" : ""));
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
    c.editedPoint(list, index);
    commit.push("Move " + id + " " + list + " point " + std::to_string(index), mergeKey);
}

void deletePoint(Document& doc, const std::string& id, std::size_t index) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    pointOf(c, index);
    std::string name = pointName(c, index);
    c.points.erase(c.points.begin() + static_cast<std::ptrdiff_t>(index));
    const bool skeleton = drivesAnotherList(c);
    if (skeleton) c.runAction("rebind");
    else shiftSegments(c, index, false);
    commit.push("Delete " + name + (skeleton ? " (the body bound anew)" : ""));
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

namespace {

void setSegmentFlag(Document& doc, const std::string& id, int segment, bool on, const char* key, const char* what) {
    Commit commit(doc);
    Component& c = commit.modify(id);
    auto text = c.property(key);
    if (!text) throw Error("component '" + id + "' has no segments to make " + what);
    auto ranges = IndexRanges::parse(*text);
    if (!ranges) ranges = IndexRanges{};
    if (on) ranges->add(segment, segment);
    else ranges->remove(segment);
    c.setProperty(key, ranges->toString());
    commit.push(std::string(on ? "Make" : "Unmake") + " segment " + std::to_string(segment) + " of " + id + " " + what);
}

} // namespace

void setSegmentSmooth(Document& doc, const std::string& id, int segment, bool on) {
    setSegmentFlag(doc, id, segment, on, "smooth", "smooth");
}

void setSegmentInvisible(Document& doc, const std::string& id, int segment, bool on) {
    setSegmentFlag(doc, id, segment, on, "invisible", "invisible");
}

} // namespace chartoon::core
