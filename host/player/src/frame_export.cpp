#include <chartoon/cairo_renderer.hpp>
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/renderer.hpp>
#include <chartoon/xml.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>
#include <type_traits>

namespace chartoon::player {

std::size_t frameCount(double from, double to, double fps) {
    if (to < from) return 0;
    return static_cast<std::size_t>(std::floor((to - from) * fps + 1e-9)) + 1;
}

ExportFormat exportFormat(const Face& face, const ValueSource& source, const ExportOptions& o) {
    if (!std::isfinite(o.fps) || !(o.fps >= limits::minFrameRate) || o.fps > limits::frameRate)
        throw Error("the frame rate must be from " + formatNumber(limits::minFrameRate) + " to " + formatNumber(limits::frameRate) + " fps");
    if (!std::isfinite(o.from) || o.from < 0) throw Error("the start time must be a finite time of 0 s or later");
    if (std::isnan(o.to)) throw Error("the end time is not a number");
    const double to = o.to < 0 ? source.duration() : o.to;
    if (!std::isfinite(to)) throw Error("the end time must be finite");
    if (to < o.from) throw Error("the end time is before the start time");
    if ((to - o.from) * o.fps >= static_cast<double>(limits::frameCount))
        throw Error("that is " + formatNumber(std::floor((to - o.from) * o.fps) + 1) + " frames; at most " +
                    std::to_string(limits::frameCount) + " are exported at once (lower --fps or shorten --from/--to)");
    if (o.width < 1 || o.height < 1 || o.width > limits::outputSide || o.height > limits::outputSide)
        throw Error("frames must be 1 to " + std::to_string(limits::outputSide) + " pixels a side, not " +
                    std::to_string(o.width) + "x" + std::to_string(o.height));
    if (o.quality < 0 || o.quality > 100) throw Error("the quality is from 0 to 100, not " + std::to_string(o.quality));
    ExportFormat f;
    f.face = &face;
    f.width = o.width;
    f.height = o.height;
    f.fps = o.fps;
    f.frames = frameCount(o.from, to, o.fps);
    f.from = o.from;
    f.view = fitTransform(face.width, face.height, o.width, o.height);
    f.background = o.background;
    f.audio = o.audio;
    f.quality = o.quality;
    return f;
}

namespace {

// A frame between its worker and the writer: what the ExportFrame points to, kept alive.
struct Prepared {
    std::optional<ParameterValues> values;
    std::optional<Pose> pose;
    std::optional<RasterCanvas> pixels;
    std::shared_ptr<void> prepared;
    double time = 0;

