#include <chartoon/error.hpp>
#include <chartoon/face.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>

#include <algorithm>
#include <functional>
#include <set>

namespace chartoon {

Part::Part(const Part& o)
    : name(o.name), description(o.description), parameters(o.parameters), origin(o.origin), sourceFile(o.sourceFile) {
    for (const auto& c : o.components) components.push_back(clone(*c));
}

Part& Part::operator=(const Part& o) {
    if (this != &o) {
        Part copy(o);
        *this = std::move(copy);
    }
    return *this;
}

Bounds restBounds(const Face& face) {
    ParameterValues neutral(face.profile);
    Bounds b;
    for (const auto& pc : pose(face, neutral).components) b.include(pc.bounds());
    return b;
}

namespace {

// The part's components in a face of their own, where they are.
Face facePlacedAsIs(const Part& part) {
    Face f;
    f.name = part.name;
    f.sourceFile = part.sourceFile;
    f.profile = part.parameters;
    for (const auto& c : part.components) {
        ComponentPtr copy = clone(*c);
        copy->layer = Layer{Layer::Kind::Foreground, 0};
        f.add(std::move(copy));
    }
    f.bind();
    return f;
}

Point centreOf(const Bounds& b) { return b.empty() ? Point{} : Point{(b.minX + b.maxX) / 2, (b.minY + b.maxY) / 2}; }

} // namespace

Face partAsFace(const Part& part) {
    Face f = facePlacedAsIs(part);
    // Moved so that its rest bounds sit in the canvas with a margin.
    Bounds b = restBounds(f);
    if (!b.empty()) {
        const double margin = std::max(4.0, 0.3 * std::max(b.width(), b.height())); // room for the extremes
        for (auto& c : f.mutableComponents()) c->transformRest(Affine::translation(margin - b.minX, margin - b.minY));
        f.width = b.width() + 2 * margin;
        f.height = b.height() + 2 * margin;
        f.bind();
    }
    return f;
}

Part readPart(const XmlDocument& doc, const Registry& registry, const std::filesystem::path& base, Diagnostics* warnings) {
    XmlReader r(doc.file);
    const XmlElement& root = doc.root;
    r.expectRoot(root, "chartoon-part", partFormatVersion, "part");
    Part part;
    part.sourceFile = doc.file;
    part.name = r.requireString(root, "name");
    std::optional<double> ox = r.optionalNumber(root, "origin-x"), oy = r.optionalNumber(root, "origin-y");
    if (ox.has_value() != oy.has_value()) r.fail(root, "give both origin-x and origin-y, or neither");
    Diagnostics diag;
    for (const auto& c : root.children) {
        try {
            if (c.name == "description") {
                c.markRead();
                part.description = c.text;
            } else if (c.name == "parameters") {
                readParameterList(c, r, part.parameters, diag);
            } else if (c.name == "components") {
                c.markRead();
                for (const auto& ce : c.children) {
                    try {
                        if (ce.name != "component") r.fail(ce, "unknown element <" + ce.name + "> in <components>");
                        part.components.push_back(readComponentXml(ce, r, registry, base, diag));
                    } catch (const Error& e) {
                        diag.add(e);
                    }
                }
            } else {
                r.fail(c, "unknown element <" + c.name + "> in <chartoon-part>");
            }
        } catch (const Error& e) {
            diag.add(e);
        }
    }
    if (diag.empty() && part.components.empty()) diag.add(r.error(root, "the part holds no components"));
    if (warnings) reportUnread(root, doc.file, *warnings);
    diag.throwIfAny();
    // Its own rules: the components must be valid with the part's parameters.
    Face check = facePlacedAsIs(part);
    part.origin = ox ? Point{*ox, *oy} : centreOf(restBounds(check));
    return part;
}

Part loadPart(const std::filesystem::path& file, const Registry& registry, Diagnostics* warnings) {
    return readPart(readXmlFile(file), registry, file.parent_path(), warnings);
}

XmlElement partToXml(const Part& part, const std::filesystem::path& base) {
    XmlElement root("chartoon-part");
    root.set("format", partFormatVersion).set("name", part.name);
    root.set("origin-x", part.origin.x).set("origin-y", part.origin.y);
    if (!part.description.empty()) root.addChild("description").text = part.description;
    XmlElement& params = root.addChild("parameters");
    for (const auto& p : part.parameters.parameters()) params.add(parameterToXml(p));
    XmlElement& comps = root.addChild("components");
    for (const auto& c : part.components) comps.add(componentToXml(*c, base));
    return root;
}

void savePart(const Part& part, const std::filesystem::path& file) {
    writeXmlFile(file, partToXml(part, std::filesystem::absolute(file).parent_path()));
}

Part makePart(const Face& face, const std::vector<std::string>& ids, std::string name) {
    if (ids.empty()) throw Error("nothing is selected to make a part of");
    Part part;
    part.name = std::move(name);
    std::set<std::string> inside;
    std::function<void(const Component&)> collect = [&](const Component& c) {
        inside.insert(c.id);
        for (const auto& k : c.children()) collect(*k);
    };
    for (const auto& id : ids) {
        const Component* c = face.find(id);
        if (!c) throw Error("the face has no component '" + id + "'");
        collect(*c);
    }
    std::vector<std::string> used;
    for (const auto& id : ids) {
        const Component* c = face.find(id);
        // A selected part inside a selected composite comes along with it already.
        bool nested = false;
        for (const auto& other : ids)
            if (other != id)
                if (const Component* o = face.find(other))
                    for (const auto& k : o->children()) nested = nested || k.get() == c;
        if (nested) continue;
        std::function<void(const Component&)> checkSlaves = [&](const Component& x) {
            for (const auto& p : x.points) {
                if (p.kind != PointKind::Slave) continue;
                auto slash = p.master.find('/');
                if (slash != std::string::npos && !inside.count(p.master.substr(0, slash)))
                    throw Error("component '" + x.id + "' has a slave point whose master '" + p.master +
                                "' is outside the selection; select that component too");
            }
            for (const auto& k : x.children()) checkSlaves(*k);
        };
        checkSlaves(*c);
        c->collectParameters(used);
        ComponentPtr copy = clone(*c);
        // A part from inside composites takes their placements along.
        Affine placed;
        for (int n = face.nodeIndex(id); n >= 0 && face.nodes()[static_cast<std::size_t>(n)].parent >= 0;) {
            n = face.nodes()[static_cast<std::size_t>(n)].parent;
            placed = face.nodes()[static_cast<std::size_t>(n)].component->childTransform() * placed;
        }
        if (!placed.isIdentity()) copy->transformRest(placed);
        part.components.push_back(std::move(copy));
    }
    for (const auto& p : face.profile.parameters())
        if (std::find(used.begin(), used.end(), p.id) != used.end()) part.parameters.add(p);
    part.origin = centreOf(restBounds(facePlacedAsIs(part)));
    return part;
}

} // namespace chartoon
