// Live Link Face (the iPhone app) CSV takes: a Timecode column (hh:mm:ss:ff.sss at the
// take's rate), a blendshape count column, then the 52 ARKit blendshapes and the head and
// eye rotations, one row per frame.
#pragma once

#include <chartoon/importer.hpp>

namespace chartoon::formats {

ImporterType liveLinkCsvImporter();

// hh:mm:ss:ff(.sss) — or ; before the frames, as drop-frame timecodes write it — into
// seconds (without the frames) and frames; false when it is not one.
bool parseTimecode(std::string_view text, double& seconds, double& frames);

} // namespace chartoon::formats
