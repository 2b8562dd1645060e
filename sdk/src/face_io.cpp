#include <chartoon/plugin_call.hpp>
#include <chartoon/component_io.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/registry.hpp>

#include <chartoon/input_file.hpp>

#include <cmath>
#include <set>
#include <unordered_map>

namespace chartoon {
namespace {

// Problems in the component's points go to `diag` and the component is still returned, so
// that the face's rules are checked with it; any other problem throws.
ComponentPtr readComponent(const XmlElement& e, const XmlReader& r, const Registry& registry,
                           const std::filesystem::path& base, Diagnostics& diag, int depth) {
    if (depth > limits::compositeDepth)
        r.fail(e, "components are nested more than " + std::to_string(limits::compositeDepth) + " deep");
    const std::string& typeId = r.requireString(e, "type");
    const ComponentType* type = registry.componentType(typeId);
    if (!type) r.fail(e, "unknown component type '" + typeId + "' (is its plugin installed? see `chartoon plugins`)");
    int version = r.integer(e, "version", type->version);
    if (version < 1) r.fail(e, "component version must be 1 or more");
    if (version > type->version)
        r.fail(e, "component type '" + typeId + "' version " + std::to_string(version) +
                      " is newer than the installed plugin's (" + std::to_string(type->version) + ")");
    ComponentPtr c = registry.create(typeId);
    c->line = e.line;
    c->id = r.requireString(e, "id");
    std::string layer = r.string(e, "layer", "fg0");
    auto l = Layer::parse(layer);
    if (!l) r.fail(e, "unknown layer '" + layer + "' (bg0–bg9 or fg0–fg9)");
    c->layer = *l;
    c->hidden = r.boolean(e, "hidden", false);
    for (const auto& child : e.children) {
        if (child.name == "style") c->style = readStyle(child, r);
        else if (child.name == "points") c->points = readPoints(child, r, diag);
        else if (child.name == "behaviours") c->behaviours = readBehaviours(child, r);
    }
    LoadContext ctx{r, base, [&r, &registry, &base, &diag, depth](const XmlElement& child) {
                        if (child.name != "component") r.fail(child, "expected <component>, found <" + child.name + ">");
                        child.markRead();
                        return readComponent(child, r, registry, base, diag, depth + 1);
                    }};
    try {
        c->load(e, ctx, version);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& ex) {
        r.fail(e, "component type '" + typeId + "' failed to read this component: " + ex.what());
    }
    return c;
}

} // namespace

ComponentPtr readComponentXml(const XmlElement& e, const XmlReader& reader, const Registry& registry,
                              const std::filesystem::path& baseDirectory, Diagnostics& diag) {
    e.markRead();
    return readComponent(e, reader, registry, baseDirectory, diag, 0);
}

ComponentPtr readComponentXml(const XmlElement& e, const XmlReader& reader, const Registry& registry,
                              const std::filesystem::path& baseDirectory) {
    Diagnostics diag;
    ComponentPtr c = readComponentXml(e, reader, registry, baseDirectory, diag);
    diag.throwIfAny();
    return c;
}

XmlElement componentToXml(const Component& c, const std::filesystem::path& base) {
    XmlElement e("component");
    e.set("type", c.typeId()).set("version", c.typeVersion()).set("id", c.id).set("layer", c.layer.toString());
    if (c.hidden) e.setBool("hidden", true);
    e.add(styleToXml(c.style));
    if (!c.points.empty()) e.add(pointsToXml(c.points));
    if (c.behaviours != Behaviours{}) e.add(behavioursToXml(c.behaviours));
    SaveContext ctx{base, [base](const Component& child) { return componentToXml(child, base); }};
    guarded(c, "saving", [&] { c.save(e, ctx); });
    return e;
}

Parameter readParameter(const XmlElement& e, const XmlReader& r) {
    Parameter p;
    p.line = e.line;
    p.id = r.requireString(e, "id");
    p.label = r.string(e, "label");
    p.group = r.string(e, "group");
    p.min = r.number(e, "min", -1);
    p.neutral = r.number(e, "neutral", 0);
    p.max = r.number(e, "max", 1);
    p.step = r.number(e, "step", 0);
    const std::string mirror = r.string(e, "mirror", "anatomical");
    if (mirror == "screen") p.direction = Parameter::Direction::Screen;
    else if (mirror != "anatomical") r.fail(e, "<parameter> mirror must be anatomical or screen, not '" + mirror + "'");
    if (auto why = p.problem(); !why.empty()) r.fail(e, why);
    return p;
}

XmlElement parameterToXml(const Parameter& p) {
    XmlElement e("parameter");
    e.set("id", p.id);
    if (!p.label.empty()) e.set("label", p.label);
    if (!p.group.empty()) e.set("group", p.group);
    e.set("min", p.min).set("neutral", p.neutral).set("max", p.max);
    if (p.step != 0) e.set("step", p.step);
    if (p.direction == Parameter::Direction::Screen) e.set("mirror", std::string("screen"));
    return e;
}

void readParameterList(const XmlElement& list, const XmlReader& r, Profile& profile, Diagnostics& diag,
                       std::set<std::string>* unreadable) {
    list.markRead();
    std::unordered_map<std::string, int> lines;
    for (const auto& pe : list.children) {
        if (unreadable && pe.attribute("id")) unreadable->insert(*pe.attribute("id"));
        try {
            if (pe.name != "parameter") r.fail(pe, "unknown element <" + pe.name + "> in <" + list.name + ">");
            Parameter p = readParameter(pe, r);
            if (auto [it, fresh] = lines.emplace(p.id, pe.line); !fresh)
                r.fail(pe, "parameter '" + p.id + "' is declared twice (first at line " + std::to_string(it->second) + ")");
            // Declared in another list of the same file (a second <parameters>): said here, at
            // its line, rather than by the profile, which knows no lines.
            if (profile.find(p.id)) r.fail(pe, "parameter '" + p.id + "' is declared twice (also in an earlier list of parameters)");
            if (unreadable) unreadable->erase(p.id);
            profile.add(std::move(p));
        } catch (const Error& e) {
            diag.add(e);
        }
    }
}

void warnAboutStep(const Parameter& p, const std::string& file, Diagnostics& out) {
    if (!(p.step > 0)) return;
    for (double side : {p.max - p.neutral, p.neutral - p.min}) {
        const double steps = side / p.step;
        if (std::abs(steps - std::round(steps)) > 1e-6) {
            out.warn(Error("parameter '" + p.id + "': its step " + formatNumber(p.step) + " does not divide its range [" +
                               formatNumber(p.min) + ", " + formatNumber(p.max) + "] from the neutral " +
                               formatNumber(p.neutral) + "; the end is not reached",
                           file, p.line));
            return;
        }
    }
}

Face readFace(const XmlDocument& doc, const Registry& registry, const std::filesystem::path& base, Diagnostics* warnings) {
    XmlReader r(doc.file);
    const XmlElement& root = doc.root;
    r.expectRoot(root, "chartoon-face", faceFormatVersion, "file");
    Face face;
    face.sourceFile = doc.file;
    Diagnostics diag;
    diag.collect([&] { face.name = r.string(root, "name"); });
    const double defaultWidth = face.width, defaultHeight = face.height;
    if (!diag.collect([&] {
            face.width = r.number(root, "width", face.width);
            face.height = r.number(root, "height", face.height);
            if (!(face.width > 0) || !(face.height > 0)) r.fail(root, "width and height must be positive");
            if (face.width > limits::canvasSide || face.height > limits::canvasSide)
                r.fail(root, "the canvas may be at most " + formatNumber(limits::canvasSide) + " units on a side");
        })) {
        // Said here with its line: the face's own check, which knows no lines, need not say it again.
        face.width = defaultWidth;
        face.height = defaultHeight;
    }
    diag.collect([&] {
        if (const std::string* bg = root.attribute("background")) {
            auto c = Colour::parse(*bg);
            if (!c) r.fail(root, "background is not a colour: '" + *bg + "'");
            if (!c->transparent()) face.background = *c;
        }
    });
    // Names whose declaration had a problem already reported: what refers to them is not
    // blamed a second time.
    std::set<std::string> unreadable;
    for (const auto& child : root.children) {
        if (child.name == "parameters") {
            readParameterList(child, r, face.profile, diag, &unreadable);
        } else if (child.name == "components") {
            child.markRead();
            for (const auto& ce : child.children) {
                try {
                    if (ce.name != "component") r.fail(ce, "unknown element <" + ce.name + "> in <components>");
                    face.add(readComponentXml(ce, r, registry, base, diag));
                    if (face.components().size() > limits::componentCount)
                        r.fail(ce, "a face may hold at most " + std::to_string(limits::componentCount) + " components");
                } catch (const Error& e) {
                    if (const std::string* id = ce.attribute("id")) unreadable.insert(*id);
                    diag.add(e);
                }
            }
        } else {
            diag.add(r.error(child, "unknown element <" + child.name + "> in <chartoon-face>"));
        }
    }
    // Rules across the document, checked with whatever could be read.
    face.check(diag, unreadable);
    if (warnings) {
        reportUnread(root, doc.file, *warnings);
        for (const auto& w : diag.warnings()) warnings->warn(w);
    }
    diag.throwIfAny();
    return face;
}

Face loadFace(const std::filesystem::path& file, const Registry& registry, Diagnostics* warnings) {
    XmlDocument doc = readXmlFile(file);
    return readFace(doc, registry, file.parent_path(), warnings);
}

XmlElement faceToXml(const Face& face, const std::filesystem::path& base) {
    XmlElement root("chartoon-face");
    root.set("format", faceFormatVersion);
    if (!face.name.empty()) root.set("name", face.name);
    root.set("width", face.width).set("height", face.height);
    if (face.background) root.set("background", face.background->toString());
    XmlElement& params = root.addChild("parameters");
    for (const auto& p : face.profile.parameters()) params.add(parameterToXml(p));
    XmlElement& comps = root.addChild("components");
    for (const auto& cp : face.components()) comps.add(componentToXml(*cp, base));
    return root;
}

void saveFace(const Face& face, const std::filesystem::path& file) {
    writeXmlFile(file, faceToXml(face, std::filesystem::absolute(file).parent_path()));
}

XmlElement profileToXml(const Profile& profile, const std::string& faceName) {
    XmlElement root("chartoon-profile");
    root.set("format", profileFormatVersion);
    if (!faceName.empty()) root.set("face", faceName);
    for (const auto& p : profile.parameters()) root.add(parameterToXml(p));
    return root;
}

void saveProfile(const Profile& profile, const std::string& faceName, const std::filesystem::path& file) {
    writeXmlFile(file, profileToXml(profile, faceName));
}

Profile loadProfile(const std::filesystem::path& file, Diagnostics* warnings) {
    XmlDocument doc = readXmlFile(file);
    XmlReader r(doc.file);
    r.expectRoot(doc.root, "chartoon-profile", profileFormatVersion, "profile");
    Profile profile;
    Diagnostics diag;
    r.string(doc.root, "face");
    readParameterList(doc.root, r, profile, diag);
    for (const auto& p : profile.parameters()) warnAboutStep(p, doc.file, diag);
    if (warnings) {
        reportUnread(doc.root, doc.file, *warnings);
        for (const auto& w : diag.warnings()) warnings->warn(w);
    }
    diag.throwIfAny();
    return profile;
}

} // namespace chartoon
