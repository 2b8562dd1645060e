#include "mapped_source.hpp"
#include "cli_support.hpp"

#include <chartoon/mapping/apply_map.hpp>

#include <iostream>

namespace chartoon::cli {

void addAuScaleOption(CLI::App& cmd, double& auScale) {
    cmd.add_option("--au-scale", auScale,
                   "The source's largest action-unit intensity (AUnn_r): 5 for OpenFace's own, 1 for a pipeline that scales them to 0–1; "
                   "they are brought to the map's (its au-scale, else 5). Default: told from the take")
        ->check(CLI::PositiveNumber)
        ->type_name("MAX");
}

void printWarnings(const Diagnostics& warnings) {
    for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
}

ImportedData readMapped(const MapRequest& request, const Profile& profile, mapping::MapFile* mapOut) {
    Diagnostics warnings;
    const mapping::MapFile map = mapping::loadMap(request.map, &warnings);
    ImportedData source = registry().importFile(request.source, &warnings);
    std::optional<Animation> handMade;
    if (!request.with.empty()) handMade = registry().importFile(request.with, &warnings).toAnimation();
    // A map for another face leaves what that face has and this one lacks; say why once.
    if (!request.face.empty() && !map.face.empty()) {
        std::error_code ec;
        const auto made = std::filesystem::weakly_canonical(map.facePath(), ec), given = std::filesystem::weakly_canonical(request.face, ec);
        std::size_t missing = 0;
        for (const auto& e : map.entries) missing += profile.find(e.parameter) ? 0 : 1;
        if (made != given && missing > 0)
            warnings.warn(Error("this map was made for " + map.facePath().lexically_normal().string() + ", not " + request.face + ": " +
                                    std::to_string(missing) + " of its " + std::to_string(map.entries.size()) +
                                    " entries name parameters this face lacks (repertoire/maps/ has a map per face)",
                                map.file));
    }
    ImportedData mapped = mapping::applyMap(map, source, profile, handMade ? &*handMade : nullptr, &warnings, request.auScale);
    printWarnings(warnings);
    if (mapOut) *mapOut = map;
    return mapped;
}

} // namespace chartoon::cli
