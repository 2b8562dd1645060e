#include "motion3.hpp"
#include "bezier.hpp"
#include "json_layout.hpp"
#include "segments.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <unordered_set>

namespace chartoon::formats {
namespace {

using nlohmann::json;

// The curve targets, the prefix of the channels they become (a parameter's curve is named as
// the parameter it drives), and the order Cubism plays them in.
struct Target {
    const char* name;
    const char* prefix;
};
const Target targets[] = {{"Model", "model."}, {"Parameter", ""}, {"PartOpacity", "part."}};

// What a JSON value is, for messages.
std::string kindOf(const json& v) {
    if (v.is_object()) return "an object";
    if (v.is_array()) return "a list";
    if (v.is_string()) return "a string";
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_null()) return "null";
    return "a number";
}

bool endsWithIgnoringCase(std::string_view s, std::string_view tail) {
    if (s.size() < tail.size()) return false;
    return std::equal(tail.begin(), tail.end(), s.end() - static_cast<std::ptrdiff_t>(tail.size()),
                      [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); });
}

// A channel name becomes a parameter id, a movie-script column and an XML attribute.
bool usableName(std::string_view s) {
    return std::none_of(s.begin(), s.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == '"'; });
}

constexpr int maxNesting = 64;

class MotionReader {
public:
    MotionReader(const std::filesystem::path& file, Diagnostics* warnings) : name_(file.string()), warnings_(warnings) {
        text_ = readInputFile(file, limits::documentBytes, "motion file");
    }

    ImportedData read() {
        const json root = parse();
        layout_ = scanLayout(text_);
        const int rootLine = lineAt(text_, text_.find_first_not_of(" \t\r\n"));
        if (!root.is_object())
            throw Error("not a Live2D motion: the file holds " + kindOf(root) + ", not an object with \"Version\", \"Meta\" and \"Curves\"", name_, rootLine);
        for (const char* key : {"Version", "Meta", "Curves"})
            if (!root.contains(key)) throw Error(std::string("not a Live2D motion: it has no \"") + key + "\"", name_, rootLine);
        const json& version = root.at("Version");
        if (!version.is_number()) throw Error("\"Version\" is " + kindOf(version) + "; it must be a number (3)", name_, topLine("Version"));
        if (version.get<double>() != 3)
            warn("\"Version\" is " + formatNumber(version.get<double>()) + "; CharToon knows motion3.json version 3 and reads it as that", topLine("Version"));
        const json& meta = root.at("Meta");
        if (!meta.is_object()) throw Error("\"Meta\" is " + kindOf(meta) + "; it must be an object", name_, topLine("Meta"));
        const json& curves = root.at("Curves");
        if (!curves.is_array()) throw Error("\"Curves\" is " + kindOf(curves) + "; it must be a list of curves", name_, topLine("Curves"));
        // Keys written with escapes hide curves from the scan: no lines then, rather than wrong ones.
        if (layout_.curves.size() != curves.size()) layout_.curves.clear();
        // It picks how Bezier segments are timed (bezier.hpp); absent means false, as in Cubism.
        bool restricted = false;
        if (auto r = meta.find("AreBeziersRestricted"); r != meta.end()) {
            if (!r->is_boolean())
                throw Error("Meta's \"AreBeziersRestricted\" is " + kindOf(*r) + "; it must be true or false", name_, metaLine("AreBeziersRestricted"));
            restricted = r->get<bool>();
        }
        // Meta's Fps is the rate the motion was made at: the default rate of what is made from
        // it. Its Duration and Loop concern playing in Cubism (when to stop or wrap, the
        // correction at a loop's end), fades blend one motion into the next, and UserData are
        // events for the app: none is a value over time, and all are left unread.
        if (curves.empty()) throw Error("the motion has no curves", name_, topLine("Curves"));
        ImportedData d;
        if (auto fps = meta.find("Fps"); fps != meta.end() && fps->is_number()) {
            const double r = fps->get<double>();
            if (r >= limits::minFrameRate && r <= limits::frameRate) d.rate = r;
        }
        for (std::size_t i = 0; i < curves.size(); ++i) readCurve(curves[i], i, restricted, d.animation);
        if (unknownTargets_ > 1)
            warn(std::to_string(unknownTargets_ - 1) + " more " + (unknownTargets_ == 2 ? "curve" : "curves") + " of a Target CharToon does not read left out",
                 topLine("Curves"));
        // Cubism allocates its arrays from Meta's counts; here the data is recounted, and
        // counts that disagree are only worth a warning.
        checkCount(meta, "CurveCount", curves.size(), "curves");
        if (countsKnown_) {
            checkCount(meta, "TotalSegmentCount", segmentCount_, "segments");
            checkCount(meta, "TotalPointCount", pointCount_, "points");
        }
        if (d.animation.channels.empty())
            throw Error("none of the motion's curves has a Target CharToon reads (Model, Parameter or PartOpacity)", name_, topLine("Curves"));
        return d;
    }

private:
    std::string name_, text_;
    Diagnostics* warnings_;
    JsonLayout layout_;
    // Recounted for Meta's counts; a curve left out whose segments cannot be read makes the
    // totals unknown.
    std::size_t segmentCount_ = 0, pointCount_ = 0;
    bool countsKnown_ = true;
    std::size_t knotCount_ = 0;
    std::size_t unknownTargets_ = 0;
    std::size_t playOrder_ = 0; // the furthest target in Cubism's order so far
    bool outOfOrderTold_ = false;
    std::unordered_set<std::string> channels_;

