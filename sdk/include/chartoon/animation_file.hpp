// An animation as its .ctanim file holds it: the channels, and what the Animation Editor keeps
// with them — the label tracks drawn under the score and the sound it was made to
// (docs/file-formats.md, ".ctanim"). Animation itself stays the channels alone, so the
// operators and importers plugins build keep their layout.
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/export.hpp>
#include <chartoon/label_track.hpp>
#include <chartoon/xml.hpp>

#include <filesystem>
#include <vector>

namespace chartoon {

struct CHARTOON_API AnimationFile {
    Animation animation;
    std::vector<LabelTrack> labels;
    // The sound, absolute once read (the file holds it relative to itself); empty: none.
    std::filesystem::path audio;
    friend bool operator==(const AnimationFile&, const AnimationFile&) = default;
};

// Format 2 adds <audio> and <labels>; a file without them is written as format 1, which every
// CharToon reads.
constexpr int animationFileFormatVersion = 2;

CHARTOON_API AnimationFile readAnimationFile(const XmlDocument& doc);
// Unknown attributes and elements are reported to `warnings` when given.
CHARTOON_API AnimationFile loadAnimationFile(const std::filesystem::path& file, Diagnostics* warnings = nullptr);
// The sound is written relative to `file`'s folder when it shares a root with it.
CHARTOON_API XmlElement animationFileToXml(const AnimationFile& a, const std::filesystem::path& file);
CHARTOON_API void saveAnimationFile(const AnimationFile& a, const std::filesystem::path& file);

// Label tracks are checked as a file's are: names non-empty and distinct, each label's start
// at 0 or later and not after its end, labels in time order. Throws chartoon::Error (`file`
// names the source in the message).
CHARTOON_API void checkLabelTracks(const std::vector<LabelTrack>& tracks, const std::string& file = {});

} // namespace chartoon
