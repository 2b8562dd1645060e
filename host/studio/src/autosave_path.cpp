#include "autosave_path.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace chartoon::studio {

std::filesystem::path autosavePath(const std::filesystem::path& file, const std::string& extension, int untitled) {
    std::filesystem::path dir;
    if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) dir = std::filesystem::path(x) / "chartoon/autosave";
    else if (const char* h = std::getenv("HOME")) dir = std::filesystem::path(h) / ".local/share/chartoon/autosave";
    if (file.empty())
        return dir / ("untitled-" + std::to_string(::getpid()) + (untitled ? "-" + std::to_string(untitled) : std::string()) + ".autosave" + extension);
    std::uint64_t h = 1469598103934665603ull; // FNV-1a of the absolute path
    for (unsigned char c : std::filesystem::absolute(file).lexically_normal().string()) h = (h ^ c) * 1099511628211ull;
    char tag[17];
    std::snprintf(tag, sizeof tag, "%016llx", static_cast<unsigned long long>(h));
    return dir / (file.stem().string() + "-" + std::string(tag, 8) + ".autosave" + extension);
}

} // namespace chartoon::studio
