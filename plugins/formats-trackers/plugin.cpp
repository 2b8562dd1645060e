// chartoon.formats-trackers — importers for face trackers' exports.
#include "live_link_csv.hpp"
#include "openface_csv.hpp"

#include <chartoon/plugin.hpp>

namespace {

void registerPlugin(chartoon::Registry& r) {
    r.addImporter(chartoon::formats::liveLinkCsvImporter());
    r.addImporter(chartoon::formats::openFaceCsvImporter());
}

} // namespace

CHARTOON_PLUGIN("chartoon.formats-trackers", "0.1.0", registerPlugin)
