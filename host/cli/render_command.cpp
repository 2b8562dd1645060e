#include "cli_support.hpp"
#include "commands.hpp"
#include "mapped_source.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/player/sound_peaks.hpp>
#include <chartoon/cairo_renderer.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/svg_renderer.hpp>
#include <chartoon/xml.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/player/scene_export.hpp>

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>

namespace chartoon::cli {
namespace {

struct RenderOptions {
    std::string face, output, size, background, animation, audio, map, with, format;
    double auScale = 0;
    int quality = 75;
    std::vector<std::string> sets;
    double fps = 25, from = 0;
    bool fpsGiven = false; // else a source with a rate of its own plays at it
    std::optional<double> to;
    unsigned threads = 0;
};

// A bar on a terminal; nothing when stderr is a file or a pipe.
void showProgress(std::size_t done, std::size_t total) {
    static const bool tty = ::isatty(2);
    if (!tty || total == 0) return;
    static std::size_t last = static_cast<std::size_t>(-1);
    const std::size_t percent = done * 100 / total;
    if (percent == last && done != total) return;
    last = percent;
    const int width = 30, filled = static_cast<int>(percent * width / 100);
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(width - filled), ' ')
              << "] " << percent << "%  " << done << "/" << total << " frames" << (done == total ? "\n" : "") << std::flush;
}

// The face's canvas in whole pixels, or --size; refused past what can be drawn.
std::pair<int, int> outputSize(const Face& face, const std::string& size) {
    if (!size.empty()) return parseSize(size);
    if (face.width > limits::outputSide || face.height > limits::outputSide)
        throw UserError("the face's canvas is " + formatNumber(face.width) + "x" + formatNumber(face.height) +
                        " units; give --size (at most " + std::to_string(limits::outputSide) + " pixels a side)");
    return {std::max(1, static_cast<int>(std::lround(face.width))), std::max(1, static_cast<int>(std::lround(face.height)))};
}

void checkTimes(const RenderOptions& o) {
    checkFrameRateOption(o.fps);
    if (!std::isfinite(o.from) || o.from < 0) throw UserError("--from must be a time of 0 s or later");
    if (o.to && (!std::isfinite(*o.to) || *o.to < 0)) throw UserError("--to must be a time of 0 s or later");
    if (o.to && *o.to > limits::duration) throw UserError("--to may be at most " + formatNumber(limits::duration) + " s");
}

int runAnimated(const RenderOptions& o) {
    checkTimes(o);
    if (const auto ext = std::filesystem::path(o.animation).extension(); ext == ".cttimeline" || ext == ".ctexpr")
        throw UserError("expressions become an animation first: `chartoon express " + o.face + " " + o.animation + " -o OUT.ctanim`, then render OUT.ctanim");
    Face face = loadFaceWarning(o.face);
    std::vector<std::string> warnings;
    std::unique_ptr<player::ValueSource> source;
    if (!o.map.empty()) {
        // Mapped, every channel the source drives is a parameter of the face: nothing to warn of.
        source = player::makeValueSource(readMapped({o.animation, o.map, o.with, o.face, o.auScale}, face.profile), face.profile, o.animation);
    } else {
        if (!o.with.empty()) throw UserError("--with plays a hand-made animation over a mapped source: it needs --map");
        source = player::openValueSource(registry(), o.animation, face.profile, &warnings);
    }
    for (const auto& w : warnings) std::cerr << "chartoon: warning: " << w << "\n";
    player::ExportOptions e;
    std::tie(e.width, e.height) = outputSize(face, o.size);
    // A movie script (or a tracker's frames) is played at its own rate unless told otherwise.
    e.fps = !o.fpsGiven && source->nativeFps() > 0 ? source->nativeFps() : o.fps;
    checkFrameRateOption(e.fps);
    e.from = o.from;
    e.to = o.to.value_or(-1);
    e.threads = o.threads;
    e.background = o.background.empty() ? face.background : parseBackground(o.background);
    e.audio = o.audio;
    e.quality = o.quality;
    const ExporterType* type = nullptr;
    if (!o.format.empty()) {
        type = registry().exporterType(o.format);
        if (!type) throw UserError("no exporter '" + o.format + "'; `chartoon formats` lists them");
        std::string name = std::filesystem::path(o.output).filename().string();
        for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        bool named = false;
        for (const auto& x : type->extensions) named = named || name.ends_with(x);
        if (!named) std::cerr << "chartoon: warning: " << o.output << " is written as " << type->displayName << " (" << type->extensions.front() << "), as --format says\n";
    } else {
        // A name no exporter writes is the user's to fix.
        try {
            type = &player::chooseExporter(registry(), o.output, !o.audio.empty());
        } catch (const Error& err) {
            throw UserError(err.what());
        }
    }
    // An animation made to a sound (the Animation Editor keeps it in the .ctanim) is rendered
    // with it into a file that takes one, unless --audio names another.
    std::string audio = o.audio;
    if (audio.empty() && std::filesystem::path(o.animation).extension() == ".ctanim" && type->takesAudio) {
        const auto made = loadAnimationFile(o.animation).audio;
        if (!made.empty() && std::filesystem::exists(made)) audio = made.string();
        else if (!made.empty()) std::cerr << "chartoon: warning: " << o.animation << " was made to " << made.string() << ", which is not there; rendering without sound\n";
    }
    e.audio = audio;
    // With a sound, the video lasts as long as the animation or the sound, whichever is longer
    // (an animation made to a sentence may end before the sentence does).
    double length = source->duration();
    if (!audio.empty()) {
        try {
            length = std::max(length, player::soundDuration(audio));
        } catch (const Error& err) {
            throw UserError(err.what());
        }
        if (!o.to) e.to = length;
    }
    const double to = o.to.value_or(length);
    if (to < o.from) throw UserError("--to (" + formatNumber(to) + " s) is before --from (" + formatNumber(o.from) + " s)");
    if (o.to && *o.to > length + 1e-9)
        std::cerr << "chartoon: warning: --to " << formatNumber(*o.to) << " s is past the end of " << o.animation << " ("
                  << formatNumber(std::round(source->duration() * 1000) / 1000) << " s): its last frame holds from there\n";
    const ExporterType& used = type ? *type : player::chooseExporter(registry(), o.output, !e.audio.empty());
    player::ExportSummary s = player::exportToFile(registry(), face, *source, e, o.output, showProgress, &used);
    // A size only for what is drawn: a movie script or a motion has values, not pixels.
    const std::string size = used.needsPixels || used.needsPose ? ", " + std::to_string(e.width) + "x" + std::to_string(e.height) : std::string();
    std::cout << "wrote " << s.written << ": " << s.frames << (s.frames == 1 ? " frame" : " frames") << size << " at "
              << formatNumber(e.fps) << " fps (" << formatNumber(std::round(static_cast<double>(s.frames) / e.fps * 100) / 100)
              << " s) in " << formatNumber(std::round(s.seconds * 100) / 100) << " s on " << s.threads << " thread"
              << (s.threads == 1 ? "" : "s") << " (" << formatNumber(std::round(static_cast<double>(s.frames) / std::max(s.seconds, 1e-9)))
              << " frames/s)" << (audio.empty() ? "" : ", with sound from " + audio) << "\n";
    return 0;
}

// A scene: its faces posed from its files (live inputs are silent here: their faces rest),
// as one image at --from or, for any other name, exported frame by frame.
int runScene(const RenderOptions& o) {
    checkTimes(o);
    if (!o.animation.empty() || !o.map.empty() || !o.with.empty() || !o.sets.empty() || !o.size.empty() || !o.background.empty())
        throw UserError("a scene names its own faces, sources, size and background: -a, --map, --with, --set, --size and --background are for a face");
    Diagnostics warnings;
    player::ScenePlayer p(registry(), player::loadScene(o.face, &warnings), {}, &warnings);
    printWarnings(warnings);
    if (p.hasLiveInputs()) std::cerr << "chartoon: warning: " << o.face << " has live inputs; rendered, they are silent and their faces rest\n";
    std::string ext = std::filesystem::path(o.output).extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if ((ext == ".png" && !isSequencePattern(o.output)) || ext == ".svg") {
        if (ext == ".svg") throw UserError("a scene is drawn to PNG or exported to a video or an image sequence, not SVG");
        p.update(o.from);
        RasterCanvas canvas(p.scene().width, p.scene().height);
        p.paint(canvas);
        canvas.writePng(o.output);
        std::cout << "wrote " << o.output << " (" << p.scene().width << "x" << p.scene().height << ", at " << formatNumber(o.from) << " s)\n";
        return 0;
    }
    player::SceneExportOptions e;
    e.fps = o.fpsGiven ? o.fps : 0;
    e.from = o.from;
    e.to = o.to.value_or(-1);
    // The scene's own sound unless --audio names another.
    e.audio = !o.audio.empty() ? std::filesystem::path(o.audio) : p.scene().resolve(p.scene().audio);
    e.quality = o.quality;
    if (e.to < 0 && p.duration() <= 0) throw UserError(o.face + " plays no file: give --to, the length to render");
    const ExporterType* type = nullptr;
    if (!o.format.empty() && !(type = registry().exporterType(o.format))) throw UserError("no exporter '" + o.format + "'; `chartoon formats` lists them");
    if (!type) {
        try {
            type = &player::chooseExporter(registry(), o.output, !e.audio.empty());
        } catch (const Error& err) {
            throw UserError(err.what());
        }
    }
    const auto s = player::exportScene(registry(), p, e, o.output, {}, showProgress, type);
    std::cout << "wrote " << s.written << ": " << s.frames << (s.frames == 1 ? " frame, " : " frames, ") << p.scene().width << "x"
              << p.scene().height << " of " << p.faces() << (p.faces() == 1 ? " face" : " faces") << " in "
              << formatNumber(std::round(s.seconds * 100) / 100) << " s\n";
    return 0;
}

int runRender(const RenderOptions& o) {
    if (std::filesystem::path(o.face).extension() == ".ctscene") return runScene(o);
    if (!o.animation.empty()) return runAnimated(o);
    if (!o.audio.empty()) throw UserError("--audio needs an animation (-a) and a video output");
    if (!o.map.empty() || !o.with.empty()) throw UserError("--map and --with need a source to map (-a)");
    if (!o.format.empty() || o.quality != 75) throw UserError("--format and --quality are for exporting an animation (-a)");
    if (o.to || o.from != 0 || o.fps != 25) throw UserError("--fps, --from and --to need an animation (-a)");
    std::filesystem::path out(o.output);
    std::string ext = out.extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".png" && ext != ".svg")
        throw UserError("-o must name a .png or .svg file (or, with -a, a video or image sequence), not '" + o.output + "'");