    // Curve i as a channel of `a`, or left out with a warning when its Target is unknown.
    void readCurve(const json& c, std::size_t i, bool restricted, Animation& a) {
        std::string label = "curve " + std::to_string(i + 1);
        if (!c.is_object()) throw Error(label + " is " + kindOf(c) + "; it must be an object with \"Target\", \"Id\" and \"Segments\"", name_, curveLine(i));
        const std::string target = requireString(c, "Target", label, i, " (Model, Parameter or PartOpacity)");
        const std::string id = requireString(c, "Id", label, i, "");
        if (id.empty()) throw Error(label + "'s \"Id\" is empty", name_, curveLine(i));
        if (!usableName(id)) throw Error(label + "'s \"Id\" holds a quote or a control character", name_, curveLine(i));
        label += " (" + id + ")";
        const auto t = std::find_if(std::begin(targets), std::end(targets), [&](const Target& x) { return target == x.name; });
        if (t == std::end(targets)) {
            // Cubism only logs these too; a later version of the format may add targets.
            if (unknownTargets_++ == 0) warn(label + " has the Target '" + target + "', none of Model, Parameter and PartOpacity: it is left out", curveLine(i));
            countLeftOut(c);
            return;
        }
        const auto order = static_cast<std::size_t>(t - std::begin(targets));
        if (order < playOrder_ && !outOfOrderTold_) {
            warn(label + ", a " + target + " curve, comes after a " + targets[playOrder_].name +
                     " curve: Cubism plays the curves in the order Model, Parameter, PartOpacity and skips it there; CharToon reads it",
                 curveLine(i));
            outOfOrderTold_ = true;
        }
        playOrder_ = std::max(playOrder_, order);
        const std::string channel = std::string(t->prefix) + id;
        if (!channels_.insert(channel).second) throw Error(label + " is a second " + target + " curve for " + id, name_, curveLine(i));

        const auto segments = segmentsOf(c, label, i);
        segmentCount_ += segments.size();
        pointCount_ += pointCount(segments);
        if (!restricted)
            if (const std::size_t k = handlesOutside(segments); k < segments.size())
                warn(label + ": the handles of segment " + std::to_string(k + 1) +
                         " (Bezier) reach outside its times, so the curve can go back in time; they are read as at its start or end time",
                     numberLine(i, segments[k].at));
        Channel ch{channel, {}};
        if (!segmentsToKnots(segments, restricted, limits::knotCount - knotCount_, ch.knots))
            throw Error("the curves need more than " + std::to_string(limits::knotCount) + " knots once their Bezier segments are drawn as straight pieces (within " +
                            formatNumber(bezierTolerance) + " of the curve); an animation holds at most that many",
                        name_, curveLine(i));
        knotCount_ += ch.knots.size();
        a.channels.push_back(std::move(ch));
    }

    // A curve left out still counts in Meta's totals, when its segments can be read.
    void countLeftOut(const json& c) {
        const auto s = c.find("Segments");
        if (s != c.end() && s->is_array() && std::all_of(s->begin(), s->end(), [](const json& v) { return v.is_number(); })) {
            std::vector<double> numbers;
            for (const auto& v : *s) numbers.push_back(v.get<double>());
            const auto read = readSegments(numbers);
            if (const auto* segments = std::get_if<std::vector<Segment>>(&read)) {
                segmentCount_ += segments->size();
                pointCount_ += pointCount(*segments);
                return;
            }
        }
        countsKnown_ = false;
    }

    json parse() {
        if (text_.find_first_not_of(" \t\r\n") == std::string::npos) throw Error("the file is empty", name_, 1);
        // A motion nests 4 deep (the motion, Curves, a curve, its Segments).
        if (const auto deep = nestedDeeperThan(text_, maxNesting); deep != std::string::npos)
            throw Error("lists and objects are nested more than " + std::to_string(maxNesting) + " deep; a motion nests 4 deep", name_, lineAt(text_, deep));
        try {
            json j = json::parse(text_);
            return j;
        } catch (const json::parse_error& e) {
            // e.byte counts the bytes read, the offending one included.
            std::string why = e.what();
            const auto at = why.find("syntax error");
            why = at == std::string::npos ? std::string() : ": " + why.substr(at);
            throw Error("not well-formed JSON" + why, name_, lineAt(text_, e.byte > 0 ? e.byte - 1 : 0));
        } catch (const json::out_of_range&) {
            // A number no double holds, such as 1e999: nlohmann refuses it without a place.
            const auto at = overflowingNumber(text_);
            throw Error("a number is too large: numbers must be finite (no larger than about 1.8e308)", name_, lineAt(text_, at));
        } catch (const json::exception&) {
            throw Error("not well-formed JSON", name_, 1);
        }
    }

