#include "expression.hpp"

#include <chartoon/mapping/map_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace chartoon::mapping {

std::optional<Rest> parseRest(const std::string& text, std::string* problem) {
    auto fail = [&](const std::string& why) -> std::optional<Rest> {
        if (problem) *problem = why;
        return std::nullopt;
    };
    const auto colon = text.find(':');
    if (colon == std::string::npos) {
        const auto v = parseNumber(text);
        if (!v || !std::isfinite(*v)) return fail("rest '" + text + "' is not a number, 'mean:N' or 'frame:N'");
        return Rest{Rest::Kind::Constant, *v, 0};
    }
    const std::string kind = text.substr(0, colon), count = text.substr(colon + 1);
    const auto n = parseNumber(count);
    const bool whole = n && *n >= 0 && *n <= 1e9 && std::floor(*n) == *n;
    if (kind == "mean") {
        if (!whole || *n < 1) return fail("rest '" + text + "': mean: takes a number of frames, at least 1");
        return Rest{Rest::Kind::MeanOfFirst, 0, static_cast<std::size_t>(*n)};
    }
    if (kind == "frame") {
        if (!whole) return fail("rest '" + text + "': frame: takes a frame number, from 0");
        return Rest{Rest::Kind::Frame, 0, static_cast<std::size_t>(*n)};
    }
    return fail("rest '" + text + "' is not a number, 'mean:N' or 'frame:N'");
}

std::string formatRest(const Rest& r) {
    switch (r.kind) {
    case Rest::Kind::Constant: return formatNumber(r.value);
    case Rest::Kind::MeanOfFirst: return "mean:" + std::to_string(r.count);
    case Rest::Kind::Frame: return "frame:" + std::to_string(r.count);
    }
    return "0";
}

std::optional<Combine> parseCombine(const std::string& text) {
    if (text == "replace") return Combine::Replace;
    if (text == "add") return Combine::Add;
    if (text == "multiply") return Combine::Multiply;
    return std::nullopt;
}

const char* combineName(Combine c) {
    switch (c) {
    case Combine::Replace: return "replace";
    case Combine::Add: return "add";
    case Combine::Multiply: return "multiply";
    }
    return "replace";
}

double combineValues(Combine c, double captured, double animation, double neutral) {
    switch (c) {
    case Combine::Replace: return animation;
    case Combine::Add: return captured + (animation - neutral);
    case Combine::Multiply: return neutral + (captured - neutral) * animation;
    }
    return animation;
}

std::filesystem::path MapFile::facePath() const {
    if (face.empty()) return {};
    const std::filesystem::path p(face);
    if (p.is_absolute() || file.empty()) return p;
    return std::filesystem::path(file).parent_path() / p;
}

const Entry* MapFile::find(const std::string& parameter) const {
    for (const auto& e : entries)
        if (e.parameter == parameter) return &e;
    return nullptr;
}

bool isExpressionName(const std::string& name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '.') return false;
    for (unsigned char c : name)
        if (!std::isalnum(c) && c != '_' && c != '.') return false;
    return true;
}

std::vector<std::string> expressionNames(const std::string& expression) {
    mu::Parser p;
    detail::configure(p);
    try {
        p.SetExpr(expression);
        std::vector<std::string> names;
        for (const auto& [name, _] : p.GetUsedVar()) names.push_back(name);
        return names;
    } catch (const mu::Parser::exception_type& e) {
        // "foo(x)" with no function foo: muParser blames the parenthesis; name the function.
        const auto pos = static_cast<std::size_t>(std::max(0, e.GetPos()));
        if (pos < expression.size() && expression[pos] == '(') {
            std::size_t start = pos;
            while (start > 0 && (std::isalnum(static_cast<unsigned char>(expression[start - 1])) || expression[start - 1] == '_' || expression[start - 1] == '.'))
                --start;
            if (start < pos)
                throw Error("'" + expression.substr(start, pos - start) +
                            "' is not a function of map expressions (min, max, avg, sum, abs, clamp, sqrt, exp, log, sin, cos, …)");
        }
        throw Error(detail::describe(e));
    }
}

namespace {

void checkExpression(const XmlReader& r, const XmlElement& e, const std::string& expression, const std::string& what) {
    if (expression.find_first_not_of(" \t\r\n") == std::string::npos) r.fail(e, what + ": the expression is empty");
    try {
        (void)expressionNames(expression);
    } catch (const Error& err) {
        r.fail(e, what + ": '" + expression + "': " + err.message());
    }
}

double finiteNumber(const XmlReader& r, const XmlElement& e, std::string_view key, double fallback) {
    const double v = r.number(e, key, fallback);
    if (!std::isfinite(v)) r.fail(e, std::string(key) + " must be a finite number");
    return v;
}

Rest readRest(const XmlReader& r, const XmlElement& e) {
    std::string problem;
    auto rest = parseRest(*e.attribute("rest"), &problem);
    if (!rest) r.fail(e, problem);
    return *rest;
}

Combine readCombine(const XmlReader& r, const XmlElement& e) {
    const std::string& text = *e.attribute("combine");
    auto c = parseCombine(text);
    if (!c) r.fail(e, "combine '" + text + "' is not replace, add or multiply");
    return *c;
}

} // namespace

