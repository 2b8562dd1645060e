#include <chartoon/error.hpp>
#include <chartoon/player/scene_export.hpp>

#include <chrono>
#include <cmath>

namespace chartoon::player {

ExportSummary exportScene(const Registry& registry, ScenePlayer& player, const SceneExportOptions& o,
                          const std::filesystem::path& target, const SceneFrameSetter& setFrame, const Progress& progress,
                          const ExporterType* type) {
    const Scene& scene = player.scene();
    const double fps = o.fps > 0 ? o.fps : scene.fps;
    const double to = o.to >= 0 ? o.to : player.duration();
    if (!(to >= o.from)) throw Error("the scene's span ends before it starts");
    const ExporterType& t = type ? *type : chooseExporter(registry, target, !o.audio.empty());
    // An exporter of values or vectors writes one face; a scene of several is pictures.
    if (!t.needsPixels && player.faces() > 1)
        throw Error(t.displayName + " holds one face, and this scene has " + std::to_string(player.faces()) +
                    ": write it as a video or an image sequence, or each face's values with `chartoon play SCENE --headless --record OUT.ctmovie` (one file per face)");
    ExportFormat format;
    format.face = &player.face(0); // exporters of values write the first face's
    format.width = scene.width;
    format.height = scene.height;
    format.fps = fps;
    format.frames = frameCount(o.from, to, fps);
    format.from = o.from;
    format.background = scene.background;
    format.audio = o.audio;
    format.quality = o.quality;
    auto writer = t.open(target, format);
    RasterCanvas canvas(scene.width, scene.height);
    const auto started = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < format.frames; ++i) {
        const double time = o.from + static_cast<double>(i) / fps;
        if (setFrame) setFrame(player, i, time);
        else player.update(time);
        ExportFrame f;
        f.index = i;
        f.time = time;
        f.values = &player.values(0);
        if (t.needsPixels) {
            // Frame after frame into one canvas the writers only read: what changed is drawn.
            player.paintChanges(canvas);
            f.pixels = &canvas;
        }
        std::optional<Pose> pose;
        if (t.needsPose) {
            pose = chartoon::pose(player.face(0), player.values(0));
            f.pose = &*pose;
        }
        writer->write(f, writer->prepare(f));
        if (progress) progress(i + 1, format.frames);
    }
    writer->finish();
    ExportSummary s;
    s.frames = format.frames;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    s.written = writer->describe();
    return s;
}

} // namespace chartoon::player
