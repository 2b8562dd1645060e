#include <chartoon/score/score_painter.hpp>

#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>

namespace chartoon::score {

namespace {

struct Rgb {
    double r, g, b;
};
constexpr Rgb paper{0.976, 0.973, 0.961}, staffA{1, 1, 1}, staffB{0.955, 0.96, 0.97}, ink{0.16, 0.17, 0.2}, faint{0.55, 0.57, 0.62},
              band{0.9, 0.93, 0.98}, line{0.13, 0.36, 0.72}, chosenInk{0.95, 0.45, 0.1}, cursorRed{0.85, 0.12, 0.12},
              groupBar{0.86, 0.88, 0.92}, labelFill{0.99, 0.93, 0.74}, labelChosen{0.99, 0.75, 0.45}, wave{0.45, 0.58, 0.75};

void colour(cairo_t* cr, Rgb c, double a = 1) { cairo_set_source_rgba(cr, c.r, c.g, c.b, a); }

void fillRect(cairo_t* cr, double x, double y, double w, double h, Rgb c, double a = 1) {
    colour(cr, c, a);
    cairo_rectangle(cr, x, y, w, h);
    cairo_fill(cr);
}

void text(cairo_t* cr, double x, double y, const std::string& s, Rgb c, double size = 11, bool bold = false) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    colour(cr, c);
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, s.c_str());
}

double textWidth(cairo_t* cr, const std::string& s, double size = 11) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    return e.x_advance;
}

