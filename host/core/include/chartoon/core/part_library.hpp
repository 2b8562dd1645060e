// The library of parts: the bundled repertoire features, folders named by
// CHARTOON_LIBRARY_PATH, and the user's own folder.
#pragma once

#include <chartoon/part.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon {
class Registry;
}

namespace chartoon::core {

struct LibraryEntry {
    std::string name;
    std::string description;
    std::filesystem::path file;
    bool user = false; // in the user's folder (can be overwritten)
};

struct LibraryProblem {
    std::filesystem::path file;
    std::string message;
};

class PartLibrary {
public:
    PartLibrary(std::vector<std::filesystem::path> folders, std::filesystem::path userFolder);
    // The bundled features, CHARTOON_LIBRARY_PATH, and $XDG_DATA_HOME/chartoon/features
    // (or ~/.local/share/chartoon/features; CHARTOON_USER_LIBRARY overrides it).
    static PartLibrary standard();
    static std::filesystem::path bundledRepertoire();

    // Reads every .ctpart; broken ones are reported in problems(), not listed.
    void scan(const Registry& registry);
    const std::vector<LibraryEntry>& entries() const { return entries_; }
    const std::vector<LibraryProblem>& problems() const { return problems_; }
    const LibraryEntry* find(const std::string& name) const;
    const std::filesystem::path& userFolder() const { return user_; }
    // Writes into the user folder as NAME.ctpart (atomic) and returns the file.
    std::filesystem::path saveToUser(const Part& part) const;

private:
    std::vector<std::filesystem::path> folders_;
    std::filesystem::path user_;
    std::vector<LibraryEntry> entries_;
    std::vector<LibraryProblem> problems_;
};

} // namespace chartoon::core
