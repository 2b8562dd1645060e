#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/parameter.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace chartoon {

int MovieScript::column(const std::string& p) const {
    auto it = std::find(columns.begin(), columns.end(), p);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::size_t MovieScript::frameAt(double t) const {
    const double f = std::round(std::max(0.0, t) * fps);
    return std::min(static_cast<std::size_t>(f), rows.size() - 1);
}

void MovieScript::valuesAt(std::size_t frame, ParameterValues& out) const {
    out.resetToNeutral();
    if (frame >= rows.size()) return;
    const Profile& prof = out.profile();
    for (std::size_t c = 0; c < columns.size(); ++c)
        if (auto i = prof.indexOf(columns[c])) out.setAt(*i, rows[frame][c]);
}

namespace {

std::string trim(std::string s) {
    auto blank = [](unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && blank(static_cast<unsigned char>(s.back()))) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && blank(static_cast<unsigned char>(s[i]))) ++i;
    s.erase(0, i);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, sep)) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == sep) cells.emplace_back();
    // Spreadsheets pad rows with empty cells.
    while (!cells.empty() && cells.back().empty()) cells.pop_back();
    return cells;
}

// "# fps 25", "# fps: 25", "#fps=25"
std::optional<double> fpsOf(const std::string& comment) {
    std::string s = comment.substr(1);
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    auto at = s.find("fps");
    if (at == std::string::npos) return std::nullopt;
    std::string rest = s.substr(at + 3);
    for (char& c : rest)
        if (c == ':' || c == '=') c = ' ';
    return parseNumber(trim(rest));
}

} // namespace

MovieScript readMovieScript(const std::string& textIn, const std::string& file, const MovieReadOptions& opt,
                            MovieReadReport* report) {
    std::string text = textIn;
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    std::istringstream in(text);
    std::string line;
    int lineNo = 0, headerLine = 0;
    MovieScript m;
    std::optional<double> fps;
    std::vector<std::string> header;
    char sep = '\t';
    std::vector<int> keepColumn; // index into header for each kept parameter column
    std::vector<double> times;
    int timeColumn = -1, frameColumn = -1;
    Diagnostics diag;
    std::size_t rowsSeen = 0; // data rows, read or not
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trim(line).empty()) continue;
        if (line[0] == '#') {
            if (auto f = fpsOf(line); f && !fps) {
                if (!(*f >= limits::minFrameRate) || *f > limits::frameRate)
                    throw Error("the frame rate must be from " + formatNumber(limits::minFrameRate) + " to " + formatNumber(limits::frameRate) + " fps", file, lineNo);
                fps = *f;
            } else {
                m.comments.push_back(line);
            }
            continue;
        }
        if (header.empty()) {
            if (line.find('\t') == std::string::npos && line.find(',') != std::string::npos) sep = ',';
            header = split(line, sep);
            headerLine = lineNo;
            for (std::size_t i = 0; i < header.size(); ++i) {
                std::string h = header[i];
                std::string low = h;
                for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                if (low == "frame" && frameColumn < 0) frameColumn = static_cast<int>(i);
                else if (low == "time" && timeColumn < 0) timeColumn = static_cast<int>(i);
                else if (h.empty()) throw Error("column " + std::to_string(i + 1) + " of the header has no name", file, lineNo);
                else if (std::find(m.columns.begin(), m.columns.end(), h) != m.columns.end())
                    throw Error("column '" + h + "' appears twice in the header", file, lineNo);
                else {
                    bool known = !opt.profile || opt.profile->find(h);
                    if (!known && report) report->unknownColumns.push_back(h);
                    if (known || opt.keepUnknownColumns) {
                        m.columns.push_back(h);
                        keepColumn.push_back(static_cast<int>(i));
                    }
                }
            }
            continue;
        }
        std::vector<std::string> cells = split(line, sep);
        // Counted whether or not the row reads, so one bad row does not make every later
        // frame number look wrong.
        const std::size_t expected = rowsSeen++;
        if (cells.size() != header.size()) {
            diag.add(file, lineNo, "this row has " + std::to_string(cells.size()) + " cells, the header (line " +
                                       std::to_string(headerLine) + ") has " + std::to_string(header.size()));
            continue;
        }
        std::vector<double> row;
        row.reserve(keepColumn.size());
        bool ok = true;
        auto number = [&](std::size_t i) -> double {
            auto v = parseNumber(cells[i]);
            if (!v) {
                diag.add(file, lineNo, "column '" + header[i] + "': '" + cells[i] + "' is not a number");
                ok = false;
                return 0;
            }
            return *v;
        };
        if (timeColumn >= 0) times.push_back(number(static_cast<std::size_t>(timeColumn)));
        if (frameColumn >= 0) {
            double f = number(static_cast<std::size_t>(frameColumn));
            if (ok && f != static_cast<double>(expected))
                diag.add(file, lineNo, "frame " + formatNumber(f) + " where frame " + std::to_string(expected) + " comes next");
        }
        for (int c : keepColumn) row.push_back(number(static_cast<std::size_t>(c)));
        if (ok) m.rows.push_back(std::move(row));
        if (m.rows.size() > limits::frameCount)
            throw Error("more than " + std::to_string(limits::frameCount) + " frames; CharToon reads no longer movie scripts", file, lineNo);
        if (diag.errors().size() >= 20) break; // enough to see what is wrong
    }
    if (header.empty()) throw Error("no header row (frame, time, parameter ids…)", file, lineNo ? lineNo : 1);
    diag.throwIfAny();
    if (fps) {
        m.fps = *fps;
    } else if (times.size() >= 2 && times[1] > times[0]) {
        m.fps = 1.0 / (times[1] - times[0]);
        if (!(m.fps <= limits::frameRate) || !(m.fps >= limits::minFrameRate))
            throw Error("the time column gives " + formatNumber(m.fps) + " fps; from " + formatNumber(limits::minFrameRate) + " to " +
                            formatNumber(limits::frameRate) + " are allowed",
                        file, 1);
    } else {
        throw Error("no frame rate: add a line \"# fps 25\" (or a time column)", file, 1);
    }
    if (report && opt.profile)
        for (const auto& p : opt.profile->parameters())
            if (m.column(p.id) < 0) report->missingParameters.push_back(p.id);
    return m;
}