    ExportFrame frame(std::size_t index) const {
        return {index, time, values ? &*values : nullptr, pose ? &*pose : nullptr, pixels ? &*pixels : nullptr};
    }
};

} // namespace

ExportSummary exportFrames(const Face& face, const ValueSource& source, const ExportOptions& o, FrameWriter& writer, bool needsPose,
                           bool needsPixels, const Progress& progress) {
    const ExportFormat format = exportFormat(face, source, o);
    const std::size_t total = format.frames;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (o.threads > 4 * cores)
        throw Error("at most " + std::to_string(4 * cores) + " threads (4 per core) render frames, not " + std::to_string(o.threads));
    unsigned threads = o.threads ? o.threads : cores;
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, total)));
    const auto started = std::chrono::steady_clock::now();

    // Workers take frame numbers in turn; the caller writes them in order. A window bounds
    // how far ahead workers may run, and so the memory held.
    const std::size_t window = 4 * threads;
    std::atomic<std::size_t> next{0};
    std::mutex m;
    std::condition_variable ready, room;
    std::map<std::size_t, Prepared> done;
    // Canvases go back here once written: a 720p frame is 3.7 MB, and a fresh one per frame
    // costs the kernel as much time zeroing pages as drawing it does.
    std::vector<RasterCanvas> spare;
    std::size_t written = 0;
    bool failed = false;
    std::string failure;

    auto work = [&] {
        try {
            std::optional<FramePainter> painter;
            if (needsPixels) painter.emplace(face, o.width, o.height, o.background);
            for (;;) {
                const std::size_t i = next.fetch_add(1);
                if (i >= total) return;
                {
                    std::unique_lock lock(m);
                    room.wait(lock, [&] { return failed || i < written + window; });
                    if (failed) return;
                }
                Prepared p;
                // Counted from the start, never summed, so long exports do not drift.
                p.time = o.from + static_cast<double>(i) / o.fps;
                p.values.emplace(face.profile);
                source.valuesAt(p.time, *p.values);
                // The values the face is posed with, as the exporter is told: each within its
                // parameter's range and on its granularity, as posing takes them.
                for (std::size_t v = 0; v < p.values->size(); ++v) p.values->setAt(v, face.profile[v].quantize(p.values->at(v)));
                if (needsPose) p.pose = pose(face, *p.values);
                if (needsPixels) {
                    {
                        std::lock_guard lock(m);
                        if (!spare.empty()) {
                            p.pixels.emplace(std::move(spare.back()));
                            spare.pop_back();
                        }
                    }
                    if (!p.pixels) p.pixels.emplace(o.width, o.height);
                    // The painter draws the foreground layers of a pose over its cached background.
                    if (p.pose) painter->paint(*p.pose, *p.pixels);
                    else painter->paint(pose(face, *p.values, false, true), *p.pixels);
                }
                p.prepared = writer.prepare(p.frame(i));
                std::lock_guard lock(m);
                done.emplace(i, std::move(p));
                ready.notify_all();
            }
        } catch (const std::exception& e) {
            std::lock_guard lock(m);
            if (!failed) failure = e.what();
            failed = true;
            ready.notify_all();
            room.notify_all();
        }
    };
    std::vector<std::thread> pool;
    auto stop = [&] {
        {
            std::lock_guard lock(m);
            failed = true;
        }
        room.notify_all();
        for (auto& t : pool) t.join();
    };
    try {
        // When the system gives fewer threads than asked, the export goes on with those it
        // got; with none it fails cleanly (the writer removes its temporary file).
        for (unsigned t = 0; t < threads; ++t) {
            try {
                pool.emplace_back(work);
            } catch (const std::system_error& e) {
                if (pool.empty()) throw Error(std::string("cannot start a rendering thread: ") + e.what());
                break;
            }
        }
        threads = static_cast<unsigned>(pool.size());
        while (written < total) {
            Prepared p;
            {
                std::unique_lock lock(m);
                ready.wait(lock, [&] { return failed || done.count(written); });
                if (failed && !done.count(written)) throw Error("rendering failed: " + failure);
                p = std::move(done.at(written));
                done.erase(written);
            }
            writer.write(p.frame(written), std::move(p.prepared));
            {
                std::lock_guard lock(m);
                ++written;
                if (p.pixels) spare.push_back(std::move(*p.pixels));
            }
            room.notify_all();
            if (progress) progress(written, total);
        }
    } catch (...) {
        stop();
        throw;
    }
    for (auto& t : pool) t.join();
    writer.finish();
    ExportSummary s;
    s.frames = total;
    s.threads = threads;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    s.written = writer.describe();
    return s;
}

std::string exportTargets(const Registry& registry) {
    std::string files, sequences;
    for (const ExporterType* t : registry.exporterTypes())
        for (const auto& x : t->extensions) {
            std::string& list = t->sequence ? sequences : files;
            const std::string name = t->sequence ? "DIR/frame_%04d" + x : "OUT" + x;
            if (list.find(name) == std::string::npos) list += (list.empty() ? "" : ", ") + name;
        }
    if (files.empty() && sequences.empty()) return "nothing: no exporter is loaded";
    return files + (files.empty() || sequences.empty() ? "" : ", ") + sequences;
}

