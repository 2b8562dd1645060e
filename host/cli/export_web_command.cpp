// chartoon export-web FACE [MOTION] -o DIR/: a folder that plays the face in any browser from
// any static web server — the page, the web player's module, the face with its pictures, and
// the motion as an animation or a movie script (docs/web.md, "Export").
#include "cli_support.hpp"
#include "commands.hpp"
#include "mapped_source.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/animation_file.hpp>
#include <chartoon/component.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/output_file.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

#ifndef CHARTOON_WEB_DIST_DIR
#define CHARTOON_WEB_DIST_DIR ""
#endif

namespace chartoon::cli {
namespace fs = std::filesystem;

namespace {

// The files of the web build that every export carries.
const char* const playerFiles[] = {"chartoon-engine.mjs", "chartoon-engine.wasm", "chartoon-player.js", "canvas-replay.js", "index.html"};

bool holdsPlayer(const fs::path& dir) {
    std::error_code ec;
    for (const char* f : playerFiles)
        if (!fs::is_regular_file(dir / f, ec)) return false;
    return true;
}

// --web-dir, else $CHARTOON_WEB_DIR, else share/chartoon/web beside an installed chartoon,
// else the web build of this source tree.
fs::path findWebPlayer(const std::string& given) {
    if (!given.empty()) {
        if (!holdsPlayer(given)) throw UserError("--web-dir " + given + " does not hold the web player (chartoon-engine.wasm and the rest)");
        return given;
    }
    if (const char* env = std::getenv("CHARTOON_WEB_DIR"); env && *env) {
        if (!holdsPlayer(env)) throw UserError(std::string("CHARTOON_WEB_DIR=") + env + " does not hold the web player (chartoon-engine.wasm and the rest)");
        return env;
    }
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = self.parent_path().parent_path() / "share" / "chartoon" / "web";
        if (holdsPlayer(installed)) return installed;
    }
    if (std::string(CHARTOON_WEB_DIST_DIR).size() && holdsPlayer(CHARTOON_WEB_DIST_DIR)) return CHARTOON_WEB_DIST_DIR;
    throw UserError("the web player is not built: `bash scripts/build-web.sh` builds it into build-web/dist (or give --web-dir)");
}

void copyAtomically(const fs::path& from, const fs::path& to) {
    OutputFile out(to);
    std::error_code ec;
    fs::copy_file(from, out.path(), fs::copy_options::overwrite_existing, ec);
    if (ec) throw UserError("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
    // A copy of a read-only file (the shared data, a system folder) is the export's own: it
    // must be writable, or the next export into the folder could not replace it.
    fs::permissions(out.path(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read,
                    fs::perm_options::replace, ec);
    out.commit();
}

std::string replaceAll(std::string s, const std::string& what, const std::string& with) {
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size())) s.replace(at, what.size(), with);
    return s;
}

std::string htmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

// A name for a URL: letters, digits, '.', '-' and '_' only.
std::string webName(const std::string& stem) {
    std::string out;
    for (unsigned char c : stem) out += std::isalnum(c) || c == '.' || c == '-' || c == '_' ? static_cast<char>(c) : '-';
    return out.empty() ? std::string("face") : out;
}

// Every picture a component of the tree uses (its type's file property) goes to
// face/images/, under a name of its own; the component is pointed there, so that the face
// saved into face/ names it relative to itself.
void gatherPictures(std::vector<ComponentPtr>& list, const fs::path& imagesDir, std::map<fs::path, fs::path>& copied,
                    std::set<std::string>& taken) {
    for (auto& c : list) {
        if (auto* kids = c->mutableChildren()) gatherPictures(*kids, imagesDir, copied, taken);
        const std::string& key = c->type().fileProperty;
        if (key.empty()) continue;
        const auto file = c->property(key);
        std::error_code ec;
        if (!file || file->empty() || !fs::is_regular_file(*file, ec)) continue; // the face's warning says so
        const fs::path from = fs::weakly_canonical(*file, ec);
        auto it = copied.find(from);
        if (it == copied.end()) {
            std::string name = webName(from.stem().string()), ext = from.extension().string();
            std::string candidate = name + ext;
            for (int n = 2; taken.count(candidate); ++n) candidate = name + "-" + std::to_string(n) + ext;
            taken.insert(candidate);
            fs::create_directories(imagesDir);
            copyAtomically(from, imagesDir / candidate);
            it = copied.emplace(from, fs::absolute(imagesDir / candidate)).first;
        }
        if (!c->setProperty(key, it->second.string()))
            throw UserError("component '" + c->id + "': its picture could not be pointed at the exported copy");
    }
}

} // namespace