// A value for a header: short, no float noise.
std::string shortNumber(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

// The ruler's step: the smallest of 1, 2, 5 × 10^k seconds at least `minPixels` apart.
double niceStep(double pixelsPerSecond, double minPixels) {
    const double raw = minPixels / std::max(pixelsPerSecond, 1e-9);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

std::string timeText(double t, double step) {
    char b[32];
    // As many decimals as the step needs: 0.12 s steps show 0.12, 0.24, …
    const bool tenths = std::abs(step * 10 - std::round(step * 10)) < 1e-6;
    if (t >= 60) {
        // Rounded to what is shown before the minutes are taken, so 119.96 s reads 2:00.0,
        // not 1:60.0.
        const double scale = step < 1 ? (tenths ? 10 : 100) : 1, shown = std::round(t * scale) / scale;
        const int m = static_cast<int>(std::floor(shown / 60 + 1e-9));
        std::snprintf(b, sizeof b, step < 1 ? (tenths ? "%d:%04.1f" : "%d:%05.2f") : "%d:%02.0f", m, std::max(0.0, shown - 60 * m));
    } else {
        std::snprintf(b, sizeof b, step < 0.1 || !tenths ? "%.2f" : step < 1 ? "%.1f" : "%.0f", t);
    }
    return b;
}

void paintRuler(cairo_t* cr, const ScoreLayout& L) {
    const Rect r = L.ruler();
    fillRect(cr, r.x, r.y, r.width, r.height, groupBar);
    const ScoreView& v = L.view();
    const double step = rulerStep(v.pixelsPerSecond, 70, v.fps);
    const double t0 = L.timeAt(r.x), t1 = L.timeAt(r.right());
    cairo_set_line_width(cr, 1);
    // Frames, when they are far enough apart to see.
    if (v.fps > 0 && v.pixelsPerSecond / v.fps >= 4) {
        colour(cr, faint);
        for (double f = std::ceil(t0 * v.fps); f / v.fps <= t1; ++f) {
            const double x = std::floor(L.xAt(f / v.fps)) + 0.5;
            cairo_move_to(cr, x, r.bottom() - 5);
            cairo_line_to(cr, x, r.bottom());
        }
        cairo_stroke(cr);
    }
    colour(cr, ink);
    for (double k = std::ceil(t0 / step); k * step <= t1; ++k) {
        const double t = k * step, x = std::floor(L.xAt(t)) + 0.5;
        cairo_move_to(cr, x, r.y + 16);
        cairo_line_to(cr, x, r.bottom());
    }
    cairo_stroke(cr);
    for (double k = std::ceil(t0 / step); k * step <= t1; ++k) {
        const double t = k * step;
        std::string s = timeText(t, step) + (t >= 60 ? "" : " s");
        const double frame = t * v.fps;
        if (v.fps > 0 && step * v.fps >= 1 - 1e-9 && std::abs(frame - std::round(frame)) < 1e-6) s += "  " + std::to_string(static_cast<long>(std::lround(frame)));
        text(cr, L.xAt(t) + 3, r.y + 13, s, ink, 10);
    }
}

void paintOverview(cairo_t* cr, const ScoreLayout& L, const Animation& a, double cursor) {
    const Rect o = L.overview();
    fillRect(cr, 0, 0, L.width(), o.height, groupBar);
    // Where each channel has knots, as a faint band.
    colour(cr, faint, 0.5);
    for (const auto& c : a.channels)
        if (!c.knots.empty()) cairo_rectangle(cr, L.overviewX(c.startTime()), o.y + 6, std::max(1.0, L.overviewX(c.endTime()) - L.overviewX(c.startTime())), 6);
    cairo_fill(cr);
    const double x0 = L.overviewX(L.timeAt(L.staves().x)), x1 = L.overviewX(L.timeAt(L.staves().right()));
    colour(cr, line, 0.25);
    cairo_rectangle(cr, x0, o.y + 1, std::max(2.0, x1 - x0), o.height - 2);
    cairo_fill_preserve(cr);
    colour(cr, line);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    fillRect(cr, L.overviewX(cursor) - 1, o.y, 2, o.height, cursorRed);
    text(cr, 6, 13, "overview", faint, 10);
}

void paintWave(cairo_t* cr, const ScoreLayout& L, const Waveform* w) {
    const Rect r = L.wave();
    if (r.height <= 0) return;
    fillRect(cr, 0, r.y, L.width(), r.height, staffB);
    text(cr, 8, r.y + r.height / 2 + 4, "sound", ink, 11, true);
    if (!w || w->peaks.empty()) return;
    colour(cr, wave);
    const double mid = r.y + r.height / 2.0, half = r.height / 2.0 - 2;
    for (int x = r.x; x < r.right(); ++x) {
        const double ta = L.timeAt(x), tb = L.timeAt(x + 1);
        long a = static_cast<long>(std::floor(ta / w->blockSeconds)), b = static_cast<long>(std::ceil(tb / w->blockSeconds));
        a = std::max(0L, a);
        b = std::min(static_cast<long>(w->peaks.size()), std::max(b, a + 1));
        float peak = 0;
        for (long i = a; i < b; ++i) peak = std::max(peak, w->peaks[static_cast<std::size_t>(i)]);
        if (peak <= 0) continue;
        const double h = std::max(0.5, peak * half);
        cairo_rectangle(cr, x, mid - h, 1, 2 * h);
    }
    cairo_fill(cr);
}

void paintLabels(cairo_t* cr, const ScoreLayout& L, const std::vector<LabelTrack>& labels, const ScoreMarks& m) {
    std::set<core::LabelRef> chosenLabels(m.labels.begin(), m.labels.end());
    for (const auto& row : L.labelRows()) {
        const Rect r = row.area;
        if (r.bottom() < L.staves().y || r.y > L.height()) continue;
        fillRect(cr, r.x, r.y, r.width, r.height, row.track % 2 ? staffB : staffA);
        const auto& track = labels[row.track];
        const double t0 = L.timeAt(r.x), t1 = L.timeAt(r.right());
        for (std::size_t i = 0; i < track.labels.size(); ++i) {
            const Label& l = track.labels[i];
            if (l.end < t0 || l.start > t1) continue;
            const double a = L.xAt(l.start), b = std::max(L.xAt(l.end), a + 2);
            const bool sel = chosenLabels.count({row.track, i}) > 0;
            fillRect(cr, a, r.y + 3, b - a, r.height - 6, sel ? labelChosen : labelFill);
            colour(cr, faint);
            cairo_set_line_width(cr, 1);
            cairo_rectangle(cr, std::floor(a) + 0.5, r.y + 3.5, std::max(1.0, std::floor(b - a)), r.height - 7);
            cairo_stroke(cr);
            if (b - a > 8) {
                cairo_save(cr);
                cairo_rectangle(cr, a, r.y, b - a, r.height);
                cairo_clip(cr);
                text(cr, a + 3, r.y + r.height / 2.0 + 4, l.text, ink, 10);
                cairo_restore(cr);
            }
        }
    }
}

// Fills whole-pixel boxes, clipped to `clip`, in one solid colour. Into an image surface drawn
// without a transform they are written straight into its pixels (thousands of one-pixel columns
// cost Cairo's rasteriser milliseconds, the memory a fraction of one); otherwise through Cairo.
template <class Spans>
void fillSpans(cairo_t* cr, const Spans& spans, const Rect& clip, Rgb c) {
    cairo_surface_t* target = cairo_get_target(cr);
    cairo_matrix_t m;
    cairo_get_matrix(cr, &m);
    double dx = 0, dy = 0;
    cairo_surface_get_device_offset(target, &dx, &dy);
    const bool plain = m.xx == 1 && m.yy == 1 && m.xy == 0 && m.yx == 0 && m.x0 == 0 && m.y0 == 0 && dx == 0 && dy == 0;
    const bool image = cairo_surface_get_type(target) == CAIRO_SURFACE_TYPE_IMAGE &&
                       (cairo_image_surface_get_format(target) == CAIRO_FORMAT_ARGB32 || cairo_image_surface_get_format(target) == CAIRO_FORMAT_RGB24);
    if (plain && image) {
        cairo_surface_flush(target);
        unsigned char* data = cairo_image_surface_get_data(target);
        const int stride = cairo_image_surface_get_stride(target), w = cairo_image_surface_get_width(target), h = cairo_image_surface_get_height(target);
        const int x0 = std::max(0, clip.x), x1 = std::min(w, clip.right()), y0 = std::max(0, clip.y), y1 = std::min(h, clip.bottom());
        const std::uint32_t pixel = 0xff000000u | static_cast<std::uint32_t>(std::lround(c.r * 255)) << 16 |
                                    static_cast<std::uint32_t>(std::lround(c.g * 255)) << 8 | static_cast<std::uint32_t>(std::lround(c.b * 255));
        for (const auto& sp : spans) {
            const int l = std::max(x0, sp.left), rr = std::min(x1, sp.right), t = std::max(y0, sp.top), b = std::min(y1, sp.bottom);
            for (int y = t; y < b; ++y) {
                auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
                for (int x = l; x < rr; ++x) row[x] = pixel;
            }
        }
        cairo_surface_mark_dirty_rectangle(target, x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
        return;
    }
    cairo_save(cr);
    cairo_rectangle(cr, clip.x, clip.y, clip.width, clip.height);
    cairo_clip(cr);
    colour(cr, c);
    for (const auto& sp : spans) cairo_rectangle(cr, sp.left, sp.top, sp.right - sp.left, sp.bottom - sp.top);
    cairo_fill(cr);
    cairo_restore(cr);
}

// The channel's line over the staff: knot to knot, or per pixel column its lowest and highest
// value where knots are denser than pixels.
void paintChannel(cairo_t* cr, const ScoreLayout& L, const Staff& s, const Channel& c, const std::set<std::size_t>& chosen) {
    if (c.knots.empty()) return;
    const Rect r = s.area;
    const double t0 = L.timeAt(r.x - 1), t1 = L.timeAt(r.right() + 1);
    auto first = std::lower_bound(c.knots.begin(), c.knots.end(), t0, [](const Knot& k, double t) { return k.time < t; });
    auto last = std::upper_bound(first, c.knots.end(), t1, [](double t, const Knot& k) { return t < k.time; });
    const std::size_t from = first == c.knots.begin() ? 0 : static_cast<std::size_t>(first - c.knots.begin()) - 1;
    const std::size_t to = last == c.knots.end() ? c.knots.size() : static_cast<std::size_t>(last - c.knots.begin()) + 1;
    colour(cr, line);
    cairo_set_line_width(cr, 1.5);
    const auto& k = c.knots;
    // Held before the first knot and after the last.
    if (from == 0) {
        cairo_move_to(cr, r.x, L.yAt(s, k.front().value));
        cairo_line_to(cr, L.xAt(k.front().time), L.yAt(s, k.front().value));
    } else {
        cairo_move_to(cr, L.xAt(k[from].time), L.yAt(s, k[from].value));
    }
    const double visibleKnots = static_cast<double>(to - from);
    if (visibleKnots * 3 > r.width) {
        // Dense: each pixel column filled from its lowest to its highest value, counting where
        // the line came in from, so the trace stays joined; columns without knots since the
        // last are covered by the next one's span (a straight run).
        struct Span {
            int left, right, top, bottom; // pixels, right and bottom exclusive
        };
        std::vector<Span> spans;
        spans.reserve(static_cast<std::size_t>(r.width) + 1);
        double previous = L.yAt(s, k[from].value);
        double previousCol = std::floor(L.xAt(k[from].time)) - 1;
        std::size_t i = from;
        while (i < to) {
            const double col = std::floor(L.xAt(k[i].time));
            double lo = previous, hi = previous;
            while (i < to && std::floor(L.xAt(k[i].time)) == col) {
                const double y = L.yAt(s, k[i].value);
                lo = std::min(lo, y);
                hi = std::max(hi, y);
                previous = y;
                ++i;
            }
            const double left = std::min(col, previousCol + 1);
            spans.push_back({static_cast<int>(left), static_cast<int>(col) + 1, static_cast<int>(std::floor(lo - 0.5)), static_cast<int>(std::ceil(hi + 0.5))});
            previousCol = col;
        }
        fillSpans(cr, spans, r, line);
        // The held ends, as lines.
        cairo_move_to(cr, r.x, L.yAt(s, k.front().value));
        if (from == 0) cairo_line_to(cr, L.xAt(k.front().time), L.yAt(s, k.front().value));
        cairo_new_sub_path(cr);
        if (to == k.size()) {
            cairo_move_to(cr, L.xAt(k.back().time), L.yAt(s, k.back().value));
            cairo_line_to(cr, r.right(), L.yAt(s, k.back().value));
        }
        cairo_stroke(cr);
    } else {
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_BEVEL);
        cairo_set_antialias(cr, CAIRO_ANTIALIAS_FAST);
        for (std::size_t i = from; i < to; ++i) cairo_line_to(cr, L.xAt(k[i].time), L.yAt(s, k[i].value));
        if (to == k.size()) cairo_line_to(cr, r.right(), L.yAt(s, k.back().value));
        cairo_stroke(cr);
    }
    // Knots, where there is room to see them; selected ones always.
    const bool roomy = visibleKnots * 5 < r.width;
    for (std::size_t i = from; i < to; ++i) {
        const bool sel = chosen.count(i) > 0;
        if (!roomy && !sel) continue;
        const double x = L.xAt(k[i].time), y = L.yAt(s, k[i].value), h = ScoreLayout::knotRadius;
        cairo_rectangle(cr, x - h, y - h, 2 * h, 2 * h);
        colour(cr, sel ? chosenInk : staffA);
        cairo_fill_preserve(cr);
        colour(cr, sel ? chosenInk : line);
        cairo_set_line_width(cr, 1.2);
        cairo_stroke(cr);
    }
}

void paintStaff(cairo_t* cr, const ScoreLayout& L, const Staff& s, std::size_t n, const Animation& a, const ScoreMarks& m) {
    const Rect r = s.area;
    fillRect(cr, 0, r.y, L.width(), r.height, n % 2 ? staffB : staffA);
    // The range: a band from min to max, the neutral as a dashed line.
    const double ymax = L.yAt(s, s.max), ymin = L.yAt(s, s.min), yn = L.yAt(s, s.neutral);
    fillRect(cr, r.x, ymax, r.width, ymin - ymax, band, 0.6);
    colour(cr, faint);
    cairo_set_line_width(cr, 1);
    const double dash[] = {4, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, r.x, std::floor(yn) + 0.5);
    cairo_line_to(cr, r.right(), std::floor(yn) + 0.5);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    // The header: the label, the id when it differs, the range.
    cairo_save(cr);
    cairo_rectangle(cr, 0, r.y, ScoreLayout::headerWidth - 4, r.height);
    cairo_clip(cr);
    // Short staves (zoomed out in value) keep what fits: the label, then the range, then the id.
    text(cr, 14, r.y + std::min(16, r.height - 4), s.label, s.inFace ? ink : cursorRed, 11, true);
    if (s.label != s.parameter && r.height >= 46) text(cr, 14, r.y + 30, s.parameter, faint, 9);
    if (r.height >= 34)
        text(cr, 14, r.y + r.height - 6, shortNumber(s.min) + " … " + shortNumber(s.neutral) + " … " + shortNumber(s.max), faint, 9);
    cairo_restore(cr);
    text(cr, ScoreLayout::headerWidth - 4 - textWidth(cr, shortNumber(s.max), 8), ymax + 8, shortNumber(s.max), faint, 8);
    text(cr, ScoreLayout::headerWidth - 4 - textWidth(cr, shortNumber(s.min), 8), ymin, shortNumber(s.min), faint, 8);
    // The slice, where it covers this staff.
    if (m.slice && (m.sliceChannels.empty() || std::find(m.sliceChannels.begin(), m.sliceChannels.end(), s.parameter) != m.sliceChannels.end())) {
        const double x0 = L.xAt(m.slice->first), x1 = L.xAt(m.slice->second);
        fillRect(cr, x0, r.y, std::max(1.0, x1 - x0), r.height, line, 0.12);
    }
    if (const Channel* c = a.find(s.parameter)) {
        std::set<std::size_t> chosenKnots;
        for (const auto& k : m.knots)
            if (k.parameter == s.parameter) chosenKnots.insert(k.index);
        paintChannel(cr, L, s, *c, chosenKnots);
    }
    colour(cr, groupBar);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, 0, r.bottom() - 0.5);
    cairo_line_to(cr, L.width(), r.bottom() - 0.5);
    cairo_stroke(cr);
}

} // namespace

