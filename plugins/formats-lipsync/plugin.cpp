// chartoon.formats-lipsync — importers for lip-sync tools' output: mouth cues as a label
// track and a channel per mouth shape.
#include "rhubarb.hpp"

#include <chartoon/plugin.hpp>

namespace {

void registerPlugin(chartoon::Registry& r) {
    r.addImporter(chartoon::formats::rhubarbTsvImporter());
    r.addImporter(chartoon::formats::rhubarbXmlImporter());
    r.addImporter(chartoon::formats::rhubarbJsonImporter());
}

} // namespace

CHARTOON_PLUGIN("chartoon.formats-lipsync", "0.1.0", registerPlugin)
