// Reading and writing .ctanim: the channels' knots, the sound and the label tracks
// (docs/file-formats.md, ".ctanim").
#include <chartoon/animation_file.hpp>
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>

#include <set>

namespace chartoon {

namespace fs = std::filesystem;

namespace {

Channel readChannel(const XmlReader& r, const XmlElement& ce) {
    Channel c;
    c.parameter = r.requireString(ce, "param");
    if (c.parameter.empty()) r.fail(ce, "<channel> param is empty");
    for (const auto& ke : ce.children) {
        if (ke.name != "knot") r.fail(ke, "unknown element <" + ke.name + "> in <channel>");
        Knot k{r.requireNumber(ke, "t"), r.requireNumber(ke, "v")};
        if (k.time < 0) r.fail(ke, "knot time " + formatNumber(k.time) + " is before 0");
        if (k.time > limits::duration)
            r.fail(ke, "knot time " + formatNumber(k.time) + " s is beyond the longest animation CharToon plays (" +
                           formatNumber(limits::duration) + " s)");
        if (!c.knots.empty() && k.time < c.knots.back().time)
            r.fail(ke, "knot at " + formatNumber(k.time) + " s comes after one at " + formatNumber(c.knots.back().time) +
                           " s; knots must be in time order");
        c.knots.push_back(k);
    }
    return c;
}

// A label's problem, or empty.
std::string labelProblem(const Label& l, const Label* previous) {
    if (l.start < 0) return "label '" + l.text + "' starts at " + formatNumber(l.start) + " s, before 0";
    if (l.end < l.start) return "label '" + l.text + "' ends (" + formatNumber(l.end) + " s) before it starts (" + formatNumber(l.start) + " s)";
    if (l.end > limits::duration) return "label '" + l.text + "' ends beyond the longest animation CharToon plays";
    if (previous && (l.start < previous->start || (l.start == previous->start && l.end < previous->end)))
        return "label '" + l.text + "' at " + formatNumber(l.start) + " s comes after one at " + formatNumber(previous->start) +
               " s; labels must be in time order";
    return {};
}

LabelTrack readLabels(const XmlReader& r, const XmlElement& te) {
    LabelTrack t;
    t.name = r.requireString(te, "name");
    if (t.name.empty()) r.fail(te, "<labels> name is empty");
    for (const auto& le : te.children) {
        if (le.name != "label") r.fail(le, "unknown element <" + le.name + "> in <labels>");
        Label l{r.requireNumber(le, "start"), r.requireNumber(le, "end"), r.string(le, "text")};
        if (auto why = labelProblem(l, t.labels.empty() ? nullptr : &t.labels.back()); !why.empty()) r.fail(le, why);
        t.labels.push_back(std::move(l));
    }
    return t;
}

} // namespace

void checkLabelTracks(const std::vector<LabelTrack>& tracks, const std::string& file) {
    std::set<std::string> names;
    for (const auto& t : tracks) {
        if (t.name.empty()) throw Error("a label track has no name", file);
        if (!names.insert(t.name).second) throw Error("a second label track named '" + t.name + "'", file);
        for (std::size_t i = 0; i < t.labels.size(); ++i)
            if (auto why = labelProblem(t.labels[i], i ? &t.labels[i - 1] : nullptr); !why.empty())
                throw Error("label track '" + t.name + "': " + why, file);
    }
}

AnimationFile readAnimationFile(const XmlDocument& doc) {
    XmlReader r(doc.file);
    const XmlElement& root = doc.root;
    r.expectRoot(root, "chartoon-animation", animationFileFormatVersion, "animation");
    const int format = r.integer(root, "format", 1);
    AnimationFile f;
    f.animation.name = r.string(root, "name");
    (void)root.attribute("duration"); // written for people reading the file: known, not needed
    Diagnostics diag;
    std::set<std::string> trackNames;
    for (const auto& e : root.children) {
        try {
            if (e.name == "channel") {
                Channel c = readChannel(r, e);
                if (f.animation.find(c.parameter)) r.fail(e, "a second channel for '" + c.parameter + "'");
                f.animation.channels.push_back(std::move(c));
            } else if (format >= 2 && e.name == "labels") {
                LabelTrack t = readLabels(r, e);
                if (!trackNames.insert(t.name).second) r.fail(e, "a second label track named '" + t.name + "'");
                f.labels.push_back(std::move(t));
            } else if (format >= 2 && e.name == "audio") {
                if (!f.audio.empty()) r.fail(e, "a second <audio>: an animation has one sound");
                const std::string& file = r.requireString(e, "file");
                if (file.empty()) r.fail(e, "<audio> file is empty");
                f.audio = resolveBeside(doc.file, file);
            } else if (e.name == "labels" || e.name == "audio") {
                r.fail(e, "<" + e.name + "> is format 2; this file says format=\"1\"");
            } else {
                r.fail(e, "unknown element <" + e.name + "> in <chartoon-animation>");
            }
        } catch (const Error& err) {
            diag.add(err);
        }
    }
    diag.throwIfAny();
    return f;
}

AnimationFile loadAnimationFile(const fs::path& file, Diagnostics* warnings) {
    XmlDocument doc = readXmlFile(file);
    AnimationFile a = readAnimationFile(doc);
    if (warnings) reportUnread(doc.root, doc.file, *warnings);
    return a;
}

Animation readAnimation(const XmlDocument& doc) { return readAnimationFile(doc).animation; }

Animation loadAnimation(const fs::path& file, Diagnostics* warnings) { return loadAnimationFile(file, warnings).animation; }

XmlElement animationFileToXml(const AnimationFile& a, const fs::path& file) {
    const bool extended = !a.labels.empty() || !a.audio.empty();
    XmlElement root("chartoon-animation");
    root.set("format", extended ? animationFileFormatVersion : 1);
    if (!a.animation.name.empty()) root.set("name", a.animation.name);
    root.set("duration", a.animation.duration()); // for people reading it; not read back
    if (!a.audio.empty()) root.addChild("audio").set("file", writtenBeside(file, a.audio).generic_string());
    for (const auto& c : a.animation.channels) {
        XmlElement& ce = root.addChild("channel");
        ce.set("param", c.parameter);
        for (const auto& k : c.knots) ce.addChild("knot").set("t", k.time).set("v", k.value);
    }
    for (const auto& t : a.labels) {
        XmlElement& te = root.addChild("labels");
        te.set("name", t.name);
        for (const auto& l : t.labels) te.addChild("label").set("start", l.start).set("end", l.end).set("text", l.text);
    }
    return root;
}

void saveAnimationFile(const AnimationFile& a, const fs::path& file) { writeXmlFile(file, animationFileToXml(a, file)); }

XmlElement animationToXml(const Animation& a) { return animationFileToXml(AnimationFile{a, {}, {}}, {}); }

void saveAnimation(const Animation& a, const fs::path& file) { writeXmlFile(file, animationToXml(a)); }

} // namespace chartoon