// With a frame rate, a step of whole frames: a tick between two frames marks a time nothing
// can be at. Round seconds (0.1, 0.2, 0.5, 1, 2, 5 … s) that are whole frames when one is not
// much coarser than asked; else 1, 2, 5 × 10^k frames (at 25 fps: 0.2 s, 10 frames, 1 s, 2 s…).
double rulerStep(double pixelsPerSecond, double minPixels, double fps) {
    const double seconds = niceStep(pixelsPerSecond, minPixels);
    if (!(fps > 0)) return seconds;
    const double raw = minPixels / std::max(pixelsPerSecond, 1e-9) * fps; // frames
    double inFrames = 1e300, inSeconds = 1e300;
    for (double p = 1; p < 1e9; p *= 10)
        for (double m : {1.0, 2.0, 5.0}) {
            if (m * p >= raw - 1e-9) inFrames = std::min(inFrames, m * p);
            const double s = m * p / 10 * fps; // 0.1, 0.2, 0.5, 1, 2, … s in frames
            if (s >= raw - 1e-9 && s >= 1 - 1e-9 && std::abs(s - std::round(s)) < 1e-9) inSeconds = std::min(inSeconds, s);
        }
    const double best = inSeconds <= 2.5 * std::max(raw, 1.0) ? inSeconds : std::min(inFrames, inSeconds);
    return std::max(1.0, best) / fps;
}


