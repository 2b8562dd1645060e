// chartoon bench: speed targets are measured here, never in timed tests.
#include "bench_live.hpp"
#include "bench_score.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/document.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/mapping/mapper.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/player/video_probe.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>
#include <chartoon/xml.hpp>

#include <cairo.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <iostream>
#include <memory>
#include <thread>

namespace chartoon::cli {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Values that sweep every parameter through its range, different for every frame.
void sweep(const Face& face, std::size_t frame, ParameterValues& v) {
    for (std::size_t i = 0; i < face.profile.size(); ++i) {
        const Parameter& p = face.profile[i];
        v.setAt(i, p.fromNormalized(std::sin(0.13 * static_cast<double>(frame) + static_cast<double>(i))));
    }
}

// The same drawing as the Cairo renderer, issued straight to Cairo from pre-posed paths:
// what a hand-written player would do, to measure what the abstractions cost.
void replay(cairo_t* cr, const Pose& p) {
    auto path = [&](const Path& outline) {
        cairo_new_path(cr);
        const auto& pts = outline.points();
        std::size_t k = 0;
        for (Path::Op op : outline.ops()) {
            if (op == Path::Op::Move) { cairo_move_to(cr, pts[k].x, pts[k].y); ++k; }
            else if (op == Path::Op::Line) { cairo_line_to(cr, pts[k].x, pts[k].y); ++k; }
            else if (op == Path::Op::Cubic) { cairo_curve_to(cr, pts[k].x, pts[k].y, pts[k + 1].x, pts[k + 1].y, pts[k + 2].x, pts[k + 2].y); k += 3; }
            else cairo_close_path(cr);
        }
    };
    for (const auto& pc : p.components) {
        if (!pc.visible) continue;
        for (const auto& d : pc.drawables) {
            const Style& s = d.style;
            if (d.kind == Drawable::Kind::Image && d.image) {
                const RasterImage& img = *d.image;
                cairo_surface_t* surface = cairo_image_surface_create_for_data(
                    reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(img.pixels())), CAIRO_FORMAT_ARGB32, img.width(),
                    img.height(), img.stride());
                cairo_save(cr);
                cairo_matrix_t im{d.imageToDrawing.a, d.imageToDrawing.b, d.imageToDrawing.c, d.imageToDrawing.d, d.imageToDrawing.e, d.imageToDrawing.f};
                cairo_transform(cr, &im);
                cairo_set_source_surface(cr, surface, 0, 0);
                cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
                cairo_new_path(cr);
                cairo_rectangle(cr, 0, 0, img.width(), img.height());
                cairo_clip(cr);
                cairo_paint_with_alpha(cr, s.opacity);
                cairo_restore(cr);
                cairo_surface_destroy(surface);
            }
            if (d.kind == Drawable::Kind::Shape && s.filled) {
                path(d.fill);
                cairo_set_source_rgba(cr, s.fill.r / 255.0, s.fill.g / 255.0, s.fill.b / 255.0, s.fill.a / 255.0 * s.opacity);
                cairo_fill(cr);
            }
            if (d.kind == Drawable::Kind::Shape && s.stroked()) {
                path(d.outline());
                cairo_set_source_rgba(cr, s.stroke.r / 255.0, s.stroke.g / 255.0, s.stroke.b / 255.0, s.stroke.a / 255.0 * s.opacity);
                cairo_set_line_width(cr, s.strokeWidth);
                cairo_stroke(cr);
            }
        }
    }
}

// A face of 100 parameters and 100 polygons, each with two masters and a behaviour.
Face syntheticFace() {
    Face f;
    f.name = "synthetic-100";
    for (int i = 0; i < 100; ++i) f.profile.add({"p" + std::to_string(i), "", "", -1, 0, 1, 0});
    for (int i = 0; i < 100; ++i) {
        ComponentPtr c = registry().create("chartoon.polygon");
        c->id = "c" + std::to_string(i);
        const double cx = 20 + (i % 10) * 38, cy = 20 + (i / 10) * 46;
        for (int k = 0; k < 8; ++k) {
            ControlPoint p;
            const double a = k * std::acos(-1.0) / 4;
            p.rest = {cx + 12 * std::cos(a), cy + 12 * std::sin(a)};
            p.kind = PointKind::Frozen;
            if (k == 0 || k == 4) {
                p.kind = PointKind::Master;
                p.x = {"p" + std::to_string(i), p.rest.x - 5, p.rest.x + 5};
                p.y = {"p" + std::to_string((i + 1) % 100), p.rest.y - 5, p.rest.y + 5};
            }
            c->points.push_back(p);
        }
        for (int s = 0; s < 8; ++s) c->setSegmentFlag("", s, SegmentFlag::Smooth, true);
        c->behaviours.translateY = {"p" + std::to_string((i + 7) % 100), -3, 3};
        f.add(std::move(c));
    }
    f.width = 400;
    f.height = 480;
    f.bind();
    return f;
}