    // A part renders on its own, on a canvas fitted round it.
    Face face = std::filesystem::path(o.face).extension() == ".ctpart" ? partAsFace(loadPart(o.face, registry()))
                                                                      : loadFaceWarning(o.face);
    ParameterValues values(face.profile);
    applyAssignments(face, values, o.sets);

    auto [w, h] = outputSize(face, o.size);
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
    CLI::App* cmd = app.add_subcommand("render", "Render a face to a PNG or SVG image, or with -a an animation to a video or an image sequence");
    cmd->add_option("FACE", o->face, "The .ctface (or a .ctpart, drawn alone, or a .ctscene: its faces from their files)")->required()->check(CLI::ExistingFile);
    addSetOption(*cmd, o->sets);
    cmd->add_option("--size", o->size, "Output size in pixels, WIDTHxHEIGHT (default: the face's canvas)")->type_name("WxH");
    cmd->add_option("--background", o->background, "Background colour, #rrggbb or none (default: the face's)")->type_name("COLOUR");
    cmd->add_option("-o,--output", o->output,
                    "What to write: OUT.png or OUT.svg; with -a any file an exporter writes (`chartoon formats`): OUT.mp4, OUT.webm, OUT.gif, DIR/frame_%04d.png, …")
        ->required()
        ->type_name("OUT");
    cmd->add_option("-a,--animation", o->animation, "What to play: an animation (.ctanim), a movie script (.ctmovie) or any file an importer reads (`chartoon formats`)")
        ->check(CLI::ExistingFile)
        ->type_name("SOURCE");
    cmd->add_option("--map", o->map, "A .ctmap that maps the source's channels (a tracker's, a lip-sync track's) onto the face's parameters")
        ->check(CLI::ExistingFile)
        ->type_name("MAP");
    addAuScaleOption(*cmd, o->auScale);
    cmd->add_option("--with", o->with, "With --map: a hand-made animation played over the mapped source, as the map's combine modes say")
        ->check(CLI::ExistingFile)
        ->type_name("ANIM");
    cmd->add_option("--fps", o->fps, "Frames per second (default: the source's own rate, else 25)")
        ->each([o](const std::string&) { o->fpsGiven = true; });
    cmd->add_option("--from", o->from, "Start time in seconds (default 0)");
    cmd->add_option("--to", o->to, "End time in seconds (default: the animation's end)");
    cmd->add_option("--threads", o->threads, "Rendering threads (default: every core; at most 4 per core)");
    cmd->add_option("--audio", o->audio, "A sound file (WAV, OGG, FLAC) to mux into the video")->check(CLI::ExistingFile)->type_name("FILE");
    cmd->add_option("--quality", o->quality, "0 to 100: higher looks better, makes bigger files and encodes slower (default 75)")->check(CLI::Range(0, 100));
    cmd->add_option("--format", o->format, "The exporter to use, by id (default: the one for OUT's name; `chartoon formats` lists them)")
        ->type_name("ID");
    return [o] { return runRender(*o); };
}

} // namespace chartoon::cli
