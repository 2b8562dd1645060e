#include "mediapipe.hpp"
#include "csv.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <sstream>

namespace chartoon::formats {
namespace {

constexpr double defaultFps = 30; // MediaPipe's own examples run cameras at 30

struct Score {
    std::string name;
    double value;
    int line;
};

// One frame's scores into a movie script row, the first frame fixing the channels.
void addFrame(MovieScript& m, const std::vector<Score>& scores, const std::string& file, int line) {
    if (scores.empty()) throw Error("a face with no blendshape scores", file, line);
    if (m.columns.empty()) {
        for (const auto& s : scores) {
            if (!writableName(s.name)) throw Error("blendshape name '" + s.name + "' has a tab, quote or control character", file, s.line);
            if (m.column(s.name) >= 0) throw Error("blendshape '" + s.name + "' is scored twice", file, s.line);
            m.columns.push_back(s.name);
        }
    } else if (scores.size() != m.columns.size()) {
        throw Error("this frame has " + std::to_string(scores.size()) + " blendshapes, the first had " + std::to_string(m.columns.size()), file,
                    scores.front().line);
    }
    std::vector<double> row(m.columns.size());
    for (std::size_t i = 0; i < scores.size(); ++i) {
        const int c = m.column(scores[i].name);
        if (c < 0) throw Error("blendshape '" + scores[i].name + "' is not among the first frame's", file, scores[i].line);
        if (!std::isfinite(scores[i].value)) throw Error("the score of '" + scores[i].name + "' is not a finite number", file, scores[i].line);
        row[static_cast<std::size_t>(c)] = scores[i].value;
    }
    m.rows.push_back(std::move(row));
}

ImportedData framesOf(MovieScript m) {
    ImportedData d;
    d.frames = std::move(m);
    return d;
}

// "  score: 2.922153e-05" → ("score", "2.922153e-05")
bool field(const std::string& line, std::string& key, std::string& value) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) return false;
    auto trim = [](std::string s) {
        const auto b = s.find_first_not_of(" \t\r");
        const auto e = s.find_last_not_of(" \t\r");
        return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    key = trim(line.substr(0, colon));
    value = trim(line.substr(colon + 1));
    return !key.empty();
}

} // namespace

ImporterType mediaPipeTextProtoImporter() {
    ImporterType t;
    t.id = "mediapipe.pbtxt";
    t.displayName = "MediaPipe face blendshapes (ClassificationList text)";
    t.extensions = {".pbtxt"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        return head.find("classification {") != std::string_view::npos || head.find("classification{") != std::string_view::npos;
    };
    t.read = [](const std::filesystem::path& file, Diagnostics*) {
        const std::string name = file.string();
        std::istringstream in(readInputFile(file, limits::documentBytes, "blendshape file"));
        std::vector<Score> scores;
        bool inBlock = false;
        double score = 0;
        bool scored = false;
        std::optional<std::string> label;
        int blockLine = 0, lineNo = 0;
        for (std::string line; std::getline(in, line);) {
            ++lineNo;
            const auto b = line.find_first_not_of(" \t\r");
            if (b == std::string::npos || line[b] == '#') continue;
            const std::string l = line.substr(b, line.find_last_not_of(" \t\r") - b + 1);
            if (!inBlock) {
                if (l != "classification {" && l != "classification{")
                    throw Error("expected 'classification {', found '" + l + "'", name, lineNo);
                inBlock = true;
                blockLine = lineNo;
                scored = false;
                label.reset();
                continue;
            }
            if (l == "}") {
                if (!scored) throw Error("this classification has no score", name, blockLine);
                if (!label) throw Error("this classification has no label", name, blockLine);
                scores.push_back({*label, score, blockLine});
                inBlock = false;
                continue;
            }
            std::string key, value;
            if (!field(l, key, value)) throw Error("expected 'key: value' inside a classification, found '" + l + "'", name, lineNo);
            if (key == "score") {
                const auto v = parseNumber(value);
                if (!v) throw Error("score '" + value + "' is not a number", name, lineNo);
                score = *v;
                scored = true;
            } else if (key == "label" || key == "display_name") {
                if (value.size() < 2 || value.front() != '"' || value.back() != '"') throw Error(key + " should be a quoted string", name, lineNo);
                if (key == "label" || !label) label = value.substr(1, value.size() - 2);
            } else if (key != "index") {
                throw Error("unknown field '" + key + "' in a classification", name, lineNo);
            }
        }
        if (inBlock) throw Error("the last classification is not closed with '}'", name, blockLine);
        // Said where the file ends, where one was looked for.
        if (scores.empty()) throw Error("there are no classifications", name, std::max(1, lineNo));
        MovieScript m;
        m.fps = defaultFps; // one frame: its rate only matters if it is played with others
        addFrame(m, scores, name, 1);
        return framesOf(std::move(m));
    };
    return t;
}

namespace {

using nlohmann::json;

// The line of a byte offset, for nlohmann's parse errors.
int lineAt(const std::string& text, std::size_t offset) {
    offset = std::min(offset, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// nlohmann's values do not know their lines, but the scores come in document order: the k-th
// blendshape read is at the k-th "score" key of the text.
class ScoreLines {
public:
    explicit ScoreLines(const std::string& text) {
        int line = 1;
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] == '\n') ++line;
            else if (text.compare(i, 7, "\"score\"") == 0) lines_.push_back(line);
        }
    }
    int next() { return at_ < lines_.size() ? lines_[at_++] : (lines_.empty() ? 0 : lines_.back()); }
    int peek() const { return at_ < lines_.size() ? lines_[at_] : (lines_.empty() ? 0 : lines_.back()); }

private:
    std::vector<int> lines_;
    std::size_t at_ = 0;
};

