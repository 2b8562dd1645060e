#include "live_binding.hpp"

#include <chartoon/error.hpp>

#include <cmath>

namespace chartoon::player {

LiveBinding::LiveBinding(LiveTarget target, std::function<void(const std::string&)> note)
    : target_(std::move(target)), note_(std::move(note)), scratch_(*target_.profile) {
    source_ = target_.mixer->addSource(target_.name);
    source_->setSilence(target_.hold, target_.fade);
}

void LiveBinding::bind(const LiveFrame& f) {
    channels_ = f.channels;
    layout_ = f.layout;
    bound_ = true;
    const auto& channels = *f.channels;
    const Profile& profile = *target_.profile;
    last_.assign(channels.size(), 0.0);
    mine_.assign(profile.size(), 0);
    byName_.clear();
    mapper_.reset();
    std::vector<std::size_t> wanted;
    if (target_.map) {
        Diagnostics d;
        try {
            mapper_.emplace(*target_.map, channels, profile, &d);
            wanted = mapper_->parameters();
        } catch (const Error& e) {
            note_(target_.name + ": " + e.what());
        }
        for (const auto& w : d.warnings()) note_(target_.name + ": " + w.what());
    } else {
        byName_.assign(channels.size(), -1);
        for (std::size_t c = 0; c < channels.size(); ++c)
            if (auto i = profile.indexOf(channels[c])) {
                byName_[c] = static_cast<long>(*i);
                wanted.push_back(*i);
            }
        if (wanted.empty() && !channels.empty()) {
            // Said for the first such layout: a sender of endless new names would say it anew
            // for each, and crowd out what the notes are for.
            if (!noneNamedSaid_) {
                std::string some;
                for (std::size_t c = 0; c < channels.size() && c < 5; ++c) some += (c ? ", '" : "'") + channels[c] + "'";
                if (channels.size() > 5) some += " …";
                note_(target_.name + ": no channel is named as a parameter of the face (" + some + "; give the source a map)");
                noneNamedSaid_ = true;
            }
            for (const auto& c : channels) rememberUnknown(c);
        } else {
            // A misspelt id would otherwise do nothing, silently: each is named once.
            std::string unknown;
            int count = 0;
            for (std::size_t c = 0; c < channels.size(); ++c) {
                if (byName_[c] >= 0 || unknownSaid_.count(channels[c]) || !rememberUnknown(channels[c])) continue;
                if (++count <= 5) unknown += (count > 1 ? ", '" : "'") + channels[c] + "'";
            }
            if (count > 5) unknown += " and " + std::to_string(count - 5) + " more";
            if (count > 0) note_(target_.name + ": ignored, not parameters of the face: " + unknown);
        }
    }
    for (auto i : source_->claimIndices(wanted)) note_(target_.name + ": parameter '" + profile[i].id + "' is driven by another source");
    for (auto i : source_->owned()) mine_[i] = 1;
    push_.reserve(profile.size());
}

bool LiveBinding::rememberUnknown(const std::string& channel) {
    if (unknownSaid_.size() < maxUnknownNames) return unknownSaid_.insert(channel).second;
    if (!unknownFull_)
        note_(target_.name + ": more than " + std::to_string(maxUnknownNames) +
              " channel names that are not the face's parameters were sent; further ones are not named");
    unknownFull_ = true;
    return false;
}

void LiveBinding::frame(const LiveFrame& f) {
    if (!target_.subject.empty() && f.subject != target_.subject) return;
    if (!f.channels) return;
    if (!bound_ || f.channels != channels_ || f.layout != layout_ || f.channels->size() != last_.size()) bind(f);
    const std::size_t n = std::min(f.values.size(), last_.size());
    for (std::size_t c = 0; c < n; ++c)
        if (!std::isnan(f.values[c])) last_[c] = f.values[c];
    push_.clear();
    const Profile& profile = *target_.profile;
    if (mapper_) {
        auto in = mapper_->inputs();
        for (std::size_t c = 0; c < in.size() && c < last_.size(); ++c) in[c] = last_[c];
        mapper_->observe();
        mapper_->map(scratch_);
        for (auto p : mapper_->parameters())
            if (mine_[p]) push_.emplace_back(p, scratch_.at(p));
    } else if (!target_.map) {
        // (With a map that could not be bound to this layout, nothing is pushed: the note says why.)
        for (std::size_t c = 0; c < n && c < byName_.size(); ++c) {
            const long p = byName_[c];
            if (p < 0 || std::isnan(f.values[c]) || !mine_[static_cast<std::size_t>(p)]) continue;
            push_.emplace_back(static_cast<std::size_t>(p), profile[static_cast<std::size_t>(p)].clamp(f.values[c]));
        }
    }
    if (!push_.empty()) source_->push(push_, arrival_);
}

} // namespace chartoon::player
