#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>

#include <fstream>
#include <sstream>

namespace chartoon {

std::string formatBytes(std::uintmax_t bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    while (bytes >= 1024 && bytes % 1024 == 0 && u < 4) {
        bytes /= 1024;
        ++u;
    }
    return std::to_string(bytes) + " " + units[u];
}

void checkInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, std::string_view what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (ec || !fs::exists(st)) throw Error("no such file", file.string());
    if (fs::is_directory(st)) throw Error("is a folder, not a " + std::string(what) + " file", file.string());
    if (!fs::is_regular_file(st))
        throw Error("is not a regular file (a device, FIFO or socket cannot be read as a " + std::string(what) + ")",
                    file.string());
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) throw Error("cannot read the file's size: " + ec.message(), file.string());
    if (size > maxBytes)
        throw Error("the file is too large for a " + std::string(what) + " (" + formatBytes(size) + "; at most " +
                        formatBytes(maxBytes) + ")",
                    file.string());
}

std::string readInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, std::string_view what) {
    checkInputFile(file, maxBytes, what);
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error("cannot open the file", file.string());
    std::string bytes;
    // The size was checked, but the file may grow while it is read: never take more.
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        bytes.append(buf, static_cast<std::size_t>(in.gcount()));
        if (bytes.size() > maxBytes) throw Error("the file grew beyond " + formatBytes(maxBytes) + " while it was read", file.string());
    }
    return bytes;
}

} // namespace chartoon
