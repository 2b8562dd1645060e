#include "live_link_csv.hpp"
#include "csv.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <fstream>

namespace chartoon::formats {
namespace {

// The take's rate is not written in the file: the frame numbers tell it (they count up to
// the rate within each second). A take of under a second is taken to be at the app's default.
double rateFromFrames(double largestFrame, bool crossedASecond) {
    if (!crossedASecond) return 60;
    for (double r : {24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 100.0, 120.0})
        if (largestFrame < r) return r;
    return std::floor(largestFrame) + 1;
}

struct Row {
    double seconds, frames;
    int line;
    std::vector<double> values;
};

} // namespace

bool parseTimecode(std::string_view t, double& seconds, double& frames) {
    int h = 0, m = 0, s = 0;
    auto number = [&](int& out, char sep) {
        const char* end = t.data() + t.size();
        auto [p, ec] = std::from_chars(t.data(), end, out);
        if (ec != std::errc() || p == t.data() || p == end || out < 0) return false;
        if (*p != sep && !(sep == ':' && *p == ';')) return false;
        t.remove_prefix(static_cast<std::size_t>(p - t.data()) + 1);
        return true;
    };
    if (!number(h, ':') || !number(m, ':') || !number(s, ':')) return false;
    if (m > 59 || s > 59 || t.empty()) return false;
    auto v = parseNumber(t);
    if (!v || *v < 0) return false;
    seconds = h * 3600.0 + m * 60.0 + s;
    frames = *v;
    return true;
}

ImporterType liveLinkCsvImporter() {
    ImporterType t;
    t.id = "livelink.csv";
    t.displayName = "Live Link Face take (CSV)";
    t.extensions = {".csv"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        const auto eol = head.find('\n');
        const auto cells = splitCells(head.substr(0, eol));
        return cells.size() > 2 && equalsIgnoringCase(cells[0], "Timecode") && equalsIgnoringCase(cells[1], "BlendShapeCount");
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        const std::string name = file.string();
        std::ifstream in(file, std::ios::binary);
        if (!in) throw Error("cannot open it", name);
        std::string line;
        int lineNo = 0;
        std::vector<std::string> columns;
        while (std::getline(in, line)) {
            ++lineNo;
            if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
            if (blankLine(line)) continue;
            const auto cells = splitCells(line);
            // Both spellings of the count column are written by versions of the app.
            if (cells.size() < 3 || !equalsIgnoringCase(cells[0], "Timecode") || !equalsIgnoringCase(cells[1], "BlendShapeCount"))
                throw Error("not a Live Link Face take: the header must start with Timecode,BlendShapeCount", name, lineNo);
            for (std::size_t i = 2; i < cells.size(); ++i) {
                const std::string_view c = cells[i];
                if (c.empty()) throw Error("column " + std::to_string(i + 1) + " has no name", name, lineNo);
                // Channel names become parameter ids and movie-script columns.
                if (!writableName(c))
                    throw Error("column " + std::to_string(i + 1) + "'s name holds a tab, a quote or a control character", name, lineNo);
                if (std::find(columns.begin(), columns.end(), c) != columns.end())
                    throw Error("column '" + std::string(c) + "' appears twice in the header", name, lineNo);
                columns.emplace_back(c);
            }
            break;
        }
        if (columns.empty()) throw Error("the file is empty", name, std::max(1, lineNo));
        std::vector<Row> rows;
        double largestFrame = 0;
        bool crossedASecond = false;
        while (std::getline(in, line)) {
            ++lineNo;
            if (blankLine(line)) continue;
            const auto cells = splitCells(line);
            if (cells.size() != columns.size() + 2)
                throw Error("this row has " + std::to_string(cells.size()) + " cells; the header has " + std::to_string(columns.size() + 2), name, lineNo);
            Row r{0, 0, lineNo, {}};
            if (!parseTimecode(cells[0], r.seconds, r.frames))
                throw Error("'" + std::string(cells[0]) + "' is not a timecode like 00:32:09:07.867", name, lineNo);
            if (r.frames >= limits::frameRate)
                throw Error("frame " + formatNumber(r.frames) + " of the timecode is past any frame rate (at most " + formatNumber(limits::frameRate) + ")", name, lineNo);
            if (auto count = parseNumber(cells[1]); !count || *count < 0 || *count != std::floor(*count))
                throw Error("the blendshape count '" + std::string(cells[1]) + "' is not a whole number", name, lineNo);
            r.values.reserve(columns.size());
            for (std::size_t i = 2; i < cells.size(); ++i) {
                auto v = parseNumber(cells[i]);
                if (!v) throw Error("column " + columns[i - 2] + ": '" + std::string(cells[i]) + "' is not a number", name, lineNo);
                r.values.push_back(*v);
            }
            largestFrame = std::max(largestFrame, r.frames);
            if (!rows.empty() && r.seconds != rows.front().seconds) crossedASecond = true;
            rows.push_back(std::move(r));
            if (rows.size() > limits::frameCount) throw Error("more than " + std::to_string(limits::frameCount) + " frames", name, lineNo);
        }
        // Said where the file ends, after the header, where its frames were looked for.
        if (rows.empty()) throw Error("the take has no frames", name, std::max(1, lineNo));
        const double fps = rateFromFrames(largestFrame, crossedASecond);
        // Each row in its frame from the first; frames the app skipped are filled in between.
        MovieScript m;
        m.fps = fps;
        m.columns = columns;
        const double t0 = rows.front().seconds + rows.front().frames / fps;
        long previous = -1;
        std::size_t filled = 0;
        std::vector<bool> made; // per frame: filled here, not sent by the app
        for (auto& r : rows) {
            const double at = (r.seconds + r.frames / fps - t0) * fps;
            if (!(at < static_cast<double>(limits::frameCount)))
                throw Error("the take would be longer than " + std::to_string(limits::frameCount) + " frames", name, r.line);
            const long index = std::lround(at);
            if (index <= previous)
                throw Error("the timecode goes back or repeats (frame " + std::to_string(index) + " after " + std::to_string(previous) + ")", name, r.line);
            // The app drops a frame now and then; a jump of more than a second is not that
            // but a take cut or joined, and filling it would invent motion.
            if (previous >= 0 && index - previous > static_cast<long>(fps))
                throw Error("the timecode jumps " + formatNumber(std::round(static_cast<double>(index - previous) / fps * 100) / 100) + " s ahead; frames dropped by the app are filled only up to a second",
                            name, r.line);
            if (previous >= 0 && index > previous + 1) {
                const std::vector<double> before = m.rows.back();
                for (long k = previous + 1; k < index; ++k) {
                    const double f = static_cast<double>(k - previous) / static_cast<double>(index - previous);
                    std::vector<double> mid(columns.size());
                    for (std::size_t c = 0; c < columns.size(); ++c) mid[c] = before[c] + f * (r.values[c] - before[c]);
                    m.rows.push_back(std::move(mid));
                    made.push_back(true);
                    ++filled;
                }
            }
            m.rows.push_back(std::move(r.values));
            made.push_back(false);
            previous = index;
        }
        if (filled && warnings)
            warnings->warn(Error(std::to_string(filled) + (filled == 1 ? " frame" : " frames") + " missing from the take filled in between its neighbours", name));
        ImportedData d;
        if (filled) d.labels.push_back(gapsTrack(made, fps, "filled: dropped by the app"));
        d.frames = std::move(m);
        return d;
    };
    return t;
}

} // namespace chartoon::formats