Action addExportWebCommand(CLI::App& app) {
    struct Args {
        std::string face, motion, output, webDir, title, audio;
        bool noAudio = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("export-web", "Write a folder that plays a face (and its animation or movie script) in a web browser");
    cmd->add_option("FACE", a->face, "The face (.ctface)")->required()->check(CLI::ExistingFile);
    cmd->add_option("MOTION", a->motion, "An animation, a movie script, or any file an importer reads (`chartoon formats`)")->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", a->output, "The folder to write (made if needed; files of other names in it are left alone)")->required();
    cmd->add_option("--title", a->title, "The page's title (default: the face's name)");
    cmd->add_option("--audio", a->audio, "A sound the page plays along, its clock following it (WAV, OGG, MP3…; default: the sound a .ctanim was made to)")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--no-audio", a->noAudio, "Leave the animation's sound out");
    cmd->add_option("--web-dir", a->webDir, "Where the built web player is (default: found beside chartoon, or build-web/dist)");
    return [a] {
        const fs::path player = findWebPlayer(a->webDir);
        std::string outName = a->output;
        while (outName.size() > 1 && outName.back() == '/') outName.pop_back();
        const fs::path out(outName);
        std::error_code ec;
        if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw UserError("-o " + a->output + " is a file, not a folder");

        // Everything is read and checked before anything is written.
        Face face = loadFaceWarning(a->face);
        const std::string name = webName(fs::path(a->face).stem().string());
        std::optional<ImportedData> motion;
        std::string motionFile;
        if (!a->motion.empty()) {
            Diagnostics warnings;
            // A file that cannot be read is a problem with that file (exit 1), as for render.
            motion = registry().importFile(a->motion, &warnings);
            printWarnings(warnings);
            std::size_t known = 0;
            const auto channels = motion->channelNames();
            for (const auto& c : channels) known += face.profile.find(c) != nullptr;
            if (!channels.empty() && known == 0)
                std::cerr << "chartoon: warning: " << a->motion << ": none of its " << channels.size()
                          << " channels is a parameter of the face, which will stay at rest (map it first: `chartoon map`)\n";
            motionFile = webName(fs::path(a->motion).stem().string()) + (motion->frames ? ".ctmovie" : ".ctanim");
        }
        // The sound: --audio, else the one the animation was made to (the Animation Editor and
        // `chartoon lipsync` keep it in the .ctanim), as `chartoon render` finds it.
        if (a->noAudio && !a->audio.empty()) throw UserError("--audio and --no-audio say opposite things");
        fs::path sound = a->audio;
        if (sound.empty() && !a->noAudio && fs::path(a->motion).extension() == ".ctanim") {
            const fs::path made = loadAnimationFile(a->motion).audio;
            if (!made.empty() && fs::exists(made)) sound = made;
            else if (!made.empty()) std::cerr << "chartoon: warning: " << a->motion << " was made to " << made.string() << ", which is not there; the page is silent\n";
        }
        if (!sound.empty() && a->motion.empty()) throw UserError("--audio plays along an animation: give MOTION too");
        const std::string soundFile = sound.empty() ? std::string() : webName(sound.stem().string()) + sound.extension().string();
        if (!sound.empty()) {
            std::string ext = sound.extension().string();
            for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            static const std::set<std::string> heard = {".wav", ".ogg", ".oga", ".opus", ".mp3", ".flac", ".m4a", ".aac", ".webm"};
            if (!heard.count(ext))
                std::cerr << "chartoon: warning: " << sound.string() << " does not look like a sound browsers play (WAV, OGG, Opus, MP3, FLAC, AAC); the page will be silent if it is not one\n";
        }

        fs::create_directories(out, ec);
        if (ec) throw UserError("cannot make the folder " + out.string() + ": " + ec.message());
        for (const char* f : playerFiles)
            if (std::string(f) != "index.html") copyAtomically(player / f, out / f);

        std::map<fs::path, fs::path> copied;
        std::set<std::string> taken;
        gatherPictures(face.mutableComponents(), out / "face" / "images", copied, taken);
        face.bind();
        fs::create_directories(out / "face");
        saveFace(face, out / "face" / (name + ".ctface"));
        if (motion) {
            if (motion->frames) saveMovieScript(*motion->frames, out / motionFile);
            else saveAnimation(motion->animation, out / motionFile);
        }
        if (!sound.empty()) copyAtomically(sound, out / soundFile);

        const double aspect = face.height > 0 ? face.width / face.height : 1;
        std::string page = readInputFile(player / "index.html", limits::documentBytes, "web page");
        page = replaceAll(page, "{{TITLE}}", htmlEscape(a->title.empty() ? (face.name.empty() ? name : face.name) : a->title));
        page = replaceAll(page, "{{FACE}}", "face/" + name + ".ctface");
        page = replaceAll(page, "{{MOTION}}", (motion ? "animation=\"" + motionFile + "\"" : std::string()) +
                                                  (sound.empty() ? std::string() : " audio=\"" + soundFile + "\""));
        page = replaceAll(page, "{{WIDTH}}", formatNumber(std::round(std::min(face.width, 1200.0))));
        page = replaceAll(page, "{{ASPECT}}", formatNumber(std::round(aspect * 10000) / 10000));
        writeFileAtomically(out / "index.html", page);

        std::cout << "wrote " << out.string() << "/: index.html, the web player, face/" << name << ".ctface";
        if (!copied.empty()) std::cout << " with " << copied.size() << (copied.size() == 1 ? " picture" : " pictures");
        if (motion) std::cout << ", " << motionFile;
        if (!sound.empty()) std::cout << " with its sound, " << soundFile;
        std::cout << "\nserve the folder from any web server, e.g. `python3 -m http.server -d " << out.string() << "`, and open index.html\n";
        return 0;
    };
}

} // namespace chartoon::cli
