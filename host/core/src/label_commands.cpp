// Label tracks: add, retime, rename, delete, import from lip-sync and label files, export
// as Audacity labels (docs/animation-editor.md, "Label tracks").
#include <chartoon/core/score_commands.hpp>
#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace chartoon::core {

namespace {

void checkTrack(const std::vector<LabelTrack>& tracks, std::size_t track) {
    if (track >= tracks.size()) throw Error("there is no label track " + std::to_string(track + 1) + " (there are " + std::to_string(tracks.size()) + ")");
}

std::string uniqueTrackName(const std::vector<LabelTrack>& tracks, const std::string& wanted, std::size_t except = SIZE_MAX) {
    const std::string base = wanted.empty() ? "labels" : wanted;
    auto taken = [&](const std::string& n) {
        for (std::size_t i = 0; i < tracks.size(); ++i)
            if (i != except && tracks[i].name == n) return true;
        return false;
    };
    if (!taken(base)) return base;
    for (int k = 2;; ++k)
        if (!taken(base + " " + std::to_string(k))) return base + " " + std::to_string(k);
}

// Where a label goes in time order: after those starting earlier, or at its start and ending no later.
std::size_t placeOf(const LabelTrack& t, const Label& l) {
    return static_cast<std::size_t>(std::upper_bound(t.labels.begin(), t.labels.end(), l, [](const Label& x, const Label& y) {
                                        return x.start < y.start || (x.start == y.start && x.end < y.end);
                                    }) - t.labels.begin());
}

void checkLabel(const Label& l) {
    if (!std::isfinite(l.start) || !std::isfinite(l.end)) throw Error("a label's start and end must be numbers");
    if (l.start < 0) throw Error("label '" + l.text + "' would start at " + formatNumber(l.start) + " s, before 0");
    if (l.end < l.start) throw Error("label '" + l.text + "' would end before it starts");
}

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

bool overlap(const Label& a, const Label& b) { return a.start < b.end && b.start < a.end; }

// Refuses a label that would overlap another of the track; `except` is the label it replaces,
// whose overlaps (a track read with them) are kept, not made.
void checkNoOverlap(const LabelTrack& t, const Label& l, std::size_t except) {
    for (std::size_t i = 0; i < t.labels.size(); ++i)
        if (i != except && overlap(t.labels[i], l) && !(except < t.labels.size() && overlap(t.labels[i], t.labels[except])))
            throw Error("label " + inQuotes(l.text) + " would overlap " + inQuotes(t.labels[i].text) + " (" + formatNumber(t.labels[i].start) + "–" +
                        formatNumber(t.labels[i].end) + " s): labels of one track follow one another; put it in another track");
}

} // namespace

std::pair<double, double> labelRoom(const LabelTrack& track, double around, std::size_t except) {
    double lo = 0, hi = 1e300;
    for (std::size_t i = 0; i < track.labels.size(); ++i) {
        if (i == except) continue;
        const Label& o = track.labels[i];
        if (o.end <= around) lo = std::max(lo, o.end);
        else if (o.start >= around) hi = std::min(hi, o.start);
    }
    return {lo, hi};
}

std::size_t addLabelTrack(AnimationDocument& doc, const std::string& name) {
    auto tracks = doc.labels();
    tracks.push_back({uniqueTrackName(tracks, name), {}});
    const std::string what = "Add label track " + inQuotes(tracks.back().name);
    doc.breakMerge();
    doc.replaceLabels(std::move(tracks), what);
    return doc.labels().size() - 1;
}

void renameLabelTrack(AnimationDocument& doc, std::size_t track, const std::string& name) {
    auto tracks = doc.labels();
    checkTrack(tracks, track);
    if (name.empty()) throw Error("a label track needs a name");
    for (std::size_t i = 0; i < tracks.size(); ++i)
        if (i != track && tracks[i].name == name) throw Error("there is a label track named " + inQuotes(name) + " already");
    const std::string what = "Rename label track " + inQuotes(tracks[track].name) + " to " + inQuotes(name);
    tracks[track].name = name;
    doc.breakMerge();
    doc.replaceLabels(std::move(tracks), what);
}

void removeLabelTrack(AnimationDocument& doc, std::size_t track) {
    auto tracks = doc.labels();
    checkTrack(tracks, track);
    const std::string what = "Remove label track " + inQuotes(tracks[track].name);
    tracks.erase(tracks.begin() + static_cast<std::ptrdiff_t>(track));
    doc.breakMerge();
    doc.replaceLabels(std::move(tracks), what);
}

