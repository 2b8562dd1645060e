// What render and map share: a source read by its importer and mapped onto a face through a
// .ctmap, optionally with a hand-made animation over it (docs/mapping.md).
#pragma once

#include <chartoon/importer.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/parameter.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace chartoon::cli {

struct MapRequest {
    std::string source, map, with; // `with`: a hand-made animation (any importable file), or ""
    std::string face;              // the face file mapped onto, for saying when the map was made for another
    double auScale = 0;            // --au-scale: the source's largest action-unit intensity (0: told from the take)
};

// Adds --au-scale to a command that maps sources.
void addAuScaleOption(CLI::App& cmd, double& auScale);

// Reads the map (its warnings and the importers' go to stderr) and maps the source onto the
// profile; `map` receives the map as read.
ImportedData readMapped(const MapRequest& request, const Profile& profile, mapping::MapFile* map = nullptr);

// Warnings as "chartoon: warning: …" lines on stderr.
void printWarnings(const Diagnostics& warnings);

} // namespace chartoon::cli