struct Row {
    std::string face;
    std::size_t params, components;
    double poseMicros, playerFps, replayFps, freshPoseMicros = 0;
};

Row measure(const Face& face, std::size_t frames) {
    Row r{face.name.empty() ? face.sourceFile : face.name, face.profile.size(), face.nodes().size(), 0, 0, 0};
    ParameterValues v(face.profile);
    // Posing alone.
    std::size_t poses = 0;
    auto t0 = Clock::now();
    volatile std::size_t sink = 0; // keeps the poses from being optimised away
    // The values of each frame are made before the clock runs: what is timed is posing.
    std::vector<ParameterValues> sweeps;
    for (std::size_t k = 0; k < 64; ++k) {
        sweep(face, k, v);
        sweeps.push_back(v);
    }
    // Into a Pose reused frame after frame, as the player does.
    Pose reused;
    while (since(t0) < 0.5) {
        for (int k = 0; k < 50; ++k, ++poses) {
            poseInto(face, sweeps[poses % sweeps.size()], reused);
            sink = sink + reused.components.size();
        }
    }
    r.poseMicros = since(t0) / static_cast<double>(poses) * 1e6;
    // A fresh Pose each time (what exports and the editor do).
    poses = 0;
    t0 = Clock::now();
    while (since(t0) < 0.3) {
        for (int k = 0; k < 50; ++k, ++poses) sink = sink + pose(face, sweeps[poses % sweeps.size()]).components.size();
    }
    r.freshPoseMicros = since(t0) / static_cast<double>(poses) * 1e6;
    // The player: pose the foreground, and draw again what changed since the last frame over
    // the cached background, in the canvas that holds it. Every parameter moves every frame.
    FramePainter painter(face, 640, 480, face.background);
    RasterCanvas canvas(640, 480), replayCanvas(640, 480);
    Pose frame;
    auto playerRun = [&] {
        const auto start = Clock::now();
        for (std::size_t i = 0; i < frames; ++i) {
            sweep(face, i, v);
            poseInto(face, v, frame, false, true);
            painter.paintChanges(frame, canvas);
        }
        return since(start);
    };
    // Straight Cairo from pre-posed paths over the same cached background.
    std::vector<Pose> posed;
    for (std::size_t i = 0; i < frames; ++i) {
        sweep(face, i, v);
        posed.push_back(pose(face, v, false, true));
    }
    const Affine& m = painter.view();
    // The replay starts from the background layers alone and issues every foreground path.
    RasterCanvas layersOnly(640, 480);
    renderPose(pose(face, ParameterValues(face.profile), true, false), layersOnly, m, face.background, LayerSelection::Background);
    auto replayRun = [&] {
        const auto start = Clock::now();
        for (const auto& p : posed) {
            replayCanvas.copyFrom(layersOnly);
            cairo_t* cr = cairo_create(replayCanvas.surface());
            cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
            cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
            cairo_matrix_t cm{m.a, m.b, m.c, m.d, m.e, m.f};
            cairo_transform(cr, &cm);
            replay(cr, p);
            cairo_destroy(cr);
            cairo_surface_flush(replayCanvas.surface());
        }
        return since(start);
    };
    // Taken in turns, five rounds each, the medians compared: whichever ran first would
    // otherwise pay for the caches and the clock speed the other finds ready.
    std::vector<double> playerTimes, replayTimes;
    for (int round = 0; round < 5; ++round) {
        if (round % 2) {
            replayTimes.push_back(replayRun());
            playerTimes.push_back(playerRun());
        } else {
            playerTimes.push_back(playerRun());
            replayTimes.push_back(replayRun());
        }
    }
    std::sort(playerTimes.begin(), playerTimes.end());
    std::sort(replayTimes.begin(), replayTimes.end());
    r.playerFps = static_cast<double>(frames) / playerTimes[2];
    r.replayFps = static_cast<double>(frames) / replayTimes[2];
    return r;
}

