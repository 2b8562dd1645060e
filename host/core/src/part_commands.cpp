#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>
#include <chartoon/mirroring.hpp>
#include <chartoon/registry.hpp>

#include <cctype>
#include <cmath>
#include <functional>

namespace chartoon::core {
namespace {

std::string idFromName(const std::string& name) {
    std::string id;
    for (char ch : name) {
        unsigned char u = static_cast<unsigned char>(ch);
        if (std::isalnum(u) || ch == '.' || ch == '_' || ch == '-') id += static_cast<char>(std::tolower(u));
        else if (!id.empty() && id.back() != '-') id += '-';
    }
    while (!id.empty() && id.back() == '-') id.pop_back();
    return id.empty() ? std::string("part") : id;
}

void renameIds(Component& c, const std::string& prefix) {
    c.id = prefix + c.id;
    if (auto* kids = c.mutableChildren())
        for (auto& k : *kids) renameIds(*k, prefix);
}

} // namespace

PreparedPart preparePart(const Face& face, const Part& part, const InsertOptions& o, const Registry& registry) {
    if (!(o.scale > 0)) throw Error("the scale must be positive (flip with --flip instead)");
    if (o.scale > 1000 || o.scale < 0.001) throw Error("the scale must be from 0.001 to 1000");
    if (!std::isfinite(o.at.x) || !std::isfinite(o.at.y) || std::abs(o.at.x) > limits::canvasSide || std::abs(o.at.y) > limits::canvasSide)
        throw Error("the place must be finite and within " + formatNumber(limits::canvasSide) + " units of the origin");
    for (char ch : o.prefix)
        if (ch == '/' || std::isspace(static_cast<unsigned char>(ch)) || ch == '"' || ch == '<' || ch == '>' || ch == '&')
            throw Error("the prefix '" + o.prefix + "' may not hold '/', spaces, quotes or <>&: it becomes part of ids");
    if (o.flip != 0 && o.flip != 'h' && o.flip != 'v') throw Error("flip is h (left-right) or v (upside down)");
    const std::string& prefix = o.prefix;
    const std::string parameterPrefix = o.shareParameters ? std::string() : prefix;
    PreparedPart out;
    for (const auto& p : part.parameters.parameters()) {
        Parameter q = p;
        q.id = parameterPrefix + p.id;
        if (const Parameter* mine = face.profile.find(q.id)) {
            if (!(mine->min == q.min && mine->neutral == q.neutral && mine->max == q.max && mine->step == q.step))
                throw Error("the face already has a parameter '" + q.id + "' with another range; insert with a prefix (e.g. left.)" +
                            std::string(o.shareParameters ? ", not sharing its parameters" : ""));
            continue; // shared
        }
        out.parameters.push_back(std::move(q));
    }
    ComponentPtr composite = registry.createGroup();
    auto* kids = composite->mutableChildren();
    if (!kids) throw Error("the " + composite->type().displayName + " type holds no components");
    Renamer r{[&](const std::string& id) { return parameterPrefix + id; }, [&](const std::string& id) { return prefix + id; }};
    for (const auto& c : part.components) {
        ComponentPtr copy = clone(*c);
        copy->renameReferences(r);
        renameIds(*copy, prefix);
        if (face.find(copy->id)) throw Error("the face already has a component '" + copy->id + "'; insert with another prefix");
        kids->push_back(std::move(copy));
    }
    composite->id = o.id.empty() ? uniqueComponentId(face, prefix + idFromName(part.name)) : o.id;
    if (face.find(composite->id)) throw Error("the face already has a component '" + composite->id + "'");
    composite->layer = o.layer;
    // The library part it came from, where the grouping type keeps such a note.
    guarded(*composite, "noting the part of", [&] { return composite->setProperty("part", part.name); });
    const double fx = o.flip == 'h' ? -1 : 1, fy = o.flip == 'v' ? -1 : 1;
    const Affine placement = Affine::translation(o.at.x, o.at.y) * Affine::scaling(o.scale * fx, o.scale * fy) *
                             Affine::translation(-part.origin.x, -part.origin.y);
    composite->transformRest(placement);
    keepScreenDirections(*composite, placement, [&](const std::string& id) {
        const Parameter* p = part.parameters.find(id.starts_with(parameterPrefix) ? id.substr(parameterPrefix.size()) : id);
        return p && p->direction == Parameter::Direction::Screen;
    });
    out.composite = std::move(composite);
    return out;
}

std::string insertPart(Document& doc, const Part& part, const InsertOptions& o, const Registry& registry) {
    PreparedPart prepared = preparePart(doc.face(), part, o, registry);
    Commit commit(doc);
    for (auto& p : prepared.parameters) commit.face().profile.add(std::move(p));
    std::string id = prepared.composite->id;
    commit.add(std::move(prepared.composite));
    commit.push("Insert " + part.name + " as " + id);
    return id;
}

void saveSelectionAsPart(const Document& doc, const std::vector<std::string>& ids, const std::string& name,
                         const std::filesystem::path& file) {
    savePart(makePart(doc.face(), ids, name), file);
}

} // namespace chartoon::core
