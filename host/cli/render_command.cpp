#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/svg_renderer.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace chartoon::cli {
namespace {

struct RenderOptions {
    std::string face, output, size, background;
    std::vector<std::string> sets;
};

int runRender(const RenderOptions& o) {
    std::filesystem::path out(o.output);
    std::string ext = out.extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".png" && ext != ".svg")
        throw UserError("-o must name a .png or .svg file, not '" + o.output + "'");

    // A part renders on its own, on a canvas fitted round it.
    Face face = std::filesystem::path(o.face).extension() == ".ctpart" ? partAsFace(loadPart(o.face, registry()))
                                                                      : loadFace(o.face, registry());
    ParameterValues values(face.profile);
    applyAssignments(face, values, o.sets);

    int w = static_cast<int>(std::lround(face.width)), h = static_cast<int>(std::lround(face.height));
    if (!o.size.empty()) std::tie(w, h) = parseSize(o.size);
    std::optional<Colour> bg = o.background.empty() ? face.background : parseBackground(o.background);

    Pose p = pose(face, values);
    Affine view = fitTransform(face.width, face.height, w, h);
    if (ext == ".png") {
        RasterCanvas canvas(w, h);
        renderPose(p, canvas, view, bg);
        canvas.writePng(out);
    } else {
        writeFileAtomically(out, renderSvg(p, w, h, view, bg));
    }
    std::cout << "wrote " << out.string() << " (" << w << "x" << h << ")\n";
    return 0;
}

} // namespace

Action addRenderCommand(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Render a face to a PNG or SVG image");
    cmd->add_option("FACE", o->face, "The .ctface (or a .ctpart, drawn alone)")->required()->check(CLI::ExistingFile);
    addSetOption(*cmd, o->sets);
    cmd->add_option("--size", o->size, "Output size in pixels, WIDTHxHEIGHT (default: the face's canvas)")->type_name("WxH");
    cmd->add_option("--background", o->background, "Background colour, #rrggbb or none (default: the face's)")->type_name("COLOUR");
    cmd->add_option("-o,--output", o->output, "The image to write: OUT.png or OUT.svg")->required()->type_name("OUT");
    return [o] { return runRender(*o); };
}

} // namespace chartoon::cli