    void warn(const std::string& message, int line) const {
        if (warnings_) warnings_->warn(Error(message, name_, line));
    }

    int topLine(const char* key) const {
        const auto it = layout_.topKeys.find(key);
        return it == layout_.topKeys.end() ? 0 : it->second;
    }
    int metaLine(const char* key) const {
        const auto it = layout_.metaKeys.find(key);
        return it == layout_.metaKeys.end() ? 0 : it->second;
    }
    // The line of a curve's Id, or of its start; 0 when the text was not understood.
    int curveLine(std::size_t i) const {
        if (i >= layout_.curves.size()) return 0;
        const auto& c = layout_.curves[i];
        return c.idLine ? c.idLine : c.line;
    }
    // The line of Segments number k of curve i, else of the curve.
    int numberLine(std::size_t i, std::size_t k) const {
        if (i < layout_.curves.size()) {
            const auto& c = layout_.curves[i];
            if (const int l = lineOfElement(text_, c.segments, c.segmentsLine, k)) return l;
        }
        return curveLine(i);
    }

    std::string requireString(const json& c, const char* key, const std::string& label, std::size_t i, const char* what) const {
        const auto v = c.find(key);
        if (v == c.end()) throw Error(label + " has no \"" + key + "\"" + what, name_, curveLine(i));
        if (!v->is_string()) throw Error(label + "'s \"" + key + "\" is " + kindOf(*v) + "; it must be a string" + what, name_, curveLine(i));
        return v->get<std::string>();
    }

    // The curve's Segments, read and checked.
    std::vector<Segment> segmentsOf(const json& c, const std::string& label, std::size_t i) const {
        const auto s = c.find("Segments");
        if (s == c.end()) throw Error(label + " has no \"Segments\"", name_, curveLine(i));
        if (!s->is_array()) throw Error(label + ": \"Segments\" is " + kindOf(*s) + "; it must be a list of numbers", name_, curveLine(i));
        std::vector<double> numbers;
        numbers.reserve(s->size());
        for (const auto& v : *s) {
            if (!v.is_number())
                throw Error(label + ": Segments number " + std::to_string(numbers.size() + 1) + " is " + kindOf(v) + ", not a number", name_,
                            numberLine(i, numbers.size()));
            numbers.push_back(v.get<double>());
        }
        auto read = readSegments(numbers);
        if (auto* problem = std::get_if<SegmentsProblem>(&read)) throw Error(label + ": " + problem->message, name_, numberLine(i, problem->at));
        return std::get<std::vector<Segment>>(std::move(read));
    }

    void checkCount(const json& meta, const char* key, std::size_t actual, const char* what) const {
        const auto v = meta.find(key);
        if (v == meta.end()) return;
        if (v->is_number() && v->get<double>() == static_cast<double>(actual)) return;
        warn(std::string("Meta's ") + key + " is " + (v->is_number() ? formatNumber(v->get<double>()) : kindOf(*v)) + ", but the file has " +
                 std::to_string(actual) + " " + what + "; they are read as they are",
             metaLine(key));
    }
};

} // namespace

ImporterType motion3Importer() {
    ImporterType t;
    t.id = "live2d.motion3";
    t.displayName = "Live2D Cubism motion (motion3.json)";
    t.extensions = {".json"};
    // Several formats are .json: a motion is known by the name Cubism gives it, or by keys
    // only a motion has together (Meta comes first in what Cubism writes, and holds
    // TotalSegmentCount, so the first 4 KiB hold them even when the first curve is long).
    t.sniff = [](const std::filesystem::path& file, std::string_view head) {
        if (endsWithIgnoringCase(file.filename().string(), ".motion3.json")) return true;
        auto has = [&](std::string_view key) { return head.find(key) != std::string_view::npos; };
        return has("\"Meta\"") && has("\"Curves\"") && (has("\"Segments\"") || has("\"TotalSegmentCount\""));
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        MotionReader reader(file, warnings);
        try {
            return reader.read();
        } catch (const nlohmann::json::exception& e) {
            // Every value is checked before it is used; this is only in case one was not.
            throw Error(std::string("could not read the motion: ") + e.what(), file.string());
        }
    };
    return t;
}

} // namespace chartoon::formats
