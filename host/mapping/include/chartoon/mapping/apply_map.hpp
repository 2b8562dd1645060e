// A whole source mapped onto a face, optionally with a hand-made animation played over it
// (the paper's captured motion extended with hand-made channels; docs/mapping.md).
#pragma once

#include <chartoon/importer.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/parameter.hpp>

namespace chartoon::mapping {

// The face's parameters over time, as the source gives them: frames at the source's rate
// for a source of frames (a hand-made animation longer than the capture adds frames, the
// capture holding its last one), knots for a source of knots (a knot wherever a source or
// hand-made channel has one, steps kept, so a linear map loses nothing). Only parameters the
// map or the animation drive get a channel. Label tracks are passed on. Rests are calibrated
// on the source's first frames. Problems that leave entries out go to `warnings`.
//
// Action units: a source's AUnn_r channels are brought to the scale the map expects
// (`au-scale`, OpenFace's 5 when it does not say). `sourceAuScale` is the source's own (the
// command line's --au-scale); 0 tells it from the take: one whose intensities never exceed 1
// is taken for 0–1, and that is said.
ImportedData applyMap(const MapFile& map, const ImportedData& source, const Profile& profile,
                      const Animation* handMade = nullptr, Diagnostics* warnings = nullptr, double sourceAuScale = 0);

// Whether a channel is an action unit's intensity, as OpenFace names them (AU12_r).
bool actionUnitIntensity(const std::string& channel);

} // namespace chartoon::mapping
