// Reading and writing .ctexpr and .cttimeline (docs/expressions.md).
#include <chartoon/error.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/input_file.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace chartoon {

namespace fs = std::filesystem;

double ExpressionEnvelope::at(double t, bool justBefore) const {
    const double top = onset + apex, end = length();
    // The phases are half-open, [start, end) from t on and (start, end] just before it, so a
    // phase of no time is skipped on either side of it: a jump.
    auto before = [&](double edge) { return justBefore ? t <= edge : t < edge; };
    if (before(0)) return 0;
    if (before(onset)) return t / onset; // onset > 0 here
    if (before(top)) return 1;
    if (before(end)) return 1 - (t - top) / offset; // offset > 0 here
    return 0;
}

const char* blendName(ExpressionBlend b) {
    switch (b) {
    case ExpressionBlend::Add: return "add";
    case ExpressionBlend::Multiply: return "multiply";
    case ExpressionBlend::Overwrite: return "overwrite";
    }
    return "add";
}

namespace {

double seconds(const XmlReader& r, const XmlElement& e, const char* key, double fallback) {
    const double v = r.number(e, key, fallback);
    if (!std::isfinite(v) || v < 0 || v > limits::duration) r.fail(e, std::string("<") + e.name + "> " + key + " must be from 0 to " + formatNumber(limits::duration) + " seconds, not " + formatNumber(v));
    return v;
}

double fraction(const XmlReader& r, const XmlElement& e, const char* key, double fallback, double max = 1) {
    const double v = r.number(e, key, fallback);
    if (!std::isfinite(v) || v < 0 || v > max) r.fail(e, std::string("<") + e.name + "> " + key + " must be from 0 to " + formatNumber(max) + ", not " + formatNumber(v));
    return v;
}

} // namespace

Expression readExpression(const XmlDocument& doc) {
    XmlReader r(doc.file);
    const XmlElement& root = doc.root;
    r.expectRoot(root, "chartoon-expression", expressionFormatVersion, "expression");
    Expression x;
    x.name = r.string(root, "name");
    x.feature = r.string(root, "feature");
    const std::string blend = r.string(root, "blend", "add");
    if (blend == "add") x.blend = ExpressionBlend::Add;
    else if (blend == "multiply") x.blend = ExpressionBlend::Multiply;
    else if (blend == "overwrite") x.blend = ExpressionBlend::Overwrite;
    else r.fail(root, "blend is add, multiply or overwrite, not '" + blend + "'");
    x.weight = fraction(r, root, "weight", 1);
    Diagnostics diag;
    std::set<std::string> seen;
    bool envelope = false, vary = false;
    for (const auto& e : root.children) {
        try {
            if (e.name == "envelope") {
                if (envelope) r.fail(e, "a second <envelope>");
                envelope = true;
                x.envelope = {seconds(r, e, "onset", x.envelope.onset), seconds(r, e, "apex", x.envelope.apex), seconds(r, e, "offset", x.envelope.offset)};
            } else if (e.name == "vary") {
                if (vary) r.fail(e, "a second <vary>");
                vary = true;
                x.vary = {fraction(r, e, "intensity", 0), fraction(r, e, "timing", 0), fraction(r, e, "value", 0)};
            } else if (e.name == "target") {
                ExpressionTarget t{r.requireString(e, "param"), r.requireNumber(e, "value"), e.line};
                if (t.parameter.empty()) r.fail(e, "<target> param is empty");
                if (!std::isfinite(t.value)) r.fail(e, "<target> value must be a number");
                if (!seen.insert(t.parameter).second) r.fail(e, "a second target for '" + t.parameter + "'");
                x.targets.push_back(std::move(t));
            } else {
                r.fail(e, "unknown element <" + e.name + "> in <chartoon-expression>");
            }
        } catch (const Error& err) {
            diag.add(err);
        }
    }
    if (x.targets.empty() && diag.errors().empty()) diag.add(r.error(root, "an expression needs at least one <target>"));
    if (x.envelope.length() <= 0 && diag.errors().empty()) diag.add(r.error(root, "its envelope lasts 0 s: the expression would change nothing"));
    diag.throwIfAny();
    return x;
}

Expression loadExpression(const fs::path& file, Diagnostics* warnings) {
    XmlDocument doc = readXmlFile(file);
    Expression x = readExpression(doc);
    if (warnings) reportUnread(doc.root, doc.file, *warnings);
    return x;
}

XmlElement expressionToXml(const Expression& x) {
    XmlElement root("chartoon-expression");
    root.set("format", expressionFormatVersion);
    if (!x.name.empty()) root.set("name", x.name);
    if (!x.feature.empty()) root.set("feature", x.feature);
    root.set("blend", std::string(blendName(x.blend)));
    if (x.weight != 1) root.set("weight", x.weight);
    root.addChild("envelope").set("onset", x.envelope.onset).set("apex", x.envelope.apex).set("offset", x.envelope.offset);
    if (!(x.vary == ExpressionVariation{}))
        root.addChild("vary").set("intensity", x.vary.intensity).set("timing", x.vary.timing).set("value", x.vary.value);
    for (const auto& t : x.targets) root.addChild("target").set("param", t.parameter).set("value", t.value);
    return root;
}

void saveExpression(const Expression& x, const fs::path& file) { writeXmlFile(file, expressionToXml(x)); }

ExpressionTimeline readTimeline(const XmlDocument& doc) {
    XmlReader r(doc.file);
    const XmlElement& root = doc.root;
    r.expectRoot(root, "chartoon-timeline", timelineFormatVersion, "expression timeline");
    ExpressionTimeline t;
    t.name = r.string(root, "name");
    Diagnostics diag;
    for (const auto& e : root.children) {
        try {
            if (e.name != "expression") r.fail(e, "unknown element <" + e.name + "> in <chartoon-timeline>");
            TimelineEntry entry;
            const std::string& file = r.requireString(e, "file");
            if (file.empty()) r.fail(e, "<expression> file is empty");
            entry.file = resolveBeside(doc.file, file);
            entry.start = seconds(r, e, "start", 0);
            entry.intensity = fraction(r, e, "intensity", 1);
            if (e.attribute("hold")) entry.hold = seconds(r, e, "hold", 0);
            entry.prefix = r.string(e, "prefix");
            entry.line = e.line;
            t.entries.push_back(std::move(entry));
        } catch (const Error& err) {
            diag.add(err);
        }
    }
    diag.throwIfAny();
    return t;
}

ExpressionTimeline loadTimeline(const fs::path& file, Diagnostics* warnings) {
    XmlDocument doc = readXmlFile(file);
    ExpressionTimeline t = readTimeline(doc);
    if (warnings) reportUnread(doc.root, doc.file, *warnings);
    return t;
}

XmlElement timelineToXml(const ExpressionTimeline& t, const fs::path& file) {
    XmlElement root("chartoon-timeline");
    root.set("format", timelineFormatVersion);
    if (!t.name.empty()) root.set("name", t.name);
    for (const auto& e : t.entries) {
        XmlElement& x = root.addChild("expression");
        x.set("file", writtenBeside(file, e.file).generic_string()).set("start", e.start);
        if (e.intensity != 1) x.set("intensity", e.intensity);
        if (e.hold >= 0) x.set("hold", e.hold);
        if (!e.prefix.empty()) x.set("prefix", e.prefix);
    }
    return root;
}

void saveTimeline(const ExpressionTimeline& t, const fs::path& file) { writeXmlFile(file, timelineToXml(t, file)); }

} // namespace chartoon
