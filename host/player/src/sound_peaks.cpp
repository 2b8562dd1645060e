#include <chartoon/player/sound_peaks.hpp>

#include <chartoon/error.hpp>

#include <sndfile.h>

#include <algorithm>
#include <cmath>

namespace chartoon::player {

SoundPeaks readSoundPeaks(const std::filesystem::path& file, double blockSeconds) {
    SF_INFO info{};
    SNDFILE* sf = sf_open(file.c_str(), SFM_READ, &info);
    if (!sf) throw Error(std::string("cannot read the sound: ") + sf_strerror(nullptr), file.string());
    SoundPeaks out;
    if (info.samplerate <= 0 || info.channels <= 0 || info.frames < 0 || info.frames > static_cast<sf_count_t>(info.samplerate) * 3600 * 4) {
        sf_close(sf);
        throw Error("the sound is empty, or longer than four hours", file.string());
    }
    out.duration = static_cast<double>(info.frames) / info.samplerate;
    const auto perBlock = std::max<sf_count_t>(1, static_cast<sf_count_t>(std::lround(blockSeconds * info.samplerate)));
    out.blockSeconds = static_cast<double>(perBlock) / info.samplerate;
    std::vector<float> buffer(static_cast<std::size_t>(perBlock * info.channels));
    for (;;) {
        const sf_count_t got = sf_readf_float(sf, buffer.data(), perBlock);
        if (got <= 0) break;
        float peak = 0;
        for (sf_count_t i = 0; i < got * info.channels; ++i) peak = std::max(peak, std::fabs(buffer[static_cast<std::size_t>(i)]));
        out.peaks.push_back(std::min(peak, 1.0f));
    }
    sf_close(sf);
    return out;
}

double soundDuration(const std::filesystem::path& file) {
    SF_INFO info{};
    SNDFILE* sf = sf_open(file.c_str(), SFM_READ, &info);
    if (!sf) throw Error(std::string("cannot read the sound: ") + sf_strerror(nullptr), file.string());
    sf_close(sf);
    if (info.samplerate <= 0 || info.frames < 0) throw Error("the sound says no rate or length", file.string());
    return static_cast<double>(info.frames) / info.samplerate;
}

} // namespace chartoon::player
