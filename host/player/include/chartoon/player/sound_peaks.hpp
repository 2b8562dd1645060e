// A sound's outline for drawing under a score: the loudest sample of each short block, read
// with libsndfile (WAV, OGG, FLAC, …) without playing it.
#pragma once

#include <filesystem>
#include <vector>

namespace chartoon::player {

struct SoundPeaks {
    std::vector<float> peaks; // the largest |sample| of each block, over every channel, 0–1
    double blockSeconds = 0;
    double duration = 0; // seconds
};

// Throws chartoon::Error naming the file when it cannot be read (or is over four hours).
SoundPeaks readSoundPeaks(const std::filesystem::path& file, double blockSeconds = 0.005);
// Its length in seconds, from its header (the same errors).
double soundDuration(const std::filesystem::path& file);

} // namespace chartoon::player
