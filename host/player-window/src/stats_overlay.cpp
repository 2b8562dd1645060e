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
            std::snprintf(buf, sizeof buf, " (%llu malformed, %llu truncated, %llu oversized, %llu flooding", static_cast<unsigned long long>(s.malformed),
                          static_cast<unsigned long long>(s.truncated), static_cast<unsigned long long>(s.oversized),
                          static_cast<unsigned long long>(s.flooded));
            line += buf;
            if (s.kernelDropped > 0) {
                std::snprintf(buf, sizeof buf, ", %llu by the kernel", static_cast<unsigned long long>(s.kernelDropped));
                line += buf;
            }
            line += ")";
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

// Lines wider than `room` broken between words, the rest indented: a narrow window shows
// every figure rather than cutting the line off. Each word is measured once: Cairo's text
// API sets glyphs at their advances, without kerning, so a line's width is its pieces' sum.
std::vector<std::string> wrapped(cairo_t* cr, const std::vector<std::string>& lines, double room) {
    const double space = advance(cr, " ");
    std::vector<std::string> out;
    for (const std::string& line : lines) {
        if (advance(cr, line) <= room) {
            out.push_back(line);
            continue;
        }
        const std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
        std::string current = line.substr(0, indent);
        double width = static_cast<double>(indent) * space;
        bool empty = true; // no word on the current piece yet
        for (std::size_t at = indent; at < line.size();) {
            // A word and the run of spaces before it (kept, inside a piece: "fps   0 dropped").
            const std::size_t word = std::min(line.find_first_not_of(' ', at), line.size());
            const std::size_t next = std::min(line.find(' ', word), line.size());
            const std::string gap = line.substr(at, word - at), text = line.substr(word, next - word);
            const double w = advance(cr, text);
            at = next;
            if (text.empty()) break;
            if (!empty && width + static_cast<double>(gap.size()) * space + w > room) {
                out.push_back(current);
                current.assign(indent + 4, ' ');
                width = static_cast<double>(indent + 4) * space;
                empty = true;
            }
            if (!empty) {
                current += gap;
                width += static_cast<double>(gap.size()) * space;
            }
            current += text;
            width += w;
            empty = false;
        }
        out.push_back(current);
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
