// OpenFace's FeatureExtraction CSV (2.x, and the older layout without face_id): one row per
// frame and face, frames numbered from 1, a timestamp, a confidence and a success flag, then
// gaze, head pose, facial landmarks and action units.
#pragma once

#include <chartoon/importer.hpp>

namespace chartoon::formats {

ImporterType openFaceCsvImporter();

} // namespace chartoon::formats