// One step of dragging a component in the editor: the move command (merging into the
// gesture's undo step), posing, and drawing the whole canvas — what the studio does per
// mouse event (it then hands the image to the window).
double editorDragStepMs(const Face& face, std::size_t steps) {
    core::Document doc{Face(face)};
    const std::string id = face.components().at(face.components().size() / 2)->id;
    RasterCanvas canvas(1000, 700);
    const Affine view = fitTransform(face.width, face.height, 1000, 700);
    ParameterValues neutral(doc.face().profile);
    auto t0 = Clock::now();
    for (std::size_t i = 0; i < steps; ++i) {
        core::moveComponents(doc, {id}, {0.25, 0}, "bench drag");
        renderPose(pose(doc.face(), neutral), canvas, view, Colour{255, 255, 255, 255});
    }
    return since(t0) / static_cast<double>(steps) * 1e3;
}

// The default face's animation, looped, for an export of any length.
class Looped final : public player::ValueSource {
public:
    explicit Looped(Animation a, double length) : a_(std::move(a)), length_(length) {}
    double duration() const override { return length_; }
    void valuesAt(double t, ParameterValues& out) const override { a_.valuesAt(std::fmod(t, std::max(a_.duration(), 1e-9)), out); }

private:
    Animation a_;
    double length_;
};

// Where an exported frame's time goes, on one core: the values and the pose, drawing it over
// the cached background, and converting its colours for the video encoder.
void exportSplit(const Face& face, const player::ValueSource& source, int w, int h, std::size_t frames) {
    ParameterValues v(face.profile);
    std::vector<Pose> poses;
    poses.reserve(frames);
    auto t0 = Clock::now();
    for (std::size_t i = 0; i < frames; ++i) {
        source.valuesAt(static_cast<double>(i) / 25, v);
        poses.push_back(pose(face, v, false, true));
    }
    const double posing = since(t0) / static_cast<double>(frames);
    FramePainter painter(face, w, h, face.background);
    RasterCanvas canvas(w, h);
    t0 = Clock::now();
    for (const auto& p : poses) painter.paint(p, canvas);
    const double drawing = since(t0) / static_cast<double>(frames);
    const double converting = player::colourConversionSeconds(canvas, static_cast<int>(std::min<std::size_t>(frames, 100)));
    char line[256];
    std::snprintf(line, sizeof line, "per frame on one core: posing %.3f ms, drawing %.3f ms, colour conversion %.3f ms (the encoder's share is the rest of the wall time below)\n",
                  posing * 1e3, drawing * 1e3, converting * 1e3);
    std::cout << line;
}

// Mapping a tracker's 52 channels onto 100 parameters, as the live player will per packet: a
// third of the entries a bare channel, a third avg(a, b) − c, a third max(a, 0.5·b), each with
// a gain, a dead zone and a rest.
double mappingMicros() {
    mapping::MapFile map;
    std::vector<std::string> channels;
    for (int i = 0; i < 52; ++i) channels.push_back("c" + std::to_string(i));
    Profile profile;
    for (int i = 0; i < 100; ++i) {
        profile.add({"p" + std::to_string(i), "", "", -1, 0, 1, 0});
        mapping::Entry e;
        e.parameter = "p" + std::to_string(i);
        const auto c = [&](int k) { return channels[static_cast<std::size_t>((i + k) % 52)]; };
        e.expression = i % 3 == 0 ? c(0) : i % 3 == 1 ? "avg(" + c(0) + ", " + c(1) + ") - " + c(2) : "max(" + c(0) + ", 0.5 * " + c(3) + ")";
        e.gain = 1.2;
        e.deadZone = 0.02;
        e.rest = mapping::Rest{mapping::Rest::Kind::Constant, 0.1, 0};
        map.entries.push_back(e);
    }
    mapping::Mapper mapper(map, channels, profile);
    ParameterValues out(profile);
    auto in = mapper.inputs();
    const std::size_t frames = 200000;
    auto t0 = Clock::now();
    for (std::size_t f = 0; f < frames; ++f) {
        for (std::size_t k = 0; k < in.size(); ++k) in[k] = 0.5 + 0.5 * std::sin(0.001 * static_cast<double>(f) + static_cast<double>(k));
        mapper.map(out);
    }
    const double withInputs = since(t0);
    // The inputs' sines alone, to take them out of the figure.
    volatile double sink = 0;
    t0 = Clock::now();
    for (std::size_t f = 0; f < frames; ++f)
        for (std::size_t k = 0; k < in.size(); ++k) sink = sink + 0.5 + 0.5 * std::sin(0.001 * static_cast<double>(f) + static_cast<double>(k));
    return (withInputs - since(t0)) / static_cast<double>(frames) * 1e6;
}

} // namespace

