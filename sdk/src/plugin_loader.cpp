#include <chartoon/error.hpp>
#include <chartoon/plugin.hpp>
#include <chartoon/plugin_loader.hpp>

#include "elf_exports.hpp"
#include "plugin_registration.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <cstdlib>
#include <cstddef>
#include <set>

namespace chartoon {
namespace fs = std::filesystem;

namespace {

// Where this SDK library itself lives: plugins sit in chartoon/plugins beside it, both in
// the build tree and once installed.
fs::path sdkDirectory() {
    boost::dll::fs::error_code ec;
    auto here = boost::dll::this_line_location(ec);
    if (ec) return {};
    return fs::path(here.string()).parent_path();
}

} // namespace

std::vector<fs::path> defaultPluginDirectories() {
    std::vector<fs::path> dirs;
    std::error_code ec;
    auto keep = [&](const fs::path& p) {
        if (p.empty() || !fs::is_directory(p, ec)) return;
        fs::path canon = fs::weakly_canonical(p, ec);
        if (std::find(dirs.begin(), dirs.end(), canon) == dirs.end()) dirs.push_back(canon);
    };
    if (auto sdk = sdkDirectory(); !sdk.empty()) keep(sdk / "chartoon" / "plugins");
    if (const char* env = std::getenv("CHARTOON_PLUGIN_PATH")) {
        std::string_view rest(env);
        while (!rest.empty()) {
            auto colon = rest.find(':');
            const fs::path named(std::string(rest.substr(0, colon)));
            // A folder the user names is kept even when it is not there: loadPlugins() says so;
            // so is a relative one, which loadPlugins() refuses. (An empty entry is no folder:
            // it is not read as the working directory, as the loader's paths would read it.)
            if (!named.empty() && (named.is_relative() || !fs::is_directory(named, ec))) dirs.push_back(named);
            else keep(named);
            rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
        }
    }
    return dirs;
}

bool loadPlugin(Registry& registry, const fs::path& file) {
    const std::string name = file.string();
    auto reject = [&](const std::string& reason) {
        registry.recordRejected({name, reason});
        return false;
    };
    // Boost.DLL reports a file that is not a library as "Bad file descriptor": look first.
    {
        std::ifstream in(file, std::ios::binary);
        char magic[4] = {};
        if (!in.read(magic, 4)) return reject("cannot be loaded: it is empty or cannot be read");
        if (std::memcmp(magic, "\x7f" "ELF", 4) != 0) return reject("not a shared library (it does not start with an ELF header)");
    }
    // A library's constructors run as it loads: one that is no plugin (no manifest among its
    // symbols), or is for another machine, is refused from its file, before any code of it runs.
    const elf::Inspection elf = elf::inspect(file, CHARTOON_PLUGIN_ENTRY);
    if (!elf.problem.empty()) return reject(elf.problem);
    if (elf.symbol == elf::Exports::No)
        return reject("not a CharToon plugin: it exports no '" + std::string(CHARTOON_PLUGIN_ENTRY) + "' (read from the file; nothing of it was run)");
    std::shared_ptr<boost::dll::shared_library> lib;
    try {
        lib = std::make_shared<boost::dll::shared_library>(
            boost::dll::fs::path(name), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    } catch (const std::exception& e) {
        // The dynamic loader says why (a missing dependency, an undefined symbol, another
        // architecture) better than the error code Boost.DLL passes on.
        std::string why = e.what();
        if (void* h = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL)) ::dlclose(h);
        else if (const char* d = ::dlerror()) why = d;
        return reject("cannot be loaded: " + why);
    }
    const char* entryName = CHARTOON_PLUGIN_ENTRY;
    if (!lib->has(entryName)) return reject("not a CharToon plugin: it exports no '" + std::string(entryName) + "'");

    const PluginManifest* m = nullptr;
    try {
        m = lib->get_alias<PluginEntry>(entryName)();
    } catch (const std::exception& e) {
        return reject(std::string("its manifest function failed: ") + e.what());
    } catch (...) {
        return reject("its manifest function failed");
    }
    return registerManifest(registry, m, name, std::shared_ptr<const void>(lib, lib.get()));
}

void loadPlugins(Registry& registry, const std::vector<fs::path>& directories) {
    for (const auto& dir : directories) {
        std::error_code ec;
        if (dir.is_relative()) {
            // Resolved against wherever the program was started, it would load any *.so left
            // in that folder.
            registry.recordRejected({dir.string(), "is a relative folder: CHARTOON_PLUGIN_PATH and plugin folders are absolute paths "
                                                   "(a relative one would load the plugins of whatever folder the program is started in)"});
            continue;
        }
        if (!fs::is_directory(dir, ec)) {
            registry.recordRejected({dir.string(), fs::exists(dir, ec) ? "is not a folder (named in CHARTOON_PLUGIN_PATH or given as a plugin folder)"
                                                                       : "no such folder (named in CHARTOON_PLUGIN_PATH or given as a plugin folder)"});
            continue;
        }
        std::vector<fs::path> files;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
            if (it->path().extension() == ".so" && it->is_regular_file(ec)) files.push_back(it->path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) loadPlugin(registry, f);
    }
}

} // namespace chartoon
