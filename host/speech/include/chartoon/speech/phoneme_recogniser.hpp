// The phonemes of speech, with their times, recognised by PocketSphinx with Debian's US English
// model: freely (its phone loop), or aligned to a transcript's words as the dictionary says them.
#pragma once

#include <chartoon/label_track.hpp>
#include <chartoon/speech/speech_audio.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon {
class Diagnostics;
}

namespace chartoon::speech {

struct RecogniserOptions {
    std::filesystem::path model; // holding en-us/ and cmudict-en-us.dict; empty: Debian's
    // The words spoken, when known: the phonemes are then the dictionary's for these words,
    // aligned to the sound. Empty: recognised freely.
    std::string transcript;
};

// CMU phonemes (AA … ZH) and SIL for silence, in time order, covering the sound. Throws
// chartoon::Error when the model is not there. A transcript that cannot be aligned (or has
// no word the dictionary knows) is warned about and the speech recognised freely.
std::vector<Label> recognisePhonemes(const Speech& speech, const RecogniserOptions& options, Diagnostics* warnings = nullptr);

} // namespace chartoon::speech