// The live player: packet → pixels with 4 performers at 60 Hz, and 4 avatars at 60 fps.
void runLive(const std::filesystem::path& dir, double seconds) {
    std::cout << "\nlive player, 1280x720 at 60 fps, each avatar driven by its own ascii performer over loopback UDP ("
              << formatNumber(seconds) << " s a run; latency: packet arrival → frame drawn, the worst input's)\n"
              << "| avatars | draws | packets/s each | frames/s at the rate | dropped | drawn | busy | packets | packets dropped | latency median ms | p99 ms |\n"
              << "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    benchLivePlayer(dir, 4, 60, seconds, true, std::cout);
    benchLivePlayer(dir, 4, 60, seconds, false, std::cout);
    benchLivePlayer(dir, 1, 60, seconds, true, std::cout);
}

Action addBenchCommand(CLI::App& app) {
    struct Args {
        std::string faces;
        std::size_t frames = 300, exportFrames = 1500;
        std::string exportSize = "1280x720";
        bool exportThreads = false, exportOnly = false, liveOnly = false, scoreOnly = false;
        double liveSeconds = 5;
        std::string writeSynthetic;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("bench", "Measure posing, playing and export speed (never part of the tests)");
    cmd->add_option("--faces", a->faces, "Folder of faces (default: the bundled repertoire's)");
    cmd->add_option("--frames", a->frames, "Frames per face for the frame-rate figures (default 300)");
    cmd->add_option("--export-frames", a->exportFrames, "Frames of the exports (default 1500: 60 s at 25 fps)");
    cmd->add_option("--export-size", a->exportSize, "Size of the video exports (default 1280x720)");
    cmd->add_flag("--export-one-thread", a->exportThreads, "Also export the MP4 on one thread, to see how it scales");
    cmd->add_flag("--export-only", a->exportOnly, "Only the export figures");
    cmd->add_flag("--live-only", a->liveOnly, "Only the live player's figures (latency, avatars)");
    cmd->add_flag("--score-only", a->scoreOnly, "Only the Animation Editor's figures (score redraw, cursor drag)");
    cmd->add_option("--live-seconds", a->liveSeconds, "Seconds of each live player run (default 5)");
    cmd->add_option("--write-synthetic", a->writeSynthetic, "Only write the 100-parameter synthetic face to FILE.ctface, and a 10 s movie script moving every parameter beside it (FILE.ctmovie), for other benchmarks (scripts/bench-web.sh)")->type_name("FILE.ctface");
    return [a] {
        namespace fs = std::filesystem;
        if (!a->writeSynthetic.empty()) {
            fs::path out(a->writeSynthetic);
            if (out.extension() != ".ctface") throw UserError("--write-synthetic names a .ctface");
            const Face face = syntheticFace();
            saveFace(face, out);
            // Every parameter on a sine of its own phase, 60 frames a second.
            MovieScript m;
            m.fps = 60;
            for (const auto& p : face.profile.parameters()) m.columns.push_back(p.id);
            for (int f = 0; f < 600; ++f) {
                std::vector<double> row;
                for (std::size_t k = 0; k < m.columns.size(); ++k)
                    row.push_back(std::round(1000 * std::sin(2 * std::acos(-1.0) * (f / 60.0 + static_cast<double>(k) / 100))) / 1000);
                m.rows.push_back(std::move(row));
            }
            fs::path movie = out;
            movie.replace_extension(".ctmovie");
            saveMovieScript(m, movie);
            std::cout << "wrote " << out.string() << " and " << movie.string() << "\n";
            return 0;
        }
        fs::path dir = a->faces.empty() ? core::PartLibrary::bundledRepertoire() / "faces" : fs::path(a->faces);
        std::vector<Face> faces;
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".ctface") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        if (a->liveOnly) {
            runLive(dir, a->liveSeconds);
            return 0;
        }
        for (const auto& f : files) faces.push_back(loadFace(f, registry()));
        faces.push_back(syntheticFace());
        if (a->scoreOnly) {
            benchScore(faces.back(), std::cout);
            return 0;
        }
        std::cout << "machine: " << std::thread::hardware_concurrency() << " cores; frames 640x480\n\n"
                  << "| face | parameters | components | pose into a reused Pose (µs) | a fresh Pose (µs) | player frames/s | straight Cairo frames/s | player / Cairo |\n"
                  << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
        char line[512];
        for (const auto& f : faces) {
            if (a->exportOnly) break;
            Row r = measure(f, a->frames);
            std::snprintf(line, sizeof line, "| %s | %zu | %zu | %.1f | %.1f | %.0f | %.0f | %.3f |\n", r.face.c_str(), r.params,
                          r.components, r.poseMicros, r.freshPoseMicros, r.playerFps, r.replayFps, r.replayFps / r.playerFps);
            std::cout << line << std::flush;
        }
        if (!a->exportOnly) runLive(dir, a->liveSeconds);
        if (!a->exportOnly) {
            std::snprintf(line, sizeof line, "\nmapping 52 channels onto 100 parameters (.ctmap, a frame): %.2f µs\n", mappingMicros());
            std::cout << line;
            const double dragMs = editorDragStepMs(faces.back(), 200);
            std::snprintf(line, sizeof line,
                          "\neditor drag step, synthetic-100 (move command + pose + draw 1000x700): %.2f ms (%.0f steps/s; 60 fps needs <= 16.7 ms)\n",
                          dragMs, 1000 / dragMs);
            std::cout << line;
            benchScore(faces.back(), std::cout);
        }
        // Export: the default face's animation looped to 60 s, where the time goes per frame on
        // one core, then whole exports on every core.
        fs::path faceFile = dir / "default.ctface";
        fs::path animFile = dir.parent_path() / "animations/default.ctanim";
        if (fs::exists(faceFile) && fs::exists(animFile) && a->exportFrames > 0) {
            Face face = loadFace(faceFile, registry());
            const double fps = 25;
            Looped source(loadAnimation(animFile), static_cast<double>(a->exportFrames - 1) / fps);
            const auto [w, h] = parseSize(a->exportSize);
            std::cout << "\nexport of the default face, " << a->exportFrames << " frames (" << formatNumber(static_cast<double>(a->exportFrames) / fps)
                      << " s at 25 fps) at " << w << "x" << h << "\n";
            exportSplit(face, source, w, h, std::min<std::size_t>(a->exportFrames, 300));
            std::cout << "| output | threads | wall s | frames/s | × real time | size kB |\n|---|---:|---:|---:|---:|---:|\n";
            const std::string stem = (fs::temp_directory_path() / ("chartoon-bench-" + std::to_string(::getpid()))).string();
            struct Target {
                std::string file;
                unsigned threads;
            };
            std::vector<Target> targets = {{stem + ".mp4", 0}, {stem + ".webm", 0}, {stem + "-1/f_%04d.png", 1}, {stem + "-2/f_%04d.png", 2}};
            if (a->exportThreads) targets.insert(targets.begin() + 1, {stem + ".mp4", 1});
            for (const auto& t : targets) {
                player::ExportOptions o;
                o.width = w;
                o.height = h;
                o.fps = fps;
                o.threads = t.threads;
                o.background = face.background;
                // The PNG sequences at 640x480, as the figures were.
                const bool png = t.file.ends_with(".png");
                if (png) o.width = 640, o.height = 480;
                player::ExportSummary r = player::exportToFile(registry(), face, source, o, t.file);
                std::uintmax_t bytes = 0;
                std::error_code ec;
                if (png) {
                    const fs::path folder = fs::path(t.file).parent_path();
                    for (const auto& e : fs::directory_iterator(folder, ec)) bytes += e.file_size(ec);
                    fs::remove_all(folder, ec);
                } else {
                    const auto info = player::probeVideo(t.file);
                    if (info.frames != static_cast<long>(r.frames)) std::cout << "(read back " << info.frames << " frames!)\n";
                    bytes = fs::file_size(t.file, ec);
                    fs::remove(t.file, ec);
                }
                std::snprintf(line, sizeof line, "| %s %dx%d | %u | %.2f | %.0f | %.1f | %.0f |\n", fs::path(t.file).extension().string().c_str(), o.width,
                              o.height, r.threads, r.seconds, static_cast<double>(r.frames) / r.seconds,
                              static_cast<double>(r.frames) / fps / r.seconds, static_cast<double>(bytes) / 1024);
                std::cout << line << std::flush;
            }
        }
        std::cout << "\ntargets: posing a 100-parameter face < 20 µs; player / Cairo ≤ 1.00 (a player frame no slower than the replay); "
                     "packet → pixels with 4 performers at 60 Hz: median < 8 ms, p99 < 16.7 ms; 4 avatars at 1280x720 at 60 fps; "
                     "60 s of MP4 at 1280x720 in <= 6 s (10× real time); mapping 52 channels onto 100 parameters < 5 µs; an editor drag step ≤ 16.7 ms (60 fps) on a 100-component face; "
                     "the score of 100 channels x 10 min redrawn at 1600x900 < 8 ms; a cursor drag step to the posed face < 16 ms on the 100-parameter face\n";
        return 0;
    };
}

} // namespace chartoon::cli
