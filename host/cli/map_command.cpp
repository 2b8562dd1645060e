// chartoon map SOURCE --map M.ctmap [--face F] [--with ANIM] -o OUT.ctanim|OUT.ctmovie: a
// tracker's or lip-sync tool's output turned into a face's animation.
#include "cli_support.hpp"
#include "commands.hpp"
#include "mapped_source.hpp"

#include <chartoon/movie_script.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace chartoon::cli {
namespace {

struct MapOptions {
    MapRequest request;
    std::string face, output;
    double fps = 25, tolerance = 0;
    bool fpsGiven = false;
};

} // namespace

Action addMapCommand(CLI::App& app) {
    auto o = std::make_shared<MapOptions>();
    CLI::App* cmd = app.add_subcommand("map", "Map a source (a tracker's export, a lip-sync track, any importable file) onto a face's parameters through a .ctmap");
    cmd->add_option("SOURCE", o->request.source, "Any file an importer reads (`chartoon formats`)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--map", o->request.map, "The .ctmap saying how the source's channels drive the face")->required()->check(CLI::ExistingFile);
    cmd->add_option("--face", o->face, "The face (.ctface or .ctprofile) to map onto (default: the face the map names)")->check(CLI::ExistingFile);
    cmd->add_option("--with", o->request.with, "A hand-made animation to play over the captured motion, as the map's combine modes say")
        ->check(CLI::ExistingFile);
    cmd->add_option("--fps", o->fps, "Frame rate of a movie script made from a source without one (default 25); a source's own rate is kept unless this is given")
        ->each([o](const std::string&) { o->fpsGiven = true; });
    addAuScaleOption(*cmd, o->request.auScale);
    cmd->add_option("--tolerance", o->tolerance, "For a .ctanim: drop knots that move the curve by at most this much (default 0: keep every frame that is not on a straight line)");
    cmd->add_option("-o,--output", o->output, "OUT.ctanim (knots) or OUT.ctmovie (frames)")->required();
    return [o] {
        const std::string ext = std::filesystem::path(o->output).extension().string();
        if (ext != ".ctanim" && ext != ".ctmovie")
            throw UserError("map writes an animation (.ctanim) or a movie script (.ctmovie), not '" + o->output + "'");
        checkFrameRateOption(o->fps);
        if (!std::isfinite(o->tolerance) || o->tolerance < 0) throw UserError("--tolerance must be 0 or more");

        std::string face = o->face;
        if (face.empty()) {
            const auto map = mapping::loadMap(o->request.map);
            if (map.face.empty())
                throw UserError(o->request.map + " names no face (face=\"…\" on <chartoon-map>); give --face");
            face = map.facePath().lexically_normal().string();
        }
        const Profile profile = loadProfileOf(face);
        o->request.face = face;
        ImportedData mapped = readMapped(o->request, profile);

        std::size_t frames = 0;
        if (ext == ".ctanim") {
            Animation a = mapped.frames ? movieToAnimation(*mapped.frames, o->tolerance) : mapped.animation;
            if (!mapped.frames && o->tolerance > 0)
                for (auto& c : a.channels) c.knots = simplifyKnots(c.knots, o->tolerance);
            for (const auto& c : a.channels) frames = std::max(frames, c.knots.size());
            saveAnimation(a, o->output);
            std::cout << o->output << ": " << a.channels.size() << (a.channels.size() == 1 ? " parameter of " : " parameters of ") << face << ", " << frames << " knots at most per channel, "
                      << formatNumber(std::round(a.duration() * 100) / 100) << " s\n";
        } else {
            MovieScript m;
            if (mapped.frames && !o->fpsGiven) {
                m = std::move(*mapped.frames);
            } else {
                m = sampleAnimation(mapped.toAnimation(), nullptr, o->fps);
            }
            saveMovieScript(m, o->output);
            std::cout << o->output << ": " << m.columns.size() << (m.columns.size() == 1 ? " parameter of " : " parameters of ") << face << ", " << m.frames() << (m.frames() == 1 ? " frame at " : " frames at ")
                      << formatNumber(m.fps) << " fps\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