MovieScript loadMovieScript(const std::filesystem::path& file, const MovieReadOptions& o, MovieReadReport* report) {
    return readMovieScript(readInputFile(file, limits::movieBytes, "movie script"), file.string(), o, report);
}

std::string writeMovieScript(const MovieScript& m) {
    std::ostringstream out;
    out << "# CharToon movie script\n# fps " << formatNumber(m.fps) << "\n";
    for (const auto& c : m.comments)
        if (c != "# CharToon movie script") out << c << "\n";
    out << "frame\ttime";
    for (const auto& c : m.columns) out << '\t' << c;
    out << '\n';
    for (std::size_t f = 0; f < m.rows.size(); ++f) {
        out << f << '\t' << formatNumber(static_cast<double>(f) / m.fps);
        for (double v : m.rows[f]) out << '\t' << formatNumber(v);
        out << '\n';
    }
    return out.str();
}

void saveMovieScript(const MovieScript& m, const std::filesystem::path& file) { writeFileAtomically(file, writeMovieScript(m)); }

MovieScript sampleAnimation(const Animation& a, const Profile* profile, double fps, double from, double to) {
    if (!(fps >= limits::minFrameRate) || fps > limits::frameRate)
        throw Error("the frame rate must be from " + formatNumber(limits::minFrameRate) + " to " + formatNumber(limits::frameRate) + " fps");
    if (!std::isfinite(from) || !std::isfinite(to)) throw Error("the start and end times must be finite numbers");
    if (from < 0) throw Error("the start time must not be negative");
    if (to < 0) to = a.duration();
    if (to < from) throw Error("the end time is before the start time");
    if ((to - from) * fps >= static_cast<double>(limits::frameCount))
        throw Error("that is " + formatNumber(std::floor((to - from) * fps) + 1) + " frames; at most " +
                    std::to_string(limits::frameCount) + " are allowed");
    MovieScript m;
    m.fps = fps;
    std::vector<double> neutrals;
    for (const auto& c : a.channels) {
        m.columns.push_back(c.parameter);
        const Parameter* p = profile ? profile->find(c.parameter) : nullptr;
        neutrals.push_back(p ? p->neutral : 0);
    }
    if (profile)
        for (const auto& p : profile->parameters())
            if (m.column(p.id) < 0) {
                m.columns.push_back(p.id);
                neutrals.push_back(p.neutral);
            }
    // Frame times are counted, not summed, so long scripts do not drift.
    const auto frames = static_cast<std::size_t>(std::floor((to - from) * fps + 1e-9)) + 1;
    m.rows.resize(frames);
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = from + static_cast<double>(f) / fps;
        auto& row = m.rows[f];
        row.resize(m.columns.size());
        for (std::size_t c = 0; c < m.columns.size(); ++c)
            row[c] = c < a.channels.size() ? a.channels[c].valueAt(t, neutrals[c]) : neutrals[c];
    }
    return m;
}

Animation movieToAnimation(const MovieScript& m, double tolerance) {
    Animation a;
    for (std::size_t c = 0; c < m.columns.size(); ++c) {
        Channel ch{m.columns[c], {}};
        ch.knots.reserve(m.rows.size());
        for (std::size_t f = 0; f < m.rows.size(); ++f) ch.knots.push_back({static_cast<double>(f) / m.fps, m.rows[f][c]});
        if (tolerance > 0) ch.knots = simplifyKnots(ch.knots, tolerance);
        a.channels.push_back(std::move(ch));
    }
    return a;
}

} // namespace chartoon