namespace {
MapFile readMap(const XmlDocument& doc, Diagnostics* warnings) {
    const XmlReader r(doc.file);
    const XmlElement& root = doc.root;
    r.expectRoot(root, "chartoon-map", mapFormatVersion, "map");
    MapFile m;
    m.file = doc.file;
    m.name = r.string(root, "name");
    m.face = r.string(root, "face");
    if (root.has("rest")) m.rest = readRest(r, root);
    if (root.has("combine")) m.combine = readCombine(r, root);
    if (root.has("au-scale")) {
        m.auScale = finiteNumber(r, root, "au-scale", 0);
        if (!(m.auScale > 0)) r.fail(root, "au-scale is the largest action-unit intensity the map expects (5 for OpenFace's 0–5, 1 for 0–1), not " + formatNumber(m.auScale));
    }

    Diagnostics problems;
    std::set<std::string> defined, mapped; // names seen: a map of thousands of entries stays linear
    for (const auto& e : root.children) {
        problems.collect([&] {
            if (e.name == "define") {
                Define d{r.requireString(e, "name"), r.requireString(e, "expr"), e.line};
                if (!isExpressionName(d.name))
                    r.fail(e, "define name '" + d.name + "' is not a name an expression can use (letters, digits, _ and ., not starting with a digit)");
                if (!defined.insert(d.name).second) r.fail(e, "a second define named '" + d.name + "'");
                checkExpression(r, e, d.expression, "define '" + d.name + "'");
                m.defines.push_back(std::move(d));
            } else if (e.name == "parameter") {
                Entry en;
                en.line = e.line;
                en.parameter = r.requireString(e, "id");
                if (en.parameter.empty()) r.fail(e, "<parameter> id is empty");
                if (!mapped.insert(en.parameter).second) r.fail(e, "a second entry for parameter '" + en.parameter + "'");
                en.expression = r.requireString(e, "expr");
                checkExpression(r, e, en.expression, en.parameter);
                en.gain = finiteNumber(r, e, "gain", 1);
                en.offset = finiteNumber(r, e, "offset", 0);
                en.deadZone = finiteNumber(r, e, "dead-zone", 0);
                if (en.deadZone < 0) r.fail(e, "dead-zone " + formatNumber(en.deadZone) + " is below 0");
                if (e.has("rest")) en.rest = readRest(r, e);
                if (e.has("combine")) en.combine = readCombine(r, e);
                m.entries.push_back(std::move(en));
            }
            // Other elements are reported as unknown below, as in every CharToon file.
        });
    }
    problems.throwIfAny();
    if (m.entries.empty()) r.fail(root, "the map has no <parameter> entries");
    if (warnings) reportUnread(root, doc.file, *warnings);
    return m;
}

} // namespace

MapFile readMapText(const std::string& text, const std::string& fileName, Diagnostics* warnings) {
    return readMap(readXmlText(text, fileName), warnings);
}

MapFile loadMap(const std::filesystem::path& file, Diagnostics* warnings) { return readMap(readXmlFile(file), warnings); }

namespace {
XmlElement mapToXml(const MapFile& m) {
    XmlElement root("chartoon-map");
    root.set("format", mapFormatVersion);
    if (!m.name.empty()) root.set("name", m.name);
    if (!m.face.empty()) root.set("face", m.face);
    if (!(m.rest == Rest{})) root.set("rest", formatRest(m.rest));
    if (m.combine != Combine::Replace) root.set("combine", combineName(m.combine));
    if (m.auScale > 0) root.set("au-scale", m.auScale);
    for (const auto& d : m.defines) root.addChild("define").set("name", d.name).set("expr", d.expression);
    for (const auto& e : m.entries) {
        XmlElement& x = root.addChild("parameter");
        x.set("id", e.parameter).set("expr", e.expression);
        if (e.gain != 1) x.set("gain", e.gain);
        if (e.offset != 0) x.set("offset", e.offset);
        if (e.deadZone != 0) x.set("dead-zone", e.deadZone);
        if (e.rest) x.set("rest", formatRest(*e.rest));
        if (e.combine) x.set("combine", combineName(*e.combine));
    }
    return root;
}
} // namespace

std::string writeMapText(const MapFile& map) { return writeXmlText(mapToXml(map)); }

void saveMap(const MapFile& map, const std::filesystem::path& file) { writeXmlFile(file, mapToXml(map)); }

} // namespace chartoon::mapping
