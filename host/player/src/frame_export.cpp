#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>
#include <chartoon/player/frame_export.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/svg_renderer.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>

namespace chartoon::player {

std::size_t frameCount(double from, double to, double fps) {
    if (to < from) return 0;
    return static_cast<std::size_t>(std::floor((to - from) * fps + 1e-9)) + 1;
}

namespace {

struct Rendered {
    std::optional<RasterCanvas> pixels;
    std::string svg;
};

} // namespace

ExportSummary exportFrames(const Face& face, const ValueSource& source, const ExportOptions& o, FrameSink& sink,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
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
    const std::size_t total = frameCount(o.from, to, o.fps);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (o.threads > 4 * cores)
        throw Error("at most " + std::to_string(4 * cores) + " threads (4 per core) render frames, not " + std::to_string(o.threads));
    unsigned threads = o.threads ? o.threads : cores;
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, total)));
    const bool svg = sink.needs() == FrameSink::Needs::Svg;
    const auto started = std::chrono::steady_clock::now();
    sink.begin({o.width, o.height, o.fps, total});

    // Workers take frame numbers in turn; the caller writes them in order. A window bounds
    // how far ahead workers may run, and so the memory held.
    const std::size_t window = 4 * threads;
    std::atomic<std::size_t> next{0};
    std::mutex m;
    std::condition_variable ready, room;
    std::map<std::size_t, Rendered> done;
    std::size_t written = 0;
    bool failed = false;
    std::string failure;

    auto work = [&] {
        try {
            FramePainter painter(face, o.width, o.height, o.background);
            ParameterValues values(face.profile);
            for (;;) {
                const std::size_t i = next.fetch_add(1);
                if (i >= total) return;
                {
                    std::unique_lock lock(m);
                    room.wait(lock, [&] { return failed || i < written + window; });
                    if (failed) return;
                }
                // Counted from the start, never summed, so long exports do not drift.
                source.valuesAt(o.from + static_cast<double>(i) / o.fps, values);
                Rendered r;
                if (svg) {
                    r.svg = renderSvg(pose(face, values), o.width, o.height, painter.view(), o.background);
                } else {
                    r.pixels.emplace(o.width, o.height);
                    painter.paint(pose(face, values, false, true), *r.pixels);
                }
                std::lock_guard lock(m);
                done.emplace(i, std::move(r));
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
        // got; with none it fails cleanly (the sink removes its temporary file).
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
            Rendered r;
            {
                std::unique_lock lock(m);
                ready.wait(lock, [&] { return failed || done.count(written); });
                if (failed && !done.count(written)) throw Error("rendering failed: " + failure);
                r = std::move(done.at(written));
                done.erase(written);
            }
            sink.write(written, r.pixels ? &*r.pixels : nullptr, svg ? &r.svg : nullptr);
            {
                std::lock_guard lock(m);
                ++written;
            }
            room.notify_all();
            if (progress) progress(written, total);
        }
    } catch (...) {
        stop();
        throw;
    }
    for (auto& t : pool) t.join();
    sink.finish();
    ExportSummary s;
    s.frames = total;
    s.threads = threads;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return s;
}

} // namespace chartoon::player