std::vector<Score> scoresOf(const json& face, const char* nameKey, const std::string& file, ScoreLines& lines) {
    if (!face.is_array()) throw Error("a face's blendshapes should be a list of {\"" + std::string(nameKey) + "\", \"score\"}", file, lines.peek());
    std::vector<Score> out;
    for (const auto& c : face) {
        const bool hasScore = c.is_object() && c.contains("score");
        const int line = hasScore ? lines.next() : lines.peek();
        if (!c.is_object() || !c.contains(nameKey) || !hasScore || !c[nameKey].is_string() || !c["score"].is_number())
            throw Error("a blendshape should be {\"" + std::string(nameKey) + "\": text, \"score\": number}", file, line);
        out.push_back({c[nameKey].get<std::string>(), c["score"].get<double>(), line});
    }
    return out;
}

// The first face of a list of faces; more are mentioned once.
const json& firstFace(const json& faces, const std::string& file, Diagnostics* warnings, bool& warned, const ScoreLines& lines) {
    if (!faces.is_array() || faces.empty()) throw Error("a frame should list at least one face", file, lines.peek());
    if (faces.size() > 1 && warnings && !warned) {
        warnings->warn(Error(std::to_string(faces.size()) + " faces: the first is read", file, lines.peek()));
        warned = true;
    }
    return faces[0];
}

} // namespace

ImporterType mediaPipeJsonImporter() {
    ImporterType t;
    t.id = "mediapipe.json";
    t.displayName = "MediaPipe face blendshapes (JSON)";
    t.extensions = {".json"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        // "frames" alone is too common a key; "people" and "faceBlendshapes" are these tools' own.
        const bool scores = head.find("\"score\"") != std::string_view::npos;
        return head.find("\"people\"") != std::string_view::npos || head.find("\"faceBlendshapes\"") != std::string_view::npos ||
               (scores && head.find("\"frames\"") != std::string_view::npos);
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        const std::string name = file.string();
        const std::string text = readInputFile(file, limits::documentBytes, "blendshape file");
        json doc;
        try {
            doc = json::parse(text);
        } catch (const json::parse_error& e) {
            throw Error(std::string("not JSON: ") + e.what(), name, lineAt(text, e.byte));
        } catch (const json::exception& e) {
            // 1e999: the parser names the number, not where it is; its first appearance is.
            const std::string what = e.what();
            const auto quoted = what.find("parsing '");
            const std::string token = quoted == std::string::npos ? std::string() : what.substr(quoted + 9, what.find('\'', quoted + 9) - quoted - 9);
            throw Error("a number or string JSON cannot hold: " + what, name, token.empty() ? 1 : lineAt(text, text.find(token)));
        }
        if (!doc.is_object()) throw Error("expected a JSON object with \"people\", \"frames\" or \"faceBlendshapes\"", name, 1);
        MovieScript m;
        m.fps = defaultFps;
        bool warned = false;
        ScoreLines lines(text);
        try {
            if (doc.contains("faceBlendshapes")) {
                const json& face = firstFace(doc["faceBlendshapes"], name, warnings, warned, lines);
                if (!face.is_object() || !face.contains("categories")) throw Error("a face of faceBlendshapes should have \"categories\"", name, lines.peek());
                addFrame(m, scoresOf(face["categories"], "categoryName", name, lines), name, lines.peek());
            } else if (doc.contains("people")) {
                addFrame(m, scoresOf(firstFace(doc["people"], name, warnings, warned, lines), "name", name, lines), name, 0);
            } else if (doc.contains("frames")) {
                const json& frames = doc["frames"];
                if (!frames.is_array() || frames.empty()) throw Error("\"frames\" should be a list of frames", name, lines.peek());
                if (doc.contains("fps")) {
                    if (!doc["fps"].is_number() || !(doc["fps"].get<double>() >= limits::minFrameRate && doc["fps"].get<double>() <= limits::frameRate))
                        throw Error("\"fps\" should be a frame rate from " + formatNumber(limits::minFrameRate) + " to " + formatNumber(limits::frameRate), name,
                                    lineAt(text, text.find("\"fps\"")));
                    m.fps = doc["fps"].get<double>();
                } else if (frames.size() > 1 && warnings) {
                    warnings->warn(Error("the file gives no frame rate; read at 30 fps", name));
                }
                for (std::size_t i = 0; i < frames.size(); ++i) {
                    if (!frames[i].is_object() || !frames[i].contains("people"))
                        throw Error("frame " + std::to_string(i) + " should be an object with \"people\"", name, lines.peek());
                    addFrame(m, scoresOf(firstFace(frames[i]["people"], name, warnings, warned, lines), "name", name, lines), name, 0);
                }
            } else {
                throw Error("expected \"people\", \"frames\" or \"faceBlendshapes\" at the top", name, 1);
            }
        } catch (const json::exception& e) {
            throw Error(std::string("unexpected JSON: ") + e.what(), name, lines.peek());
        }
        return framesOf(std::move(m));
    };
    return t;
}

} // namespace chartoon::formats
