// Speech as the recogniser hears it: one channel of 16-bit samples at 16 kHz, from any sound
// libsndfile reads (WAV, OGG, FLAC), mixed down and resampled.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace chartoon::speech {

constexpr int speechRate = 16000;

struct Speech {
    std::vector<std::int16_t> samples; // mono, speechRate
    double duration() const { return static_cast<double>(samples.size()) / speechRate; }
};

// Throws chartoon::Error at the file when it is no sound, is empty or is longer than an hour.
Speech readSpeech(const std::filesystem::path& file);

// Root mean square loudness, 0 … 1, of each window of `seconds`.
std::vector<double> loudness(const Speech& s, double seconds);

} // namespace chartoon::speech
