// Where the studio keeps autosaved copies of open documents: one file per document, named
// after the file and the folder it is in, so that two faces (or animations) of one name in two
// folders keep two autosaves; an untitled document's is this process's own.
#pragma once

#include <filesystem>
#include <string>

namespace chartoon::studio {

// `extension` is the document's (".ctface", ".ctanim"); `untitled` tells apart several
// untitled documents of one process.
std::filesystem::path autosavePath(const std::filesystem::path& file, const std::string& extension, int untitled = 0);

} // namespace chartoon::studio
