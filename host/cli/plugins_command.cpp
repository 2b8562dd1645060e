#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/plugin_loader.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {

Action addPluginsCommand(CLI::App& app) {
    app.add_subcommand("plugins", "List the loaded plugins and the types they register, and every rejected plugin with its reason");
    return [] {
        Registry& reg = registry(true);
        std::cout << "Plugin folders:\n";
        for (const auto& d : defaultPluginDirectories())
            std::cout << "  " << d.string() << (d.is_relative() ? "  (refused: a relative folder)" : "") << "\n";
        std::cout << "Loaded plugins:\n";
        if (reg.loadedPlugins().empty()) std::cout << "  (none)\n";
        for (const auto& p : reg.loadedPlugins()) {
            std::cout << "  " << p.id << " " << p.version << "  " << p.file << "\n";
            for (const auto& o : p.operators) std::cout << "    operator " << o << "\n";
            for (const auto& i : p.importers) std::cout << "    importer " << i << "\n";
            for (const auto& x : p.exporters) std::cout << "    exporter " << x << "\n";
            for (const auto& l : p.liveSources) std::cout << "    live source " << l << "\n";
            for (const auto& t : p.types) {
                const ComponentType* ct = reg.componentType(t);
                std::cout << "    component type " << t << " v" << (ct ? ct->version : 0) << "  "
                          << (ct ? ct->displayName : std::string()) << "\n";
            }
        }
        if (!reg.rejectedPlugins().empty()) {
            std::cout << "Rejected plugins:\n";
            for (const auto& r : reg.rejectedPlugins()) std::cout << "  " << r.file << ": " << r.reason << "\n";
        }
        return 0;
    };
}

Action addFormatsCommand(CLI::App& app) {
    app.add_subcommand("formats", "List the file formats that can be read (importers) and written (exporters), each from a plugin, with their extensions, and the live protocols");
    return [] {
        Registry& reg = registry();
        std::cout << "Importers (files of values over time: -a of render, map, channels, op, sample, validate):\n";
        if (reg.importerTypes().empty()) std::cout << "  (none loaded)\n";
        for (const auto* t : reg.importerTypes()) {
            std::string ext;
            for (const auto& e : t->extensions) ext += (ext.empty() ? "" : " ") + e;
            std::cout << "  " << t->id << "  " << ext << "  " << t->displayName << "  (plugin " << t->pluginId << ")\n";
        }
        std::cout << "Exporters (-o of render -a):\n";
        if (reg.exporterTypes().empty()) std::cout << "  (none loaded)\n";
        for (const auto* t : reg.exporterTypes()) {
            std::string ext;
            for (const auto& e : t->extensions) ext += (ext.empty() ? "" : " ") + (t->sequence ? "DIR/frame_%04d" + e : e);
            std::cout << "  " << t->id << "  " << ext << "  " << t->displayName << (t->takesAudio ? ", with --audio" : "") << "  (plugin "
                      << t->pluginId << ")\n";
        }
        std::cout << "Live sources (protocols `play` listens to and `send` speaks):\n";
        if (reg.liveSourceTypes().empty()) std::cout << "  (none loaded)\n";
        for (const auto* t : reg.liveSourceTypes()) {
            std::string transports;
            for (const auto& x : t->transports) transports += (transports.empty() ? "" : "/") + x;
            std::cout << "  " << t->protocol << "  " << transports << " port " << t->defaultPort << "  " << t->displayName
                      << (t->createEncoder ? "" : " (listen only)") << "  (plugin " << t->pluginId << ")\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
