#include "audacity_labels.hpp"
#include "mouth_cues.hpp"
#include <chartoon/phoneme_shapes.hpp>

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cctype>
#include <utility>
#include <cmath>
#include <sstream>

namespace chartoon::formats {
namespace {

// A time as Audacity wrote it: "2.150000", or "2,150000" before 2017 in a comma locale.
std::optional<double> seconds(std::string_view s) {
    std::string t(s);
    if (t.find('.') == std::string::npos) std::replace(t.begin(), t.end(), ',', '.');
    return parseNumber(t);
}

std::vector<std::string_view> tabCells(std::string_view line) {
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
    std::vector<std::string_view> cells;
    std::size_t at = 0;
    while (true) {
        const auto tab = line.find('\t', at);
        cells.push_back(line.substr(at, tab == std::string_view::npos ? std::string_view::npos : tab - at));
        if (tab == std::string_view::npos) break;
        at = tab + 1;
    }
    return cells;
}

// Whether a line is a label: a time, a tab, then a time or text.
bool labelLine(std::string_view line) {
    const auto cells = tabCells(line);
    return cells.size() >= 2 && seconds(cells[0]).has_value() && (cells.size() == 2 || seconds(cells[1]).has_value());
}

// A header as scripts and other tools write one above their labels: "start<tab>stop<tab>text",
// names (not times) in at least the first two cells.
bool headerLine(std::string_view line) {
    const auto cells = tabCells(line);
    if (cells.size() < 2) return false;
    for (std::size_t i = 0; i < 2; ++i) {
        const auto c = cells[i];
        if (c.empty() || !std::isalpha(static_cast<unsigned char>(c.front())) || seconds(c)) return false;
        for (unsigned char ch : c)
            if (!std::isalnum(ch) && ch != ' ' && ch != '_' && ch != '-' && ch != '(' && ch != ')' && ch != '.') return false;
    }
    return true;
}

struct Read {
    Label label;
    int line;
};

} // namespace

ImporterType audacityLabelsImporter() {
    ImporterType t;
    t.id = "audacity.labels";
    t.displayName = "Audacity label track (text)";
    t.extensions = {".txt"};
    // .txt says little: the first line must read as a label with two times.
    // A header line above it may name the columns.
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        if (head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
        auto eol = head.find('\n');
        if (headerLine(head.substr(0, eol)) && eol != std::string_view::npos) {
            head.remove_prefix(eol + 1);
            eol = head.find('\n');
        }
        const auto cells = tabCells(head.substr(0, eol));
        return cells.size() >= 2 && seconds(cells[0]) && seconds(cells[1]);
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        const std::string name = file.string();
        std::string text = readInputFile(file, limits::documentBytes, "label file");
        if (text.substr(0, 3) == "\xEF\xBB\xBF") text.erase(0, 3);
        std::istringstream in(text);
        std::vector<Read> labels;
        int lineNo = 0;
        bool first = true;
        std::vector<std::string_view> header;
        std::string headerText;
        int extraLine = 0, extraCount = 0;
        for (std::string line; std::getline(in, line);) {
            ++lineNo;
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            if (std::exchange(first, false) && headerLine(line)) {
                headerText = line;
                header = tabCells(headerText);
                continue;
            }
            if (line[0] == '\\') {
                // A frequency range for the label above it (or a later version's extra line).
                if (labels.empty()) throw Error("a frequency line (starting with \\) comes before any label", name, lineNo);
                continue;
            }
            if (!labelLine(line))
                throw Error("expected a label: a start time, a tab, an end time, a tab and the text, like 1.5<tab>2.25<tab>hello", name, lineNo);
            const auto cells = tabCells(line);
            // Columns after the text (a speaker, a confidence), as other tools add them.
            if (cells.size() > 3 && seconds(cells[1]) && extraCount++ == 0) extraLine = lineNo;
            Label l;
            l.start = *seconds(cells[0]);
            // The oldest layout had no end: "start<tab>text".
            const bool twoTimes = cells.size() >= 3 || (cells.size() == 2 && seconds(cells[1]));
            l.end = twoTimes ? *seconds(cells[1]) : l.start;
            l.text = std::string(twoTimes ? (cells.size() >= 3 ? cells[2] : std::string_view()) : cells[1]);
            if (!std::isfinite(l.start) || !std::isfinite(l.end) || l.start < 0 || l.end > limits::duration)
                throw Error("a label's times must be from 0 to " + formatNumber(limits::duration) + " s", name, lineNo);
            if (l.end < l.start) throw Error("the label ends (" + formatNumber(l.end) + " s) before it starts (" + formatNumber(l.start) + " s)", name, lineNo);
            labels.push_back({std::move(l), lineNo});
        }
        // Said where the file ends, where labels were looked for.
        if (labels.empty()) throw Error("there are no labels", name, std::max(1, lineNo));
        if (extraCount && warnings) {
            std::string named;
            for (std::size_t i = 3; i < header.size(); ++i) named += (i > 3 ? ", '" : " ('") + std::string(header[i]) + "'" + (i + 1 == header.size() ? ")" : "");
            warnings->warn(Error(std::to_string(extraCount) + (extraCount == 1 ? " label has" : " labels have") +
                                     " more columns than start, end and text; the ones after the text" + named + " are left out",
                                 name, extraLine));
        }
        // Audacity keeps its labels sorted and sorts what it imports; so do we.
        std::stable_sort(labels.begin(), labels.end(), [](const Read& a, const Read& b) { return a.label.start < b.label.start; });

        std::vector<std::string> texts;
        for (const auto& r : labels) texts.push_back(r.label.text);
        const PhonemeSet set = guessPhonemeSet(texts);
        bool phonemes = true;
        for (const auto& s : texts) phonemes = phonemes && shapeOfPhoneme(s, set).has_value();

        ImportedData d;
        if (phonemes) {
            std::vector<MouthCue> cues;
            for (std::size_t i = 0; i < labels.size(); ++i) {
                const Label& l = labels[i].label;
                double end = l.end;
                if (l.start == l.end && i + 1 < labels.size()) end = labels[i + 1].label.start; // a point lasts until the next
                if (!cues.empty() && cues.back().end < l.start) cues.push_back({cues.back().end, l.start, "X", labels[i].line});
                if (cues.empty() && l.start > 0) cues.push_back({0, l.start, "X", labels[i].line});
                cues.push_back({l.start, end, *shapeOfPhoneme(l.text, set), labels[i].line});
            }
            d = mouthCuesToData(std::move(cues), name);
        }
        LabelTrack track{"labels", {}};
        for (auto& r : labels) track.labels.push_back(std::move(r.label));
        d.labels.insert(d.labels.begin(), std::move(track));
        return d;
    };
    return t;
}

} // namespace chartoon::formats
