#include <chartoon/error.hpp>
#include <chartoon/player/live_mixer.hpp>

#include <algorithm>

namespace chartoon::player {

LiveSource::LiveSource(LiveMixer& mixer, std::string name, std::vector<std::string> parameters, std::vector<std::size_t> indices)
    : mixer_(mixer), name_(std::move(name)), parameters_(std::move(parameters)), indices_(std::move(indices)) {}

void LiveSource::push(const std::vector<std::pair<std::string, double>>& values) {
    std::vector<std::pair<std::size_t, double>> resolved;
    resolved.reserve(values.size());
    for (const auto& [id, v] : values) {
        auto it = std::find(parameters_.begin(), parameters_.end(), id);
        if (it == parameters_.end()) throw Error("live source '" + name_ + "' does not own parameter '" + id + "'");
        resolved.emplace_back(indices_[static_cast<std::size_t>(it - parameters_.begin())], v);
    }
    std::lock_guard lock(mixer_.m_);
    for (const auto& [i, v] : resolved) mixer_.values_[i] = v;
    ++mixer_.version_;
}

LiveMixer::LiveMixer(const Profile& profile) : profile_(profile), values_(profile.size()), owner_(profile.size(), -1) {
    for (std::size_t i = 0; i < profile.size(); ++i) values_[i] = profile[i].neutral;
}

std::shared_ptr<LiveSource> LiveMixer::addSource(std::string name, std::vector<std::string> parameters) {
    std::lock_guard lock(m_);
    std::vector<std::size_t> indices;
    for (const auto& p : parameters) {
        auto i = profile_.indexOf(p);
        if (!i) throw Error("live source '" + name + "': the face has no parameter '" + p + "'");
        if (owner_[*i] >= 0) throw Error("live source '" + name + "': parameter '" + p + "' belongs to another source");
        indices.push_back(*i);
    }
    for (auto i : indices) owner_[i] = sources_;
    ++sources_;
    return std::shared_ptr<LiveSource>(new LiveSource(*this, std::move(name), std::move(parameters), std::move(indices)));
}

ParameterValues LiveMixer::snapshot() const {
    ParameterValues v(profile_);
    std::lock_guard lock(m_);
    for (std::size_t i = 0; i < values_.size(); ++i) v.setAt(i, values_[i]);
    return v;
}

std::uint64_t LiveMixer::version() const {
    std::lock_guard lock(m_);
    return version_;
}

} // namespace chartoon::player
