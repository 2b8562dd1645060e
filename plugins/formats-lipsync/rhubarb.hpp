// Rhubarb Lip Sync's output formats: TSV (start and shape per line; each cue ends where the
// next starts), XML (<rhubarbResult><mouthCues><mouthCue start end>) and JSON ("mouthCues").
#pragma once

#include <chartoon/importer.hpp>

namespace chartoon::formats {

ImporterType rhubarbTsvImporter();
ImporterType rhubarbXmlImporter();
ImporterType rhubarbJsonImporter();

} // namespace chartoon::formats