namespace {

void checkAudio(const Registry& registry, const ExporterType& type, const std::filesystem::path& target, bool audio) {
    if (!audio || type.takesAudio) return;
    std::string list;
    for (const ExporterType* t : registry.exporterTypes())
        if (t->takesAudio)
            for (const auto& x : t->extensions) list += (list.empty() ? "" : ", ") + x;
    throw Error(type.displayName + " holds no sound; --audio goes with a video that does (" + list + ")", target.string());
}

} // namespace

const ExporterType& chooseExporter(const Registry& registry, const std::filesystem::path& target, bool audio) {
    const ExporterType* type = registry.exporterFor(target);
    if (!type && target.string().find('%') != std::string::npos && !isSequencePattern(target.string()))
        throw Error("an image sequence needs exactly one frame number like %04d in its name, and no other %", target.string());
    if (!type) {
        if (!isSequencePattern(target.string()))
            for (const ExporterType* t : registry.exporterTypes())
                if (t->sequence)
                    for (const auto& x : t->extensions)
                        if (target.extension() == x)
                            throw Error("one file per frame needs a frame number in its name, like frame_%04d" + x, target.string());
        throw Error("no exporter writes this; the exporters write " + exportTargets(registry) + " (`chartoon formats` lists them)",
                    target.string());
    }
    checkAudio(registry, *type, target, audio);
    return *type;
}

namespace {

// A plugin's writer whose failures are said as its exporter's, with its plugin.
class NamedWriter : public FrameWriter {
public:
    NamedWriter(FrameWriter& w, const ExporterType& t, const std::filesystem::path& f) : w_(w), t_(t), f_(f) {}
    std::shared_ptr<void> prepare(const ExportFrame& frame) const override {
        return guard([&] { return w_.prepare(frame); });
    }
    void write(const ExportFrame& frame, std::shared_ptr<void> prepared) override {
        guard([&] {
            w_.write(frame, std::move(prepared));
            return 0;
        });
    }
    void finish() override {
        guard([&] {
            w_.finish();
            return 0;
        });
    }
    std::string describe() const override { return w_.describe(); }

private:
    template <typename F>
    std::invoke_result_t<F> guard(F&& f) const {
        try {
            return f();
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const Error& e) {
            throw Error("exporter '" + t_.id + "' (plugin '" + (t_.pluginId.empty() ? std::string("built in") : t_.pluginId) + "') failed: " + e.message(),
                        e.file().empty() ? f_.string() : e.file(), e.line());
        } catch (const std::exception& e) {
            throw Error("exporter '" + t_.id + "' (plugin '" + (t_.pluginId.empty() ? std::string("built in") : t_.pluginId) + "') failed: " + e.what(),
                        f_.string());
        }
    }
    FrameWriter& w_;
    const ExporterType& t_;
    const std::filesystem::path& f_;
};

} // namespace

ExportSummary exportToFile(const Registry& registry, const Face& face, const ValueSource& source, const ExportOptions& options,
                           const std::filesystem::path& target, const Progress& progress, const ExporterType* type) {
    if (!type) type = &chooseExporter(registry, target, !options.audio.empty());
    else checkAudio(registry, *type, target, !options.audio.empty());
    const ExportFormat format = exportFormat(face, source, options);
    std::unique_ptr<FrameWriter> writer;
    try {
        writer = type->open(target, format);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error("exporter '" + type->id + "' (plugin '" + type->pluginId + "') failed: " + e.what(), target.string());
    }
    if (!writer) throw Error("exporter '" + type->id + "' (plugin '" + type->pluginId + "') opened nothing", target.string());
    // Whatever the plugin's writer throws is said as the exporter's, with its plugin; the
    // writer destroyed unfinished leaves nothing behind (docs/plugins.md).
    NamedWriter named(*writer, *type, target);
    return exportFrames(face, source, options, named, type->needsPose, type->needsPixels, progress);
}

} // namespace chartoon::player
