#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/core/animation_document.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/operator.hpp>
#include <chartoon/xml.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace chartoon::cli {
namespace {

// What a file's importer read, its warnings said as every command says them.
ImportedData importWarning(const std::string& file) {
    Diagnostics warnings;
    ImportedData d = registry().importFile(file, &warnings);
    for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
    return d;
}

// An animation from any file an importer reads: knots as they are, frames one knot each.
Animation readAnimationOrMovie(const std::string& file) { return importWarning(file).toAnimation(); }

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

} // namespace

Action addSampleCommand(CLI::App& app) {
    struct Args {
        std::string anim, output, face;
        double fps = 25, from = 0;
        std::optional<double> to;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("sample", "Sample an animation at a frame rate into a movie script (.ctmovie)");
    cmd->add_option("ANIM", a->anim, "The .ctanim")->required()->check(CLI::ExistingFile);
    cmd->add_option("--fps", a->fps, "Frames per second (default 25)");
    cmd->add_option("--from", a->from, "Start time in seconds (default 0)");
    cmd->add_option("--to", a->to, "End time in seconds (default: the animation's end)");
    cmd->add_option("--face", a->face, "A .ctface or .ctprofile whose every parameter gets a column (neutral where not animated)");
    cmd->add_option("-o,--output", a->output, "The .ctmovie to write")->required();
    return [a] {
        Animation anim = readAnimationOrMovie(a->anim);
        std::optional<Profile> profile;
        if (!a->face.empty()) profile = loadProfileOf(a->face);
        if (a->to && !(*a->to >= 0)) throw UserError("--to must be a time of 0 s or later");
        checkFrameRateOption(a->fps);
        MovieScript m = sampleAnimation(anim, profile ? &*profile : nullptr, a->fps, a->from, a->to.value_or(-1));
        saveMovieScript(m, a->output);
        std::cout << "wrote " << a->output << ": " << m.frames() << " frames at " << formatNumber(m.fps) << " fps, "
                  << m.columns.size() << " columns\n";
        return 0;
    };
}

Action addOpsCommand(CLI::App& app) {
    app.add_subcommand("ops", "List every animation operator with its arguments");
    return [] {
        for (const auto* op : registry().operatorTypes()) {
            std::cout << op->id << "  —  " << op->description << (op->usesSlice ? "" : " (whole animation)") << "\n";
            for (const auto& arg : op->arguments) {
                std::cout << "    " << arg.key << (arg.required ? " (required)" : "=" + arg.defaultValue);
                if (!arg.choices.empty()) {
                    std::string c;
                    for (const auto& x : arg.choices) c += (c.empty() ? "" : "|") + x;
                    std::cout << "  [" << c << "]";
                }
                std::cout << "  " << arg.description << "\n";
            }
        }
        return 0;
    };
}

Action addOpCommand(CLI::App& app) {
    struct Args {
        std::string name, anim, output, channels, face, clip;
        std::optional<double> from, to;
        std::vector<std::string> args;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("op", "Run an animation operator on a time slice of chosen channels (`chartoon ops` lists them)");
    cmd->add_option("NAME", a->name, "The operator, e.g. smooth")->required();
    cmd->add_option("ANIM", a->anim, "The .ctanim (or .ctmovie) to change")->required()->check(CLI::ExistingFile);
    cmd->add_option("--from", a->from, "Slice start in seconds (default 0)");
    cmd->add_option("--to", a->to, "Slice end in seconds (default: the end)");
    cmd->add_option("--channels", a->channels, "Channels to change, ID,ID,… (default: all)");
    cmd->add_option("--arg", a->args, "An operator argument, KEY=VALUE (repeatable)")->type_name("KEY=VALUE");
    cmd->add_option("--face", a->face, "A .ctface or .ctprofile: its parameters' neutrals and ranges (for flips, exaggerate, clamping)");
    cmd->add_option("--clip", a->clip, "Where cut and copy write the slice (.ctanim)");
    cmd->add_option("-o,--output", a->output, "The .ctanim to write")->required();
    return [a] {
        const OperatorType* op = registry().operatorType(a->name);
        if (!op) throw UserError("no operator '" + a->name + "' (`chartoon ops` lists them)");
        for (const std::string* out : {&a->output, &a->clip})
            if (!out->empty() && std::filesystem::path(*out).extension() != ".ctanim")
                throw UserError("op writes animations (.ctanim), not '" + *out + "'; `chartoon sample` makes a movie script of one");
        // The label tracks (and a .ctanim's sound) stay with the animation, whatever file it
        // came from (a Rhubarb file's mouth track too): they follow the sound, not the knots.
        AnimationFile content;
        if (std::filesystem::path(a->anim).extension() == ".ctanim") content = loadAnimationFile(a->anim);
        else {
            ImportedData imported = importWarning(a->anim);
            content.animation = imported.toAnimation();
            content.labels = std::move(imported.labels);
        }
        core::AnimationDocument doc(std::move(content), a->anim);
        OperatorCall call;
        call.t0 = a->from.value_or(0);
        if (a->to) call.t1 = *a->to;
        call.channels = splitList(a->channels);
        for (const auto& kv : a->args) {
            auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0) throw UserError("--arg takes KEY=VALUE, not '" + kv + "'");
            call.args[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
        // A wrong --arg is a mistake on the command line (exit 2), not a failed run.
        try {
            checkOperatorArguments(*op, call.args);
        } catch (const Error& e) {
            throw UserError(e.message());
        }
        std::optional<Profile> profile;
        if (!a->face.empty()) {
            profile = loadProfileOf(a->face);
            call.profile = &*profile;
        }
        // Only the arguments the operator's schema declares as animation files are read.
        std::optional<Animation> source;
        for (const auto& arg : op->arguments) {
            if (arg.kind != OperatorArgument::Kind::File || arg.fileKind != "animation") continue;
            auto it = call.args.find(arg.key);
            if (it == call.args.end()) continue;
            if (source) throw UserError("operator '" + op->id + "' takes more than one animation file; the command line passes one");
            source = readAnimationOrMovie(it->second);
            call.source = &*source;
        }
        Animation clip;
        call.clip = &clip;
        for (const auto& ch : call.channels)
            if (!doc.animation().find(ch) && !op->createsChannels)
                std::cerr << "chartoon: warning: the animation has no channel '" << ch << "'\n";
        doc.apply(*op, call);
        saveAnimationFile(doc.content(), a->output);
        // An operator that found nothing to change made no undo step to describe.
        const std::string did = doc.undoDescription();
        std::cout << (did.empty() ? op->id + " changed nothing" : did) << ": wrote " << a->output << "\n";
        if (!a->clip.empty()) {
            saveAnimation(clip, a->clip);
            std::cout << "wrote the clip to " << a->clip << "\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
