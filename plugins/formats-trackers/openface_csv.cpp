#include "openface_csv.hpp"
#include "csv.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace chartoon::formats {
namespace {

// The columns that become channels: action units (intensity AUxx_r, presence AUxx_c), gaze
// (per-eye vectors and OpenFace 2's angles) and head pose. The hundreds of landmark columns
// (x_0, X_0, eye_lmk_…, p_…) describe the face's shape, not the performance to map.
bool channelColumn(std::string_view c) {
    if (c.size() >= 5 && c.substr(0, 2) == "AU" && (c.ends_with("_r") || c.ends_with("_c"))) return true;
    return c.starts_with("gaze_") || c.starts_with("pose_");
}

struct Sample {
    long frame;
    double time;
    bool ok;
    int line;
    std::vector<double> values;
};

} // namespace

ImporterType openFaceCsvImporter() {
    ImporterType t;
    t.id = "openface.csv";
    t.displayName = "OpenFace FeatureExtraction (CSV)";
    t.extensions = {".csv"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        const auto cells = splitCells(head.substr(0, head.find('\n')));
        return cells.size() > 3 && cells[0] == "frame" && (cells[1] == "timestamp" || (cells[1] == "face_id" && cells[2] == "timestamp"));
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        const std::string name = file.string();
        std::ifstream in(file, std::ios::binary);
        if (!in) throw Error("cannot open it", name);
        std::string line;
        int lineNo = 0;
        int frameCol = -1, faceCol = -1, timeCol = -1, successCol = -1;
        std::size_t headerCells = 0; // for ragged rows
        std::vector<int> channelCols;
        std::vector<std::string> columns;
        while (std::getline(in, line)) {
            ++lineNo;
            if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
            if (blankLine(line)) continue;
            const auto cells = splitCells(line);
            headerCells = cells.size();
            std::set<std::string_view> seen;
            for (std::size_t i = 0; i < cells.size(); ++i) {
                const std::string_view c = cells[i];
                if (!seen.insert(c).second) throw Error("column '" + std::string(c) + "' appears twice in the header", name, lineNo);
                if (c == "frame") frameCol = static_cast<int>(i);
                else if (c == "face_id") faceCol = static_cast<int>(i);
                else if (c == "timestamp") timeCol = static_cast<int>(i);
                else if (c == "success") successCol = static_cast<int>(i);
                else if (channelColumn(c) && writableName(c)) {
                    channelCols.push_back(static_cast<int>(i));
                    columns.emplace_back(c);
                }
            }
            if (frameCol != 0 || timeCol < 0)
                throw Error("not an OpenFace file: the header must start with frame, (face_id,) timestamp", name, lineNo);
            if (columns.empty()) throw Error("no action unit, gaze or head pose column in the header", name, lineNo);
            break;
        }
        if (frameCol < 0) throw Error("the file is empty", name, std::max(1, lineNo));
        std::vector<Sample> samples;
        std::set<long> faces;
        long face = -1; // the one read: the first in the file
        while (std::getline(in, line)) {
            ++lineNo;
            if (blankLine(line)) continue;
            const auto cells = splitCells(line);
            if (cells.size() != headerCells)
                throw Error("this row has " + std::to_string(cells.size()) + " cells; the header has " + std::to_string(headerCells), name, lineNo);
            auto number = [&](int col, const char* what) {
                auto v = parseNumber(cells[static_cast<std::size_t>(col)]);
                if (!v) throw Error(std::string(what) + ": '" + std::string(cells[static_cast<std::size_t>(col)]) + "' is not a number", name, lineNo);
                return *v;
            };
            const double f = number(frameCol, "frame");
            if (f != std::floor(f) || f < 0 || f > static_cast<double>(limits::frameCount))
                throw Error("frame '" + std::string(cells[0]) + "' is not a frame number (a whole number up to " + std::to_string(limits::frameCount) + ")", name, lineNo);
            if (faceCol >= 0) {
                const double id = number(faceCol, "face_id");
                faces.insert(static_cast<long>(id));
                if (face < 0) face = static_cast<long>(id);
                if (static_cast<long>(id) != face) continue;
            }
            Sample s{static_cast<long>(f), number(timeCol, "timestamp"), successCol < 0 || number(successCol, "success") != 0, lineNo, {}};
            s.values.reserve(channelCols.size());
            for (std::size_t k = 0; k < channelCols.size(); ++k) s.values.push_back(number(channelCols[k], columns[k].c_str()));
            if (!samples.empty() && s.frame <= samples.back().frame)
                throw Error("frame " + std::to_string(s.frame) + " comes after frame " + std::to_string(samples.back().frame), name, lineNo);
            if (!samples.empty() && s.frame - samples.back().frame > 1000)
                throw Error("frames " + std::to_string(samples.back().frame + 1) + " to " + std::to_string(s.frame - 1) + " are missing", name, lineNo);
            samples.push_back(std::move(s));
        }
        if (samples.empty()) throw Error("the file has no frames", name, std::max(1, lineNo));
        if (faces.size() > 1 && warnings)
            warnings->warn(Error("the file tracks " + std::to_string(faces.size()) + " faces; face " + std::to_string(face) + " (the first) is read", name));
        // The rate: frames over the whole span of their timestamps, so that timestamps
        // rounded to milliseconds (15 fps: 0.067, 0.133 …) do not bend it; then snapped to a
        // camera's rate within 0.5 %. OpenFace writes 1 ms steps for image sequences given
        // without a rate; such a step is no camera's, and 30 fps is its default.
        double fps = 30;
        const Sample& firstSample = samples.front();
        const Sample& lastSample = samples.back();
        const double span = lastSample.time - firstSample.time;
        const long spanFrames = lastSample.frame - firstSample.frame;
        if (spanFrames > 0 && span > 0) {
            const double measured = static_cast<double>(spanFrames) / span;
            if (measured <= 240) {
                fps = std::max(std::round(measured * 1000) / 1000, limits::minFrameRate);
                static constexpr double cameraRates[] = {15, 24, 25, 30000.0 / 1001, 30, 50, 60000.0 / 1001, 60};
                double nearest = 0.005; // relative distance: 29.97 and 30 are 0.1 % apart, the nearest wins
                for (const double r : cameraRates)
                    if (const double d = std::abs(measured - r) / r; d <= nearest) nearest = d, fps = r;
            } else if (warnings) {
                warnings->warn(Error("the timestamps step by " + formatNumber(std::round(span / static_cast<double>(spanFrames) * 1e6) / 1e6) +
                                         " s, no camera's rate; read at 30 fps, OpenFace's own default",
                                     name));
            }
        }
        // Frames that failed (success 0) or are missing are gaps: filled between the frames
        // on either side that succeeded, held at the ends.
        std::vector<const Sample*> good;
        for (const auto& s : samples)
            if (s.ok) good.push_back(&s);
        if (good.empty()) throw Error("OpenFace tracked no face in any frame (success is 0 throughout)", name, samples.front().line);
        MovieScript m;
        m.fps = fps;
        m.columns = columns;
        const long first = samples.front().frame, last = samples.back().frame;
        std::size_t gaps = 0, g = 0;
        std::vector<bool> made; // per frame: filled here, no face tracked
        for (long fr = first; fr <= last; ++fr) {
            while (g + 1 < good.size() && good[g + 1]->frame <= fr) ++g;
            const Sample* a = good[g];
            const Sample* b = g + 1 < good.size() ? good[g + 1] : nullptr;
            if (a->frame != fr) ++gaps;
            std::vector<double> row = a->values;
            if (fr < a->frame) row = a->values; // before the first good frame: held
            else if (a->frame != fr && b) {
                const double k = static_cast<double>(fr - a->frame) / static_cast<double>(b->frame - a->frame);
                for (std::size_t c = 0; c < row.size(); ++c) row[c] = a->values[c] + k * (b->values[c] - a->values[c]);
            }
            m.rows.push_back(std::move(row));
            made.push_back(a->frame != fr);
        }
        if (gaps && warnings)
            warnings->warn(Error(std::to_string(gaps) + " frames without a tracked face were filled between the frames around them", name));
        // OpenFace writes intensities 0 to 5; some pipelines scale them to 0–1 first.
        double most = -1;
        for (std::size_t c = 0; c < m.columns.size(); ++c)
            if (m.columns[c].size() >= 5 && m.columns[c].starts_with("AU") && m.columns[c].ends_with("_r"))
                for (const auto& row : m.rows) most = std::max(most, row[c]);
        if (most > 0 && most <= 1 && warnings)
            warnings->warn(Error("its action-unit intensities (AUnn_r) never exceed 1, where OpenFace's run 0 to 5: they look scaled to 0–1 "
                                 "(a map that says its au-scale brings them to it: docs/mapping.md, \"Action-unit scale\")",
                                 name));
        ImportedData d;
        if (gaps) d.labels.push_back(gapsTrack(made, fps, "filled: no face tracked"));
        d.frames = std::move(m);
        return d;
    };
    return t;
}

} // namespace chartoon::formats
