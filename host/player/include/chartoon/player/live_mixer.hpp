// Live sources (trackers, network feeds, sliders) driving one face at once: each source owns
// a set of parameters and pushes values from its own thread; the latest value wins; a frame
// takes a snapshot in which every source's push is whole (frames never tear).
#pragma once

#include <chartoon/parameter.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace chartoon::player {

class LiveMixer;

class LiveSource {
public:
    const std::string& name() const { return name_; }
    const std::vector<std::string>& parameters() const { return parameters_; }
    // Sets some of the source's parameters at once (ids it does not own throw
    // chartoon::Error and change nothing).
    void push(const std::vector<std::pair<std::string, double>>& values);

private:
    friend class LiveMixer;
    LiveSource(LiveMixer& mixer, std::string name, std::vector<std::string> parameters, std::vector<std::size_t> indices);
    LiveMixer& mixer_;
    std::string name_;
    std::vector<std::string> parameters_;
    std::vector<std::size_t> indices_;
};

class LiveMixer {
public:
    explicit LiveMixer(const Profile& profile);
    // A source owning the parameters; throws chartoon::Error for an unknown parameter or one
    // another source owns.
    std::shared_ptr<LiveSource> addSource(std::string name, std::vector<std::string> parameters);
    // All current values, consistent with whole pushes.
    ParameterValues snapshot() const;
    // Increases with every push (a player can skip unchanged frames).
    std::uint64_t version() const;

private:
    friend class LiveSource;
    const Profile& profile_;
    mutable std::mutex m_;
    std::vector<double> values_;
    std::vector<int> owner_; // source number per parameter, -1 none
    int sources_ = 0;
    std::uint64_t version_ = 0;
};

} // namespace chartoon::player
