#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/component.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {
namespace {

struct PoseOptions {
    std::string face;
    std::vector<std::string> sets;
};

// The ids from the top-level component down to a node: where a part sits in composites.
nlohmann::ordered_json ancestry(const Face& face, int node) {
    nlohmann::ordered_json chain = nlohmann::ordered_json::array();
    for (int n = node; n >= 0; n = face.nodes()[static_cast<std::size_t>(n)].parent)
        chain.insert(chain.begin(), face.nodes()[static_cast<std::size_t>(n)].component->id);
    return chain;
}

nlohmann::ordered_json toJson(const Face& face, const ParameterValues& values, const Pose& p) {
    using json = nlohmann::ordered_json;
    json params = json::object();
    for (std::size_t i = 0; i < face.profile.size(); ++i)
        params[face.profile[i].id] = face.profile[i].quantize(values.at(i));
    json comps = json::array();
    for (const auto& pc : p.components) {
        const Component& c = *pc.component;
        json pts = json::array();
        for (std::size_t i = 0; i < pc.points.size(); ++i) {
            json pt{{"x", pc.points[i].x}, {"y", pc.points[i].y}, {"kind", std::string(toString(c.points[i].kind))}};
            if (!c.points[i].id.empty()) pt["id"] = c.points[i].id;
            pts.push_back(std::move(pt));
        }
        json paths = json::array();
        for (const auto& d : pc.drawables) {
            json dj;
            dj["kind"] = d.kind == Drawable::Kind::Image ? "image" : "shape";
            if (d.kind == Drawable::Kind::Shape) dj["fill"] = d.style.filled ? d.fill.toSvg() : "";
            dj["stroke"] = d.style.stroked() ? d.outline().toSvg() : "";
            if (d.kind == Drawable::Kind::Image) {
                const Affine& m = d.imageToDrawing;
                dj["transform"] = {m.a, m.b, m.c, m.d, m.e, m.f};
            }
            paths.push_back(std::move(dj));
        }
        json sets = json::object();
        for (const auto& set : pc.pointSets) {
            json list = json::array();
            for (std::size_t i = 0; i < set.points.size(); ++i) {
                json pt{{"x", set.points[i].x}, {"y", set.points[i].y}};
                if (i < set.bindings.size()) {
                    const PointBinding& b = set.bindings[i];
                    if (b.kind == PointBinding::Kind::Point)
                        pt["bound"] = {{"to", "point"}, {"point", b.target}, {"offset", {b.offset.x, b.offset.y}}};
                    else if (b.kind == PointBinding::Kind::Edge)
                        pt["bound"] = {{"to", "edge"}, {"edge", b.target}, {"r", b.r}, {"a", b.a}, {"b", b.b}};
                    else
                        pt["bound"] = {{"to", "nothing"}};
                }
                list.push_back(std::move(pt));
            }
            sets[set.name] = std::move(list);
        }
        Bounds b = pc.bounds();
        json bounds = b.empty() ? json(nullptr) : json{b.minX, b.minY, b.maxX, b.maxY};
        comps.push_back(json{{"id", c.id},
                             {"type", c.typeId()},
                             {"layer", pc.layer.toString()},
                             {"visible", pc.visible},
                             {"bounds", bounds},
                             {"points", std::move(pts)},
                             {"ancestry", face.nodes().size() > static_cast<std::size_t>(pc.node) ? ancestry(face, pc.node) : json::array()},
                             {"paths", std::move(paths)},
                             {"pointSets", std::move(sets)}});
    }
    return json{{"face", face.name},
                {"width", face.width},
                {"height", face.height},
                {"parameters", std::move(params)},
                {"components", std::move(comps)}};
}

} // namespace

Action addPoseCommand(CLI::App& app) {
    auto o = std::make_shared<PoseOptions>();
    CLI::App* cmd = app.add_subcommand(
        "pose", "Print the posed geometry of a face as JSON: every component's id, type, layer, visibility, points, paths and skeleton bodies with their bindings, in drawing order and drawing coordinates");
    cmd->add_option("FACE", o->face, "The .ctface file")->required()->check(CLI::ExistingFile);
    addSetOption(*cmd, o->sets);
    return [o] {
        Face face = loadFaceWarning(o->face);
        ParameterValues values(face.profile);
        applyAssignments(face, values, o->sets);
        std::cout << toJson(face, values, pose(face, values)).dump(2) << "\n";
        return 0;
    };
}

} // namespace chartoon::cli
