#include "bench_score.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/core/score_commands.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/renderer.hpp>
#include <chartoon/score/score_layout.hpp>
#include <chartoon/score/score_painter.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace chartoon::cli {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

double ms(Clock::time_point since) { return std::chrono::duration<double, std::milli>(Clock::now() - since).count(); }

} // namespace

void benchScore(const Face& face, std::ostream& out) {
    // Ten minutes of a knot per frame at 30 fps on every parameter: 18,000 knots a channel.
    Animation a;
    for (std::size_t p = 0; p < face.profile.size(); ++p) {
        Channel c{face.profile[p].id, {}};
        c.knots.reserve(18000);
        for (int k = 0; k < 18000; ++k)
            c.knots.push_back({k / 30.0, 0.8 * std::sin(0.05 * k + static_cast<double>(p)) + 0.1 * std::sin(1.7 * k)});
        a.channels.push_back(std::move(c));
    }
    const int w = 1600, h = 900;
    RasterCanvas canvas(w, h);
    char line[256];
    std::snprintf(line, sizeof line, "\nanimation editor: a score of %zu channels x 10 min at a knot per frame (30 fps), %dx%d; median of 30 redraws\n",
                  a.channels.size(), w, h);
    out << line << "| view | redraw ms |\n|---|---:|\n";
    struct Zoom {
        const char* name;
        double pixelsPerSecond, start;
    };
    for (const Zoom& z : {Zoom{"all 10 min (dense: columns of knots)", (w - 188) / 600.0, 0}, Zoom{"10 s", (w - 188) / 10.0, 300},
                          Zoom{"1 s (every knot drawn)", (w - 188) / 1.0, 300}}) {
        score::ScoreView v;
        v.pixelsPerSecond = z.pixelsPerSecond;
        v.timeStart = z.start;
        v.fps = 30;
        std::vector<double> times;
        for (int i = 0; i < 30; ++i) {
            const auto t0 = Clock::now();
            const score::ScoreLayout L(a, &face.profile, {}, v, w, h);
            score::ScoreMarks m;
            m.cursor = z.start + i * 0.01;
            cairo_t* cr = cairo_create(canvas.surface());
            score::paintScore(cr, L, a, {}, m);
            cairo_destroy(cr);
            cairo_surface_flush(canvas.surface());
            times.push_back(ms(t0));
        }
        std::snprintf(line, sizeof line, "| %s | %.2f |\n", z.name, median(times));
        out << line;
    }
    // One step of dragging a knot in that score: the move command (merged into one undo step).
    {
        core::AnimationDocument doc(Animation{a});
        std::vector<double> times;
        std::vector<core::KnotRef> knot{{a.channels.front().parameter, 9000}};
        for (int i = 0; i < 60; ++i) {
            const auto t0 = Clock::now();
            knot = core::moveKnots(doc, &face.profile, knot, 0, i % 2 ? 0.01 : -0.01, "bench");
            times.push_back(ms(t0));
        }
        std::snprintf(line, sizeof line, "knot drag step in that score (the move command, one channel of 18,000 knots): %.3f ms; median of 60\n", median(times));
        out << line;
    }
    // One step of dragging the cursor: the values at the new time, the face posed and drawn at
    // the editor's size, and the score redrawn with its cursor moved (the studio does all three).
    {
        score::ScoreView v;
        v.pixelsPerSecond = (w - 188) / 10.0;
        v.timeStart = 300;
        v.fps = 30;
        RasterCanvas faceCanvas(1000, 700);
        const Affine view = fitTransform(face.width, face.height, 1000, 700);
        ParameterValues values(face.profile);
        std::vector<double> total, posing;
        for (int i = 0; i < 60; ++i) {
            const double t = 300 + i * 0.0333;
            const auto t0 = Clock::now();
            a.valuesAt(t, values);
            renderPose(pose(face, values), faceCanvas, view, Colour{255, 255, 255, 255});
            posing.push_back(ms(t0));
            const score::ScoreLayout L(a, &face.profile, {}, v, w, h);
            score::ScoreMarks m;
            m.cursor = t;
            cairo_t* cr = cairo_create(canvas.surface());
            score::paintScore(cr, L, a, {}, m);
            cairo_destroy(cr);
            cairo_surface_flush(canvas.surface());
            total.push_back(ms(t0));
        }
        std::snprintf(line, sizeof line,
                      "cursor drag step, %s (values + pose + draw the face 1000x700, then the score): %.2f ms (the face alone %.2f ms); median of 60\n",
                      face.name.c_str(), median(total), median(posing));
        out << line;
    }
}

} // namespace chartoon::cli
