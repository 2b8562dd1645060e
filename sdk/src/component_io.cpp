#include <chartoon/component_io.hpp>
#include <chartoon/error.hpp>

namespace chartoon {
namespace {

Colour readColour(const XmlElement& e, const XmlReader& r, std::string_view key, Colour fallback) {
    const std::string* v = e.attribute(key);
    if (!v) return fallback;
    auto c = Colour::parse(*v);
    if (!c) r.fail(e, "<" + e.name + "> attribute '" + std::string(key) + "' is not a colour: '" + *v + "' (use #rrggbb)");
    return *c;
}

Drive readDrive(const XmlElement& e, const XmlReader& r) {
    Drive d;
    d.parameter = r.requireString(e, "param");
    if (d.parameter.empty()) r.fail(e, "<" + e.name + "> attribute 'param' is empty");
    d.atMin = r.requireNumber(e, "at-min");
    d.atMax = r.requireNumber(e, "at-max");
    return d;
}

XmlElement driveToXml(const char* name, const Drive& d) {
    XmlElement e(name);
    e.set("param", d.parameter).set("at-min", d.atMin).set("at-max", d.atMax);
    return e;
}

void rejectUnknownChild(const XmlElement& parent, const XmlElement& child, const XmlReader& r) {
    r.fail(child, "unknown element <" + child.name + "> in <" + parent.name + ">");
}

} // namespace

Style readStyle(const XmlElement& e, const XmlReader& r) {
    e.markRead();
    Style s;
    s.filled = r.boolean(e, "filled", s.filled);
    s.fill = readColour(e, r, "fill", s.fill);
    s.stroke = readColour(e, r, "stroke", s.stroke);
    s.strokeWidth = r.number(e, "stroke-width", s.strokeWidth);
    if (s.strokeWidth < 0) r.fail(e, "<style> stroke-width must not be negative");
    s.opacity = r.number(e, "opacity", s.opacity);
    if (s.opacity < 0 || s.opacity > 1) r.fail(e, "<style> opacity must be between 0 and 1");
    return s;
}

XmlElement styleToXml(const Style& s) {
    XmlElement e("style");
    e.setBool("filled", s.filled).set("fill", s.fill.toString()).set("stroke", s.stroke.toString());
    e.set("stroke-width", s.strokeWidth);
    if (s.opacity != 1) e.set("opacity", s.opacity);
    return e;
}

namespace {

// One point; a problem goes to `out` and the point is kept with what could be read, so that
// the checks after reading still see every point (a polygon keeps its count).
ControlPoint readPoint(const XmlElement& pe, const XmlReader& r, Diagnostics& out) {
    ControlPoint p;
    p.line = pe.line;
    out.collect([&] { p.id = r.string(pe, "id"); });
    out.collect([&] { p.master = r.string(pe, "master"); });
    bool knownKind = false;
    out.collect([&] {
        const std::string& kind = r.requireString(pe, "kind");
        auto k = parsePointKind(kind);
        // Reported, then guessed from the rest of the point, so that nothing else is blamed on it.
        p.kind = !p.master.empty() ? PointKind::Slave : !pe.children.empty() ? PointKind::Master : PointKind::Frozen;
        if (!k) r.fail(pe, "unknown point kind '" + kind + "' (master, slave, frozen or fixed)");
        p.kind = *k;
        knownKind = true;
    });
    out.collect([&] { p.rest = {r.requireNumber(pe, "x"), r.requireNumber(pe, "y")}; });
    out.collect([&] { p.label = r.string(pe, "label"); });
    out.collect([&] {
        p.step = r.number(pe, "step", 0);
        if (p.step < 0) {
            p.step = 0;
            r.fail(pe, "<point> step must not be negative");
        }
    });
    if (knownKind) {
        out.collect([&] {
            if (p.kind == PointKind::Slave && p.master.empty())
                r.fail(pe, "slave point '" + p.id + "' has no master (add master=\"point\" or \"component/point\")");
            if (p.kind != PointKind::Slave && !p.master.empty())
                r.fail(pe, "only a slave point has a master; this one is " + std::string(toString(p.kind)));
        });
    }
    for (const auto& de : pe.children) {
        out.collect([&] {
            if (de.name != "x" && de.name != "y") rejectUnknownChild(pe, de, r);
            if (p.kind != PointKind::Master)
                r.fail(de, "a " + std::string(toString(p.kind)) + " point cannot be driven by a parameter; only a master can");
            Drive& d = de.name == "x" ? p.x : p.y;
            if (d.active()) r.fail(de, "<point> has two <" + de.name + "> drives");
            d = readDrive(de, r);
        });
    }
    return p;
}

} // namespace

std::vector<ControlPoint> readPoints(const XmlElement& list, const XmlReader& r, Diagnostics& out) {
    list.markRead();
    std::vector<ControlPoint> pts;
    for (const auto& pe : list.children) {
        if (pe.name != "point") {
            out.add(r.error(pe, "unknown element <" + pe.name + "> in <" + list.name + ">"));
            continue;
        }
        pts.push_back(readPoint(pe, r, out));
    }
    return pts;
}

std::vector<ControlPoint> readPoints(const XmlElement& list, const XmlReader& r) {
    Diagnostics diag;
    auto pts = readPoints(list, r, diag);
    diag.throwIfAny();
    return pts;
}

XmlElement pointsToXml(const std::vector<ControlPoint>& pts, const char* name) {
    XmlElement list(name);
    for (const auto& p : pts) {
        XmlElement& e = list.addChild("point");
        if (!p.id.empty()) e.set("id", p.id);
        e.set("kind", std::string(toString(p.kind))).set("x", p.rest.x).set("y", p.rest.y);
        if (!p.master.empty()) e.set("master", p.master);
        if (!p.label.empty()) e.set("label", p.label);
        if (p.step != 0) e.set("step", p.step);
        if (p.x.active()) e.add(driveToXml("x", p.x));
        if (p.y.active()) e.add(driveToXml("y", p.y));
    }
    return list;
}

Behaviours readBehaviours(const XmlElement& e, const XmlReader& r) {
    e.markRead();
    Behaviours b;
    for (const auto& c : e.children) {
        if (c.name == "translate" || c.name == "scale") {
            const std::string& axis = r.requireString(c, "axis");
            if (axis != "x" && axis != "y") r.fail(c, "<" + c.name + "> axis must be x or y, not '" + axis + "'");
            Drive& d = c.name == "translate" ? (axis == "x" ? b.translateX : b.translateY)
                                             : (axis == "x" ? b.scaleX : b.scaleY);
            if (d.active()) r.fail(c, "a second <" + c.name + " axis=\"" + axis + "\">");
            d = readDrive(c, r);
        } else if (c.name == "anchor") {
            b.scaleAnchor = {r.requireNumber(c, "x"), r.requireNumber(c, "y")};
        } else if (c.name == "visible") {
            if (b.visibility.active()) r.fail(c, "a second <visible>");
            b.visibility.parameter = r.requireString(c, "param");
            b.visibility.from = r.requireNumber(c, "from");
            b.visibility.to = r.requireNumber(c, "to");
            if (b.visibility.from > b.visibility.to) r.fail(c, "<visible> from must not be above to");
        } else {
            rejectUnknownChild(e, c, r);
        }
    }
    return b;
}

XmlElement behavioursToXml(const Behaviours& b) {
    XmlElement e("behaviours");
    auto drive = [&](const char* name, const char* axis, const Drive& d) {
        if (!d.active()) return;
        XmlElement c = driveToXml(name, d);
        c.attributes.insert(c.attributes.begin(), {"axis", axis});
        e.add(std::move(c));
    };
    drive("translate", "x", b.translateX);
    drive("translate", "y", b.translateY);
    drive("scale", "x", b.scaleX);
    drive("scale", "y", b.scaleY);
    if (b.scaleX.active() || b.scaleY.active() || b.scaleAnchor != Point{})
        e.addChild("anchor").set("x", b.scaleAnchor.x).set("y", b.scaleAnchor.y);
    if (b.visibility.active())
        e.addChild("visible").set("param", b.visibility.parameter).set("from", b.visibility.from).set("to", b.visibility.to);
    return e;
}

} // namespace chartoon
