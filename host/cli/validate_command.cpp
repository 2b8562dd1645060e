#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/player/scene_player.hpp>
#include <chartoon/player/sound_probe.hpp>

#include <chartoon/mapping/map_file.hpp>

#include <chartoon/animation.hpp>
#include <chartoon/animation_file.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/part.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {

namespace {

// A map, and the parameters it names against the face it names (its channels need a source).
void validateMap(const std::filesystem::path& p, Diagnostics& warnings) {
    const mapping::MapFile map = mapping::loadMap(p, &warnings);
    if (map.face.empty()) return;
    const auto face = map.facePath();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(face, ec)) {
        warnings.warn(Error("the face it names, " + face.lexically_normal().string() + ", is not there", p.string(), 1));
        return;
    }
    const Profile profile = loadProfileOf(face.string());
    for (const auto& e : map.entries)
        if (!profile.find(e.parameter))
            warnings.warn(Error("its face (" + face.lexically_normal().string() + ") has no parameter '" + e.parameter + "'", p.string(), e.line));
}

} // namespace

Action addValidateCommand(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "validate",
        "Check CharToon files (.ctface, .ctprofile, .ctpart, .ctmap, .ctscene, .ctexpr, .cttimeline) and every file an importer reads (.ctanim, .ctmovie, … "
        "`chartoon formats`); prints file:line: message for each problem and each warning, exit 1 if any problem");
    cmd->add_option("FILE", *files, "Files to check")->required();
    return [files] {
        int bad = 0;
        for (const auto& f : *files) {
            std::filesystem::path p(f);
            Diagnostics warnings;
            bool ok = true;
            try {
                checkInputFile(p, limits::movieBytes, "CharToon file");
                std::string ext = p.extension().string();
                if (ext == ".ctface") loadFace(p, registry(), &warnings);
                else if (ext == ".ctprofile") loadProfile(p, &warnings);
                else if (ext == ".ctpart") loadPart(p, registry(), &warnings);
                else if (ext == ".ctmap") validateMap(p, warnings);
                // A scene, then everything it names: its faces, maps, files and protocols.
                else if (ext == ".ctscene") player::ScenePlayer(registry(), player::loadScene(p, &warnings), {}, &warnings);
                else if (ext == ".ctexpr") loadExpression(p, &warnings);
                else if (ext == ".cttimeline") {
                    // And every expression it names.
                    for (const auto& e : loadTimeline(p, &warnings).entries) {
                        try {
                            loadExpression(e.file, &warnings);
                        } catch (const Error& err) {
                            throw Error(std::string("the expression of this entry cannot be read: ") + err.what(), p.string(), e.line);
                        }
                    }
                } else if (ext == ".ctanim") {
                    registry().importFile(p, &warnings);
                    // A sound it was made to that is not there is said; the animation still plays.
                    // One that is there but is no sound is a problem, as export-web judges it.
                    if (const auto audio = loadAnimationFile(p).audio; !audio.empty() && !std::filesystem::exists(audio))
                        warnings.warn(Error("its sound " + audio.string() + " is not there", soundNamedBy(p)));
                    else if (!audio.empty()) {
                        if (const auto heard = player::checkSound(audio); !heard.problem.empty())
                            throw Error("its sound " + audio.string() + " " + heard.problem + " (export-web refuses it)", soundNamedBy(p));
                    }
                }
                else registry().importFile(p, &warnings); // one lookup for every format of values over time
            } catch (const Error& e) {
                std::cerr << e.what() << "\n";
                ok = false;
                ++bad;
            }
            for (const auto& w : warnings.warnings()) {
                const std::string where = w.file().empty() ? f : w.file() + (w.line() ? ":" + std::to_string(w.line()) : "");
                std::cerr << where << ": warning: " << w.message() << "\n";
            }
            if (ok) std::cout << f << ": ok" << (warnings.warnings().empty() ? "" : " (with warnings)") << "\n";
        }
        return bad ? 1 : 0;
    };
}

} // namespace chartoon::cli