void paintScore(cairo_t* cr, const ScoreLayout& L, const Animation& a, const std::vector<LabelTrack>& labels, const ScoreMarks& m) {
    cairo_save(cr);
    fillRect(cr, 0, 0, L.width(), L.height(), paper);
    // The scrolled rows, clipped under the ruler.
    cairo_save(cr);
    cairo_rectangle(cr, 0, L.staves().y, L.width(), L.staves().height);
    cairo_clip(cr);
    paintLabels(cr, L, labels, m);
    for (const auto& row : L.labelRows()) {
        if (row.area.bottom() < L.staves().y || row.area.y > L.height()) continue;
        text(cr, 14, row.area.y + 17, labels[row.track].name, ink, 11, true);
    }
    for (const auto& g : L.groups()) {
        if (g.area.bottom() < L.staves().y || g.area.y > L.height()) continue;
        fillRect(cr, 0, g.area.y, L.width(), g.area.height, groupBar);
        text(cr, 4, g.area.y + 14, std::string(g.collapsed ? "\u25B8 " : "\u25BE ") + g.group + (g.collapsed ? "  (" + std::to_string(g.staves) + ")" : ""), ink, 11, true);
    }
    std::size_t n = 0;
    for (const auto& s : L.staffList()) {
        ++n;
        if (s.area.bottom() < L.staves().y || s.area.y > L.height()) continue;
        paintStaff(cr, L, s, n, a, m);
    }
    cairo_restore(cr);

    paintOverview(cr, L, a, m.cursor);
    paintRuler(cr, L);
    paintWave(cr, L, m.waveform);
    if (m.slice) {
        const double x0 = L.xAt(m.slice->first), x1 = L.xAt(m.slice->second);
        fillRect(cr, x0, L.ruler().y + 18, std::max(1.0, x1 - x0), L.ruler().height - 18, line, 0.45);
    }
    // The header column's edge, and the cursor through everything.
    fillRect(cr, ScoreLayout::headerWidth - 1, L.ruler().y, 1, L.height() - L.ruler().y, faint);
    const double cx = std::floor(L.xAt(m.cursor)) + 0.5;
    if (cx >= L.staves().x) {
        colour(cr, cursorRed);
        cairo_set_line_width(cr, 1.5);
        cairo_move_to(cr, cx, L.ruler().y);
        cairo_line_to(cr, cx, L.height());
        cairo_stroke(cr);
        cairo_move_to(cr, cx - 6, L.ruler().y);
        cairo_line_to(cr, cx + 6, L.ruler().y);
        cairo_line_to(cr, cx, L.ruler().y + 9);
        cairo_close_path(cr);
        cairo_fill(cr);
    }
    if (m.rubberBand) {
        const Rect& b = *m.rubberBand;
        colour(cr, line, 0.15);
        cairo_rectangle(cr, b.x + 0.5, b.y + 0.5, b.width, b.height);
        cairo_fill_preserve(cr);
        colour(cr, line);
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

} // namespace chartoon::score
