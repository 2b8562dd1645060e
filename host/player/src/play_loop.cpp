#include <chartoon/error.hpp>
#include <chartoon/player/play_loop.hpp>

#include <cmath>
#include <thread>

namespace chartoon::player {

PlayLoopStats runPlayLoop(ScenePlayer& player, const PlayLoopOptions& options) {
    const double fps = options.fps > 0 ? options.fps : player.scene().fps;
    if (!(fps > 0) || fps > 1000) throw Error("a frame rate from 1 to 1000, not " + std::to_string(fps));
    double duration = options.duration;
    if (duration < 0 && !player.hasLiveInputs()) duration = player.duration();
    const auto period = std::chrono::duration<double>(1.0 / fps);
    RasterCanvas canvas(player.scene().width, player.scene().height);
    PlayLoopStats s;
    const auto start = LiveClock::now();
    auto seen = player.signal().count();
    auto frame = [&](double t, LiveClock::time_point now) {
        const auto t0 = LiveClock::now();
        player.update(t, now);
        if (options.paint) player.paintChanges(canvas);
        const auto done = LiveClock::now();
        player.presented(done);
        s.busySeconds += std::chrono::duration<double>(done - t0).count();
        ++s.drawn;
    };
    std::size_t tick = 0;
    for (;;) {
        if (options.stop && options.stop->load()) break;
        const double tickTime = static_cast<double>(tick) / fps;
        if (duration >= 0 && tickTime > duration + 1e-9) break;
        const auto due = start + std::chrono::duration_cast<LiveClock::duration>(period * static_cast<double>(tick));
        // Wait for the tick, drawing packets as they come when asked to.
        for (auto now = LiveClock::now(); now < due; now = LiveClock::now()) {
            if (options.stop && options.stop->load()) break;
            if (!options.onPacket) {
                std::this_thread::sleep_until(std::min(due, now + std::chrono::milliseconds(50)));
                continue;
            }
            const auto next = player.signal().waitUntil(seen, std::min(due, now + std::chrono::milliseconds(50)));
            if (next != seen) {
                seen = next;
                const auto at = LiveClock::now();
                frame(options.time ? options.time() : std::chrono::duration<double>(at - start).count(), at);
            }
        }
        const auto now = LiveClock::now();
        const double t = options.time ? options.time() : tickTime;
        // Late by a whole period or more: this tick is dropped, not drawn late.
        const bool late = now - due >= std::chrono::duration_cast<LiveClock::duration>(period) && tick > 0;
        if (late) {
            ++s.dropped;
            player.update(t, now, false); // the values, for onTick; no pose, no drawing
        } else {
            seen = player.signal().count();
            frame(t, now);
        }
        if (options.onTick) options.onTick(player, tick, t, late);
        ++tick;
        ++s.ticks;
    }
    s.seconds = std::chrono::duration<double>(LiveClock::now() - start).count();
    return s;
}

} // namespace chartoon::player
