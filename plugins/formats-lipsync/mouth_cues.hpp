// Mouth cues — a mouth shape over a time span, as lip-sync tools write them — and what they
// become: a label track "mouth" and a channel per shape (docs/architecture.md, "Formats").
#pragma once

#include <chartoon/importer.hpp>

#include <string>
#include <vector>

namespace chartoon::formats {

struct MouthCue {
    double start = 0, end = 0;
    std::string shape;
    int line = 0; // for messages
};

// Rhubarb's shapes: A–F, and G, H and X (rest) of its extended set.
bool rhubarbShape(const std::string& s);

// Checks the cues (finite times, start ≤ end, in time order, known shapes; an end past the
// next start is the next start), merges a shape repeated where it already is, and makes the
// data: the label track "mouth", and channels
// viseme.A … viseme.X, each 1 while its shape is shown and 0 otherwise (steps).
ImportedData mouthCuesToData(std::vector<MouthCue> cues, const std::string& file);

} // namespace chartoon::formats
