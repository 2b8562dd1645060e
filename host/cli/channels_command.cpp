// chartoon channels SOURCE: what a file of values over time holds, as its importer reads it.
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace chartoon::cli {

Action addChannelsCommand(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("channels", "List what a file of values over time holds: its importer, rate, duration, channels and label tracks");
    cmd->add_option("SOURCE", *file, "Any file an importer reads (`chartoon formats`)")->required()->check(CLI::ExistingFile);
    return [file] {
        const ImporterType* imp = registry().importerFor(*file);
        Diagnostics warnings;
        ImportedData d = registry().importFile(*file, &warnings);
        for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
        std::cout << *file << "\n  read by " << (imp ? imp->id + " (" + imp->displayName + ")" : std::string("?")) << "\n";
        std::cout << "  " << (d.frames ? std::to_string(d.frames->frames()) + (d.frames->frames() == 1 ? " frame at " : " frames at ") + formatNumber(d.nativeFps()) + " fps"
                                       : d.rate > 0 ? "knots, made at " + formatNumber(d.rate) + " fps"
                                                    : std::string("knots (no frame rate of its own)"))
                  << ", " << formatNumber(std::round(d.duration() * 1000) / 1000) << " s\n";
        const auto names = d.channelNames();
        std::cout << "  " << names.size() << " channel" << (names.size() == 1 ? "" : "s") << ":";
        for (const auto& n : names) std::cout << " " << n;
        std::cout << "\n";
        for (const auto& t : d.labels) {
            std::cout << "  label track '" << t.name << "': " << t.labels.size() << (t.labels.size() == 1 ? " label" : " labels");
            for (std::size_t i = 0; i < t.labels.size() && i < 8; ++i)
                std::cout << (i ? ", " : " — ") << t.labels[i].text << " " << formatNumber(std::round(t.labels[i].start * 1000) / 1000) << "–"
                          << formatNumber(std::round(t.labels[i].end * 1000) / 1000);
            std::cout << (t.labels.size() > 8 ? ", …" : "") << "\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
