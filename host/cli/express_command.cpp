// chartoon express FACE TIMELINE|EXPRESSION -o OUT.ctanim: expressions played on a face as an
// animation; chartoon expressions FACE: which expressions fit it (docs/expressions.md).
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/core/express.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/error.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>

namespace chartoon::cli {

namespace fs = std::filesystem;

Action addExpressCommand(CLI::App& app) {
    struct Args {
        std::string face, source, output, prefix, name, vary;
        double at = 0, intensity = 1;
        std::optional<double> hold;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("express", "Play expressions on a face: a timeline (.cttimeline) or one expression (.ctexpr) into an animation");
    cmd->add_option("FACE", a->face, "The face (.ctface) or its profile (.ctprofile)")->required()->check(CLI::ExistingFile);
    cmd->add_option("SOURCE", a->source, "A .cttimeline of expressions with start times, or one .ctexpr")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", a->output, "The .ctanim to write")->required();
    cmd->add_option("--vary", a->vary, "Vary each instance within the bounds its expression declares, the same for the same SEED (0 to 18446744073709551615)")->type_name("SEED");
    cmd->add_option("--at", a->at, "For one .ctexpr: its start, in seconds (default 0)");
    cmd->add_option("--intensity", a->intensity, "For one .ctexpr: 0 to 1 (default 1)");
    cmd->add_option("--hold", a->hold, "For one .ctexpr: seconds at its apex instead of its own");
    cmd->add_option("--prefix", a->prefix, "For one .ctexpr: only the part of the face under this prefix (left.); default every part it fits");
    cmd->add_option("--name", a->name, "The animation's name");
    return [a] {
        if (fs::path(a->output).extension() != ".ctanim") throw UserError("express writes an animation (.ctanim), not '" + a->output + "'");
        core::ExpressOptions o;
        if (!a->vary.empty()) {
            // Digits only, within 64 bits: a seed is not rounded or wrapped into another one.
            std::uint64_t seed = 0;
            const auto [end, ec] = std::from_chars(a->vary.data(), a->vary.data() + a->vary.size(), seed);
            if (ec != std::errc() || end != a->vary.data() + a->vary.size())
                throw UserError("--vary takes a whole number from 0 to 18446744073709551615, not '" + a->vary + "'");
            o.varySeed = seed;
        }
        const Profile profile = loadProfileOf(a->face);
        o.name = a->name;
        Diagnostics warnings;
        Animation out;
        const std::string ext = fs::path(a->source).extension().string();
        if (ext == ".ctexpr") {
            if (!(a->at >= 0)) throw UserError("--at is a time of 0 s or later");
            if (!(a->intensity >= 0 && a->intensity <= 1)) throw UserError("--intensity is from 0 to 1");
            if (a->hold && !(*a->hold >= 0)) throw UserError("--hold is 0 s or more");
            const Expression x = loadExpression(a->source, &warnings);
            if (o.name.empty()) o.name = x.name;
            out = core::express({{&x, a->at, a->intensity, a->hold.value_or(-1), a->prefix, a->source}}, profile, o, &warnings);
        } else if (ext == ".cttimeline") {
            if (a->at != 0 || a->intensity != 1 || a->hold || !a->prefix.empty())
                throw UserError("--at, --intensity, --hold and --prefix are for one .ctexpr; a timeline gives them per entry");
            out = core::expressTimeline(loadTimeline(a->source, &warnings), a->source, profile, o, &warnings);
        } else {
            throw UserError("express plays a .cttimeline or a .ctexpr, not '" + a->source + "'");
        }
        for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
        if (out.channels.empty()) throw Error("nothing of it fits the face: no channel to write", a->source);
        saveAnimation(out, a->output);
        std::cout << "wrote " << a->output << ": " << out.channels.size() << (out.channels.size() == 1 ? " channel, " : " channels, ")
                  << formatNumber(std::round(out.duration() * 1000) / 1000) << " s\n";
        return 0;
    };
}

Action addExpressionsCommand(CLI::App& app) {
    struct Args {
        std::string face;
        std::vector<std::string> dirs;
        bool all = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("expressions", "List the expressions that fit a face: those whose feature's parameters it has (under any prefix), and what it lacks of them");
    cmd->add_option("FACE", a->face, "The face (.ctface) or its profile (.ctprofile)")->required()->check(CLI::ExistingFile);
    cmd->add_option("DIR", a->dirs, "Folders of .ctexpr files, or .ctexpr files (default: the bundled repertoire's expressions)");
    cmd->add_flag("--all", a->all, "Also those that do not fit, with what the face lacks");
    return [a] {
        const Profile profile = loadProfileOf(a->face);
        std::vector<fs::path> dirs(a->dirs.begin(), a->dirs.end());
        if (dirs.empty()) dirs.push_back(core::PartLibrary::bundledRepertoire() / "expressions");
        std::vector<fs::path> files;
        for (const auto& d : dirs) {
            std::error_code ec;
            if (fs::is_regular_file(d, ec) && d.extension() == ".ctexpr") {
                files.push_back(d);
                continue;
            }
            if (!fs::is_directory(d, ec)) throw UserError("no folder or .ctexpr file " + d.string());
            for (const auto& e : fs::recursive_directory_iterator(d, ec))
                if (e.path().extension() == ".ctexpr") files.push_back(e.path());
        }
        std::sort(files.begin(), files.end());
        int fitting = 0, readable = 0;
        for (const auto& f : files) {
            Expression x;
            try {
                x = loadExpression(f);
            } catch (const Error& e) {
                std::cerr << "chartoon: warning: " << e.what() << "\n";
                continue;
            }
            ++readable;
            const auto prefixes = core::fittingPrefixes(x, profile);
            // Shown relative to the folder it was found in; a file named on its own, as given.
            std::string shown = f.string();
            for (const auto& d : dirs) {
                std::error_code ec;
                if (!fs::is_directory(d, ec)) continue;
                const std::string r = fs::relative(f, d, ec).generic_string();
                if (!ec && !r.empty() && r != "." && r.rfind("..", 0) != 0) {
                    shown = r;
                    break;
                }
            }
            const std::string about = shown + "  " + x.name + (x.feature.empty() ? "" : " (" + x.feature + ")") + "  " + blendName(x.blend) + ", " +
                                      formatNumber(std::round(x.envelope.length() * 1000) / 1000) + " s";
            if (!prefixes.empty()) {
                ++fitting;
                std::string under;
                for (const auto& p : prefixes) {
                    under += (under.empty() ? "" : ", ") + (p.empty() ? std::string("as it is") : p);
                    const auto missing = core::missingTargets(x, profile, p);
                    std::string ids;
                    for (const auto& m : missing) ids += (ids.empty() ? "" : ", ") + m;
                    if (!ids.empty()) under += " (without " + ids + ")";
                }
                std::cout << about << "  fits " << under << "\n";
            } else if (a->all) {
                std::cout << about << "  does not fit: " << core::whyNoFit(x) << "\n";
            }
        }
        std::cerr << fitting << " of " << readable << " expressions fit " << a->face
                  << (readable < static_cast<int>(files.size()) ? " (" + std::to_string(files.size() - static_cast<std::size_t>(readable)) + " could not be read)" : std::string()) << "\n";
        return 0;
    };
}

} // namespace chartoon::cli