LabelRef addLabel(AnimationDocument& doc, std::size_t track, Label label) {
    checkLabel(label);
    auto tracks = doc.labels();
    checkTrack(tracks, track);
    auto& t = tracks[track];
    checkNoOverlap(t, label, SIZE_MAX);
    const std::size_t at = placeOf(t, label);
    t.labels.insert(t.labels.begin() + static_cast<std::ptrdiff_t>(at), label);
    doc.breakMerge();
    doc.replaceLabels(std::move(tracks), "Add label " + inQuotes(label.text) + " at " + formatNumber(label.start) + " s");
    return {track, at};
}

LabelRef setLabel(AnimationDocument& doc, LabelRef ref, Label label, const std::string& mergeKey) {
    checkLabel(label);
    auto tracks = doc.labels();
    checkTrack(tracks, ref.track);
    auto& t = tracks[ref.track];
    if (ref.index >= t.labels.size()) throw Error("label track " + inQuotes(t.name) + " has no label " + std::to_string(ref.index + 1));
    const Label old = t.labels[ref.index];
    checkNoOverlap(t, label, ref.index);
    t.labels.erase(t.labels.begin() + static_cast<std::ptrdiff_t>(ref.index));
    const std::size_t at = placeOf(t, label);
    t.labels.insert(t.labels.begin() + static_cast<std::ptrdiff_t>(at), label);
    std::string what = old.text != label.text ? "Rename label " + inQuotes(old.text) + " to " + inQuotes(label.text)
                       : std::abs((old.end - old.start) - (label.end - label.start)) > 1e-9 ? "Retime label " + inQuotes(label.text)
                                                                        : "Move label " + inQuotes(label.text);
    doc.replaceLabels(std::move(tracks), what, mergeKey);
    return {ref.track, at};
}

void deleteLabels(AnimationDocument& doc, const std::vector<LabelRef>& labels) {
    if (labels.empty()) return;
    auto tracks = doc.labels();
    std::set<LabelRef> chosen(labels.begin(), labels.end());
    for (const auto& r : chosen) {
        checkTrack(tracks, r.track);
        if (r.index >= tracks[r.track].labels.size())
            throw Error("label track " + inQuotes(tracks[r.track].name) + " has no label " + std::to_string(r.index + 1));
    }
    for (auto it = chosen.rbegin(); it != chosen.rend(); ++it)
        tracks[it->track].labels.erase(tracks[it->track].labels.begin() + static_cast<std::ptrdiff_t>(it->index));
    doc.breakMerge();
    doc.replaceLabels(std::move(tracks), chosen.size() == 1 ? "Delete a label" : "Delete " + std::to_string(chosen.size()) + " labels");
}

std::size_t importLabels(AnimationDocument& doc, const Registry& registry, const std::filesystem::path& file) {
    Diagnostics warnings;
    ImportedData d = registry.importFile(file, &warnings);
    if (d.labels.empty()) throw Error("it has no labels (" + std::string(d.frames ? "frames" : "knots") + " only)", file.string());
    auto tracks = doc.labels();
    std::size_t added = 0;
    for (auto& t : d.labels) {
        std::stable_sort(t.labels.begin(), t.labels.end(), [](const Label& x, const Label& y) {
            return x.start < y.start || (x.start == y.start && x.end < y.end);
        });
        // Each label into the first of the file's tracks of this name where it overlaps none.
        std::vector<LabelTrack> split;
        for (auto& l : t.labels) {
            auto fits = std::find_if(split.begin(), split.end(), [&](const LabelTrack& s) { return s.labels.empty() || s.labels.back().end <= l.start; });
            if (fits == split.end()) {
                split.push_back({t.name, {}});
                fits = split.end() - 1;
            }
            fits->labels.push_back(std::move(l));
        }
        if (split.empty()) split.push_back({t.name, {}});
        for (auto& s : split) {
            s.name = uniqueTrackName(tracks, s.name);
            tracks.push_back(std::move(s));
            ++added;
        }
    }
    try {
        checkLabelTracks(tracks);
    } catch (const Error& e) {
        throw Error(e.message(), file.string());
    }
    const std::size_t n = added;
    doc.breakMerge();
    doc.replaceLabels(std::move(tracks), "Import labels from " + file.filename().string());
    return n;
}

std::string audacityLabelText(const LabelTrack& track) {
    std::string out;
    for (const auto& l : track.labels) {
        std::string text = l.text;
        std::replace(text.begin(), text.end(), '\t', ' ');
        std::replace(text.begin(), text.end(), '\n', ' ');
        out += formatNumber(l.start) + "\t" + formatNumber(l.end) + "\t" + text + "\n";
    }
    return out;
}

void exportAudacityLabels(const LabelTrack& track, const std::filesystem::path& file) { writeFileAtomically(file, audacityLabelText(track)); }

} // namespace chartoon::core
