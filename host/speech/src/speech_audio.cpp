#include <chartoon/speech/speech_audio.hpp>

#include <chartoon/error.hpp>

#include <samplerate.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>

namespace chartoon::speech {

Speech readSpeech(const std::filesystem::path& file) {
    SF_INFO info{};
    SNDFILE* sf = sf_open(file.c_str(), SFM_READ, &info);
    if (!sf) throw Error(std::string("cannot read the sound: ") + sf_strerror(nullptr), file.string());
    if (info.samplerate <= 0 || info.channels <= 0 || info.frames <= 0 || info.frames > static_cast<sf_count_t>(info.samplerate) * 3600) {
        sf_close(sf);
        throw Error("the sound is empty, or longer than an hour", file.string());
    }
    // Mixed down as it is read, a second at a time: a long stereo take is not held twice.
    std::vector<float> mono;
    mono.reserve(static_cast<std::size_t>(info.frames));
    std::vector<float> block(static_cast<std::size_t>(info.samplerate) * static_cast<std::size_t>(info.channels));
    for (;;) {
        const sf_count_t got = sf_readf_float(sf, block.data(), info.samplerate);
        if (got <= 0) break;
        for (sf_count_t i = 0; i < got; ++i) {
            float sum = 0;
            for (int c = 0; c < info.channels; ++c) sum += block[static_cast<std::size_t>(i * info.channels + c)];
            mono.push_back(sum / static_cast<float>(info.channels));
        }
    }
    sf_close(sf);
    if (mono.empty()) throw Error("the sound has no samples that can be read", file.string());
    std::vector<float> at16 = mono;
    if (info.samplerate != speechRate) {
        const double ratio = static_cast<double>(speechRate) / info.samplerate;
        at16.assign(static_cast<std::size_t>(std::ceil(static_cast<double>(mono.size()) * ratio)) + 16, 0.0f);
        SRC_DATA d{};
        d.data_in = mono.data();
        d.input_frames = static_cast<long>(mono.size());
        d.data_out = at16.data();
        d.output_frames = static_cast<long>(at16.size());
        d.src_ratio = ratio;
        if (const int e = src_simple(&d, SRC_SINC_MEDIUM_QUALITY, 1)) throw Error(std::string("cannot resample the sound: ") + src_strerror(e), file.string());
        at16.resize(static_cast<std::size_t>(d.output_frames_gen));
    }
    Speech out;
    out.samples.reserve(at16.size());
    for (float v : at16) out.samples.push_back(static_cast<std::int16_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f)));
    return out;
}

std::vector<double> loudness(const Speech& s, double seconds) {
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(seconds * speechRate)));
    std::vector<double> out;
    for (std::size_t i = 0; i < s.samples.size(); i += n) {
        double sum = 0;
        const std::size_t end = std::min(s.samples.size(), i + n);
        for (std::size_t k = i; k < end; ++k) sum += (s.samples[k] / 32768.0) * (s.samples[k] / 32768.0);
        out.push_back(std::sqrt(sum / static_cast<double>(end - i)));
    }
    return out;
}

} // namespace chartoon::speech
