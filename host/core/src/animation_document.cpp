#include <chartoon/core/animation_document.hpp>
#include <chartoon/error.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <unordered_map>

namespace chartoon::core {

namespace {

std::vector<std::string> orderOf(const Animation& a) {
    std::vector<std::string> o;
    o.reserve(a.channels.size());
    for (const auto& c : a.channels) o.push_back(c.parameter);
    return o;
}

} // namespace

AnimationDocument::AnimationDocument(AnimationFile content, std::filesystem::path file)
    : content_(std::move(content)), file_(std::move(file)) {}

AnimationDocument::AnimationDocument(Animation a, std::filesystem::path file)
    : AnimationDocument(AnimationFile{std::move(a), {}, {}}, std::move(file)) {}

AnimationDocument AnimationDocument::open(const std::filesystem::path& file) { return AnimationDocument(loadAnimationFile(file), file); }

void AnimationDocument::apply(const OperatorType& op, const OperatorCall& call) {
    Animation next = content_.animation;
    runOperator(op, next, call);
    std::string what = op.displayName;
    if (op.usesSlice)
        what += " " + formatNumber(call.t0) + "–" + (std::isfinite(call.t1) ? formatNumber(call.t1) : std::string("end")) + " s";
    breakMerge();
    replace(std::move(next), what);
}

void AnimationDocument::replace(Animation a, std::string description, std::string mergeKey) {
    Step s;
    s.description = std::move(description);
    s.mergeKey = std::move(mergeKey);
    std::unordered_map<std::string, const Channel*> old;
    for (const auto& c : content_.animation.channels) old.emplace(c.parameter, &c);
    for (const auto& c : a.channels) {
        auto it = old.find(c.parameter);
        if (it == old.end()) {
            s.before.channels.emplace(c.parameter, std::nullopt);
            s.after.channels.emplace(c.parameter, c);
        } else {
            if (!(*it->second == c)) {
                s.before.channels.emplace(c.parameter, *it->second);
                s.after.channels.emplace(c.parameter, c);
            }
            old.erase(it);
        }
    }
    for (const auto& [parameter, c] : old) {
        s.before.channels.emplace(parameter, *c);
        s.after.channels.emplace(parameter, std::nullopt);
    }
    auto before = orderOf(content_.animation), after = orderOf(a);
    if (before != after) {
        s.before.order = std::move(before);
        s.after.order = std::move(after);
    }
    if (a.name != content_.animation.name) {
        s.before.name = content_.animation.name;
        s.after.name = a.name;
    }
    if (s.before.channels.empty() && s.before.order.empty() && !s.before.name) return;
    content_.animation = std::move(a);
    push(std::move(s));
}

void AnimationDocument::replaceChannels(std::vector<Channel> channels, std::string description, std::string mergeKey) {
    Step s;
    s.description = std::move(description);
    s.mergeKey = std::move(mergeKey);
    Animation& a = content_.animation;
    const auto orderBefore = orderOf(a);
    bool added = false;
    for (auto& c : channels) {
        Channel* at = a.find(c.parameter);
        if (at && *at == c) continue;
        s.before.channels.insert_or_assign(c.parameter, at ? std::optional<Channel>(*at) : std::nullopt);
        s.after.channels.insert_or_assign(c.parameter, c);
        if (at) *at = std::move(c);
        else {
            a.channels.push_back(std::move(c));
            added = true;
        }
    }
    if (s.before.channels.empty()) return;
    if (added) {
        s.before.order = orderBefore;
        s.after.order = orderOf(a);
    }
    push(std::move(s));
}

void AnimationDocument::replaceLabels(std::vector<LabelTrack> labels, std::string description, std::string mergeKey) {
    checkLabelTracks(labels);
    if (labels == content_.labels) return;
    Step s;
    s.description = std::move(description);
    s.mergeKey = std::move(mergeKey);
    s.before.labels = content_.labels;
    s.after.labels = labels;
    content_.labels = std::move(labels);
    push(std::move(s));
}

void AnimationDocument::setAudio(std::filesystem::path audio) {
    if (audio == content_.audio) return;
    Step s;
    s.description = audio.empty() ? "Remove the sound" : "Sound " + audio.filename().string();
    s.before.audio = content_.audio;
    s.after.audio = audio;
    content_.audio = std::move(audio);
    breakMerge();
    push(std::move(s));
}

void AnimationDocument::push(Step s) {
    redo_.clear();
    if (mergeOpen_ && !s.mergeKey.empty() && !undo_.empty() && undo_.back().mergeKey == s.mergeKey) {
        Step& last = undo_.back();
        // What the gesture started from stays; what it ends at is the newest.
        for (auto& [p, c] : s.before.channels) last.before.channels.try_emplace(p, std::move(c));
        for (auto& [p, c] : s.after.channels) last.after.channels.insert_or_assign(p, std::move(c));
        if (last.before.order.empty() && !s.before.order.empty()) last.before.order = std::move(s.before.order);
        if (!s.after.order.empty()) last.after.order = std::move(s.after.order);
        if (!last.before.name && s.before.name) last.before.name = std::move(s.before.name);
        if (s.after.name) last.after.name = std::move(s.after.name);
        if (!last.before.labels && s.before.labels) last.before.labels = std::move(s.before.labels);
        if (s.after.labels) last.after.labels = std::move(s.after.labels);
        if (!last.before.audio && s.before.audio) last.before.audio = std::move(s.before.audio);
        if (s.after.audio) last.after.audio = std::move(s.after.audio);
        last.description = std::move(s.description);
        last.serial = serial_ = nextSerial_++;
        return;
    }
    s.serial = serial_ = nextSerial_++;
    mergeOpen_ = !s.mergeKey.empty();
    undo_.push_back(std::move(s));
}

void AnimationDocument::restore(const Side& side) {
    Animation& a = content_.animation;
    for (const auto& [parameter, c] : side.channels) {
        Channel* at = a.find(parameter);
        if (c && at) *at = *c;
        else if (c) a.channels.push_back(*c);
        else if (at) a.channels.erase(a.channels.begin() + (at - a.channels.data()));
    }
    if (!side.order.empty()) {
        std::unordered_map<std::string, std::size_t> rank;
        for (std::size_t i = 0; i < side.order.size(); ++i) rank.emplace(side.order[i], i);
        std::stable_sort(a.channels.begin(), a.channels.end(), [&](const Channel& x, const Channel& y) {
            auto rx = rank.find(x.parameter), ry = rank.find(y.parameter);
            return (rx == rank.end() ? rank.size() : rx->second) < (ry == rank.end() ? rank.size() : ry->second);
        });
    }
    if (side.name) a.name = *side.name;
    if (side.labels) content_.labels = *side.labels;
    if (side.audio) content_.audio = *side.audio;
}

bool AnimationDocument::undo() {
    if (undo_.empty()) return false;
    restore(undo_.back().before);
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    serial_ = undo_.empty() ? 0 : undo_.back().serial;
    mergeOpen_ = false;
    return true;
}

bool AnimationDocument::withdraw() {
    if (!undo()) return false;
    redo_.pop_back();
    return true;
}

bool AnimationDocument::redo() {
    if (redo_.empty()) return false;
    restore(redo_.back().after);
    serial_ = redo_.back().serial;
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    mergeOpen_ = false;
    return true;
}

void AnimationDocument::save() {
    if (file_.empty()) throw Error("the animation has no file yet; save it under a name first");
    saveAnimationFile(content_, file_);
    savedSerial_ = serial_;
}

void AnimationDocument::saveAs(const std::filesystem::path& file) {
    saveAnimationFile(content_, file);
    file_ = file;
    savedSerial_ = serial_;
}

} // namespace chartoon::core
