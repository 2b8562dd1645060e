#include "rhubarb.hpp"
#include "mouth_cues.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace chartoon::formats {
namespace {

// "0.05\tD": a number, a tab, a shape.
bool tsvLine(std::string_view l, double* start, std::string* shape) {
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.remove_suffix(1);
    const auto tab = l.find('\t');
    if (tab == std::string_view::npos || l.find('\t', tab + 1) != std::string_view::npos) return false;
    auto v = parseNumber(l.substr(0, tab));
    if (!v) return false;
    if (start) *start = *v;
    if (shape) *shape = std::string(l.substr(tab + 1));
    return true;
}

} // namespace

ImporterType rhubarbTsvImporter() {
    ImporterType t;
    t.id = "rhubarb.tsv";
    t.displayName = "Rhubarb Lip Sync mouth cues (TSV)";
    t.extensions = {".tsv"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        const auto eol = head.find('\n');
        std::string shape;
        return tsvLine(head.substr(0, eol), nullptr, &shape) && rhubarbShape(shape);
    };
    t.read = [](const std::filesystem::path& file, Diagnostics*) {
        const std::string name = file.string();
        std::istringstream in(readInputFile(file, limits::documentBytes, "mouth cue file"));
        std::vector<MouthCue> cues;
        int lineNo = 0;
        for (std::string line; std::getline(in, line);) {
            ++lineNo;
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            MouthCue c;
            c.line = lineNo;
            if (!tsvLine(line, &c.start, &c.shape)) throw Error("expected a time and a mouth shape separated by a tab, like 0.05<tab>D", name, lineNo);
            // Checked here: the cue before ends where this one starts, and would be blamed.
            if (!std::isfinite(c.start) || c.start < 0 || c.start > limits::duration)
                throw Error("a cue's time must be from 0 to " + formatNumber(limits::duration) + " s", name, lineNo);
            // Each cue lasts until the next one starts; the last is a moment.
            if (!cues.empty()) cues.back().end = c.start;
            c.end = c.start;
            cues.push_back(std::move(c));
        }
        for (std::size_t i = 0; i + 1 < cues.size(); ++i)
            if (cues[i].end < cues[i].start) cues[i].end = cues[i].start; // reported as out of order below
        return mouthCuesToData(std::move(cues), name);
    };
    return t;
}

ImporterType rhubarbXmlImporter() {
    ImporterType t;
    t.id = "rhubarb.xml";
    t.displayName = "Rhubarb Lip Sync mouth cues (XML)";
    t.extensions = {".xml"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) { return head.find("<rhubarbResult") != std::string_view::npos; };
    t.read = [](const std::filesystem::path& file, Diagnostics*) {
        XmlDocument doc = readXmlFile(file);
        const XmlReader r(doc.file);
        if (doc.root.name != "rhubarbResult") r.fail(doc.root, "expected <rhubarbResult>, found <" + doc.root.name + ">");
        const XmlElement* list = doc.root.child("mouthCues");
        if (!list) r.fail(doc.root, "<rhubarbResult> has no <mouthCues>");
        std::vector<MouthCue> cues;
        for (const auto& e : list->children) {
            if (e.name != "mouthCue") r.fail(e, "unknown element <" + e.name + "> in <mouthCues>");
            MouthCue c;
            c.line = e.line;
            c.start = r.requireNumber(e, "start");
            c.end = r.requireNumber(e, "end");
            c.shape = e.text;
            c.shape.erase(0, c.shape.find_first_not_of(" \t\r\n"));
            c.shape.erase(c.shape.find_last_not_of(" \t\r\n") + 1);
            cues.push_back(std::move(c));
        }
        return mouthCuesToData(std::move(cues), doc.file);
    };
    return t;
}

ImporterType rhubarbJsonImporter() {
    ImporterType t;
    t.id = "rhubarb.json";
    t.displayName = "Rhubarb Lip Sync mouth cues (JSON)";
    t.extensions = {".json"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) { return head.find("\"mouthCues\"") != std::string_view::npos; };
    t.read = [](const std::filesystem::path& file, Diagnostics*) {
        const std::string name = file.string();
        const std::string text = readInputFile(file, limits::documentBytes, "mouth cue file");
        // The line of a byte, for messages (JSON values carry no lines of their own).
        auto lineAt = [&](std::size_t byte) { return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size())), '\n')); };
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(text);
        } catch (const nlohmann::json::parse_error& e) {
            throw Error("not well-formed JSON", name, lineAt(e.byte));
        } catch (const nlohmann::json::exception& e) {
            // 1e999: the parser names the number, not where it is; its first appearance is.
            const std::string what = e.what();
            const auto quoted = what.find("parsing '");
            const std::string token = quoted == std::string::npos ? std::string() : what.substr(quoted + 9, what.find('\'', quoted + 9) - quoted - 9);
            throw Error("a number or string JSON cannot hold: " + what, name, token.empty() ? 1 : lineAt(text.find(token)));
        }
        if (!j.is_object() || !j.contains("mouthCues") || !j["mouthCues"].is_array())
            throw Error("not Rhubarb's JSON: it has no \"mouthCues\" list", name, 1);
        // Each cue's line: the n-th "start" key of the text.
        std::vector<int> lines;
        std::size_t counted = 0;
        int line = 1;
        for (std::size_t at = text.find("\"start\""); at != std::string::npos; at = text.find("\"start\"", at + 1)) {
            line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(counted), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
            counted = at;
            lines.push_back(line);
        }
        std::vector<MouthCue> cues;
        std::size_t n = 0;
        for (const auto& c : j["mouthCues"]) {
            // A cue without its "start" has no line of its own: the list's is given.
            const int cueLine = n < lines.size() ? lines[n] : lineAt(text.find("\"mouthCues\""));
            ++n;
            if (!c.is_object() || !c.contains("start") || !c.contains("end") || !c.contains("value") || !c["start"].is_number() ||
                !c["end"].is_number() || !c["value"].is_string())
                throw Error("mouth cue " + std::to_string(n) + " needs a numeric start and end and a value (its shape)", name, cueLine);
            cues.push_back({c["start"].get<double>(), c["end"].get<double>(), c["value"].get<std::string>(), cueLine});
        }
        return mouthCuesToData(std::move(cues), name);
    };
    return t;
}

} // namespace chartoon::formats
