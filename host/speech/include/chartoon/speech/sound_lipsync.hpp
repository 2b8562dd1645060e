// Lip-sync from the sound alone: the recognised phonemes as Rhubarb's mouth shapes, with the
// mouth opened by the loudness where speech sounds but nothing was recognised (docs/lipsync.md).
#pragma once

#include <chartoon/label_track.hpp>
#include <chartoon/speech/phoneme_recogniser.hpp>

#include <filesystem>

namespace chartoon::speech {

struct SoundLipsync {
    LabelTrack phonemes; // "phonemes": what was recognised (CMU), SIL left out
    LabelTrack mouth;    // "mouth": A–H and X over the whole sound
    double loudnessShare = 0; // of the sound's time, what the loudness decided
};

// Silence louder than this (RMS, 0 … 1) is taken for speech the recogniser missed.
constexpr double speechLoudness = 0.02;
// There, the mouth opens by the loudness relative to the sound's loud parts (its 95th
// percentile): rest up to restLoudness, B up to loudnessB, C up to loudnessC, D beyond.
// docs/lipsync.md gives these figures; a test keeps it to them.
constexpr double restLoudness = 0.15, loudnessB = 0.35, loudnessC = 0.7;
// A silence within speech shorter than this (seconds) takes the shape of the phoneme after it.
constexpr double shortPause = 0.15;

SoundLipsync lipsyncFromSound(const std::filesystem::path& sound, const RecogniserOptions& options, Diagnostics* warnings = nullptr);

// The mouth shapes of recognised phonemes, with loudness for what sounds within silence: the
// part that is testable without a recogniser.
SoundLipsync shapesOf(const std::vector<Label>& phonemes, const std::vector<double>& loudness, double windowSeconds, double duration);

} // namespace chartoon::speech
