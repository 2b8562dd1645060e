#include "stats_overlay.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace chartoon::playerui {

std::vector<std::string> overlayLines(const player::ScenePlayer& player, const FrameRate& rate) {
    std::vector<std::string> lines;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.1f fps   %zu dropped   %s %.2f s", rate.fps, rate.dropped, rate.playing ? "playing" : "paused", rate.time);
    lines.emplace_back(buf);
    // Frames drawn at once for packets, between the ticks, are not frames of the rate.
    if (rate.drawn > rate.fps * 1.05 + 1) { // a redraw for a key or a resize is not worth a mention
        std::snprintf(buf, sizeof buf, "   (%.0f drawn a second in all, for packets too)", rate.drawn);
        lines.front() += buf;
    }
    for (const auto& v : player.inputs()) {
        const auto s = v.input->stats();
        std::snprintf(buf, sizeof buf, "%s (%s %s): %llu packet%s, %llu dropped", v.input->name().c_str(), v.input->type().protocol.c_str(),
                      v.input->bound().text().c_str(), static_cast<unsigned long long>(s.packets), s.packets == 1 ? "" : "s",
                      static_cast<unsigned long long>(s.dropped()));
        std::string line = buf;
        if (s.dropped() > 0) {
            // Which kinds, so a bad sender is told from a flood.
            std::snprintf(buf, sizeof buf, " (%llu malformed, %llu truncated, %llu oversized, %llu flooding)", static_cast<unsigned long long>(s.malformed),
                          static_cast<unsigned long long>(s.truncated), static_cast<unsigned long long>(s.oversized),
                          static_cast<unsigned long long>(s.flooded));
            line += buf;
        }
        if (v.latency->count() > 0) {
            std::snprintf(buf, sizeof buf, ", latency %.1f ms (p99 %.1f ms)", 1000 * v.latency->median(), 1000 * v.latency->quantile(0.99));
            line += buf;
        }
        if (s.sinceLastPacket < 0) line += ", waiting";
        else if (s.sinceLastPacket > 1) line += ", silent";
        lines.push_back(line);
        // Each kind of drop's latest reason: a flood does not hide a sender's malformed packets.
        for (const auto& [kind, why] : v.input->latestProblems()) lines.push_back("  " + why);
    }
    return lines;
}

namespace {

double advance(cairo_t* cr, const std::string& text) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    return e.x_advance;
}

// Lines wider than `room` broken after a ", " or a space that fits, the rest indented: a
// narrow window shows every figure rather than cutting the line off.
std::vector<std::string> wrapped(cairo_t* cr, const std::vector<std::string>& lines, double room) {
    std::vector<std::string> out;
    for (std::string line : lines) {
        const std::size_t indent = line.find_first_not_of(' ') == std::string::npos ? 0 : line.find_first_not_of(' ');
        const std::string more(indent + 4, ' ');
        while (advance(cr, line) > room) {
            std::size_t cut = std::string::npos;
            // Past the continuation's indent, so that every piece takes some of the text.
            for (std::size_t at = line.find(' ', more.size() + 1); at != std::string::npos; at = line.find(' ', at + 1)) {
                if (advance(cr, line.substr(0, at)) > room) break;
                cut = at;
            }
            const std::size_t rest = cut == std::string::npos ? cut : line.find_first_not_of(' ', cut);
            if (rest == std::string::npos) break; // one word wider than the room: left whole
            out.push_back(line.substr(0, cut));
            line = more + line.substr(rest);
        }
        out.push_back(line);
    }
    return out;
}

} // namespace

PixelRect drawOverlay(cairo_t* cr, const std::vector<std::string>& given, double canvasWidth) {
    cairo_save(cr);
    cairo_select_font_face(cr, "monospace", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 13);
    const double lineHeight = 17, pad = 8;
    const auto lines = canvasWidth > 0 ? wrapped(cr, given, canvasWidth - 12 - 2 * pad) : given;
    double width = 0;
    for (const auto& l : lines) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, l.c_str(), &e);
        width = std::max(width, e.x_advance);
    }
    const double boxWidth = width + 2 * pad, boxHeight = static_cast<double>(lines.size()) * lineHeight + 2 * pad - 4;
    cairo_rectangle(cr, 6, 6, boxWidth, boxHeight);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.65);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        cairo_move_to(cr, 6 + pad, 6 + pad + 10 + static_cast<double>(i) * lineHeight);
        cairo_show_text(cr, lines[i].c_str());
    }
    cairo_restore(cr);
    // The glyphs stay inside the box; a pixel more for its antialiased edge.
    return {5, 5, static_cast<int>(std::ceil(6 + boxWidth)) + 1, static_cast<int>(std::ceil(6 + boxHeight)) + 1};
}

} // namespace chartoon::playerui
