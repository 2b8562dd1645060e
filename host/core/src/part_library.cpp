#include <chartoon/core/part_library.hpp>
#include <chartoon/error.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/registry.hpp>

#include <algorithm>
#include <cstdlib>

namespace chartoon::core {
namespace fs = std::filesystem;

PartLibrary::PartLibrary(std::vector<fs::path> folders, fs::path userFolder)
    : folders_(std::move(folders)), user_(std::move(userFolder)) {}

fs::path PartLibrary::bundledRepertoire() {
    // Installed: <prefix>/share/chartoon/repertoire beside <prefix>/lib/chartoon/plugins.
    std::error_code ec;
    for (const auto& pluginDir : defaultPluginDirectories()) {
        fs::path candidate = pluginDir.parent_path().parent_path().parent_path() / "share/chartoon/repertoire";
        if (fs::is_directory(candidate, ec)) return candidate;
    }
    return fs::path(CHARTOON_SOURCE_REPERTOIRE);
}

PartLibrary PartLibrary::standard() {
    std::vector<fs::path> folders{bundledRepertoire() / "features"};
    if (const char* env = std::getenv("CHARTOON_LIBRARY_PATH")) {
        std::string_view rest(env);
        while (!rest.empty()) {
            auto colon = rest.find(':');
            if (colon != 0) folders.emplace_back(std::string(rest.substr(0, colon)));
            rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
        }
    }
    fs::path user;
    if (const char* u = std::getenv("CHARTOON_USER_LIBRARY")) user = u;
    else if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) user = fs::path(x) / "chartoon/features";
    else if (const char* h = std::getenv("HOME")) user = fs::path(h) / ".local/share/chartoon/features";
    return PartLibrary(std::move(folders), std::move(user));
}

void PartLibrary::scan(const Registry& registry) {
    entries_.clear();
    problems_.clear();
    auto scanFolder = [&](const fs::path& dir, bool user) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) return;
        // Parts in the folder and one level down: the repertoire keeps each feature's variants
        // in a folder of their own (features/eyes/round.ctpart).
        std::vector<fs::path> files;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
            if (it->path().extension() == ".ctpart") files.push_back(it->path());
            std::error_code sub;
            if (it->is_directory(sub))
                for (fs::directory_iterator in(it->path(), sub), stop; !sub && in != stop; in.increment(sub))
                    if (in->path().extension() == ".ctpart") files.push_back(in->path());
        }
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            try {
                Part p = loadPart(f, registry);
                entries_.push_back({p.name, p.description, f, user});
            } catch (const Error& e) {
                problems_.push_back({f, e.what()});
            }
        }
    };
    for (const auto& f : folders_) scanFolder(f, false);
    if (!user_.empty()) scanFolder(user_, true);
}

const LibraryEntry* PartLibrary::find(const std::string& name) const {
    // The user's own part of a name wins over a bundled one.
    const LibraryEntry* found = nullptr;
    for (const auto& e : entries_)
        if (e.name == name || e.file.stem() == name) found = (!found || e.user) ? &e : found;
    return found;
}

fs::path PartLibrary::saveToUser(const Part& part) const {
    if (user_.empty()) throw Error("there is no user library folder (set CHARTOON_USER_LIBRARY or HOME)");
    std::error_code ec;
    fs::create_directories(user_, ec);
    if (ec) throw Error("cannot create the user library: " + ec.message(), user_.string());
    std::string stem;
    for (char ch : part.name) stem += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.') ? ch : '-';
    if (stem.empty()) stem = "part";
    fs::path file = user_ / (stem + ".ctpart");
    savePart(part, file);
    return file;
}

} // namespace chartoon::core
