// Which of Rhubarb's nine mouth shapes a phoneme shows, so that every lip-sync file gives the
// same viseme channels and one map per face serves them all (docs/mapping.md); the speech
// recogniser's phonemes become shapes the same way (docs/lipsync.md).
#pragma once

#include <chartoon/export.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chartoon {

// The sets lip-sync files write. Their names overlap (B is a Rhubarb shape and a CMU
// consonant; E is a Rhubarb shape and a Preston Blair vowel), so a file's set is told from
// all of its phonemes together.
enum class PhonemeSet {
    Rhubarb,      // A–H, X
    PrestonBlair, // AI E O U etc L WQ MBP FV rest: Papagayo's default
    Cmu,          // ARPAbet (AA, AE, … ZH), stress digits allowed (AA1)
};

// The set a file's phonemes are from: CMU when one of them is only CMU's, Preston Blair when one
// is only Blair's, else Rhubarb's. Case is ignored.
CHARTOON_API PhonemeSet guessPhonemeSet(const std::vector<std::string>& phonemes);
// The shape (A–H, X) a phoneme of the set shows; nullopt when the set has no such phoneme.
// "rest", "sil" and "sp" are X in every set.
CHARTOON_API std::optional<std::string> shapeOfPhoneme(std::string_view phoneme, PhonemeSet set);

} // namespace chartoon
