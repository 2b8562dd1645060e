// One face driven by one live input: frames of the input's channels, through the face's map
// (or by name), become whole pushes of the face's parameters. Runs on the input's thread.
#pragma once

#include <chartoon/mapping/mapper.hpp>
#include <chartoon/player/live_input.hpp>

#include <functional>
#include <optional>
#include <set>
#include <string>

namespace chartoon::player {

class LiveBinding final : public LiveFrameSink {
public:
    // `note` receives what binding found, once per layout.
    LiveBinding(LiveTarget target, std::function<void(const std::string&)> note);
    void setArrival(LiveClock::time_point t) { arrival_ = t; }
    void frame(const LiveFrame& f) override;

    // How many names not the face's are remembered (each named once); beyond, none is.
    static constexpr std::size_t maxUnknownNames = 1024;

private:
    void bind(const LiveFrame& f);
    // Remembers a name not the face's; false when it was known or there is no more room.
    bool rememberUnknown(const std::string& channel);

    LiveTarget target_;
    std::function<void(const std::string&)> note_;
    std::shared_ptr<LiveSource> source_;
    const std::vector<std::string>* channels_ = nullptr;
    std::uint64_t layout_ = 0;
    bool bound_ = false;
    std::optional<mapping::Mapper> mapper_;
    std::vector<long> byName_; // per channel: the profile index it sets, -1 none (no map)
    // Channels already noted as not the face's: a set with a bound, since a sender without a
    // map may send headers of endless new names (it would keep every one of them).
    std::set<std::string> unknownSaid_;
    bool unknownFull_ = false; // the bound was reached and said so
    bool noneNamedSaid_ = false; // "no channel is named as a parameter" was said
    std::vector<double> last_; // per channel: the last value said
    std::vector<char> mine_;   // per profile index: pushed by this binding
    ParameterValues scratch_;
    std::vector<std::pair<std::size_t, double>> push_;
    LiveClock::time_point arrival_{};
};

} // namespace chartoon::player
