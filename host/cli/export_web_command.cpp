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

#include <chartoon/player/sound_probe.hpp>
#include <chartoon/raster_image.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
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

// A file inside the folder the export fills: a link found there is replaced by the file,
// never written through (it could point anywhere: `index.html` → a file of the user's), and
// a linked folder is refused (the files would land outside the site). Links above the
// folder, or the folder itself given as a link, are the user's own choice and are followed.
fs::path inside(const fs::path& root, const fs::path& relative) {
    fs::path at = root;
    const auto parts = std::vector<fs::path>(relative.begin(), relative.end());
    for (std::size_t i = 0; i < parts.size(); ++i) {
        at /= parts[i];
        std::error_code ec;
        const auto st = fs::symlink_status(at, ec);
        if (!fs::is_symlink(st)) continue;
        const fs::path target = fs::read_symlink(at, ec);
        if (i + 1 < parts.size())
            throw Error("is a link (to " + target.string() + "): export-web writes only inside its folder; remove the link", at.string());
        fs::remove(at, ec);
        if (ec) throw UserError("cannot replace the link " + at.string() + ": " + ec.message());
        std::cerr << "chartoon: warning: " << at.string() << " was a link (to " << target.string()
                  << "); it is replaced by the exported file, and what it pointed to is left alone\n";
    }
    return at;
}

// Copied with read(2) and write(2): their errno says why a copy failed ("No space left on
// device"), where std::filesystem's fallback says "Input/output error" for everything.
void copyAtomically(const fs::path& from, const fs::path& to) {
    OutputFile out(to);
    const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) throw Error(std::string("cannot read it: ") + std::strerror(errno), from.string());
    // A copy of a read-only file (the shared data, a system folder) is the export's own: it
    // must be writable, or the next export into the folder could not replace it.
    const int o = ::open(out.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (o < 0) {
        const std::string why = std::strerror(errno);
        ::close(in);
        throw Error("cannot write a temporary file beside it: " + why, to.string());
    }
    std::vector<char> buffer(1 << 16);
    std::string problem;
    for (;;) {
        const ssize_t n = ::read(in, buffer.data(), buffer.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            problem = "cannot read " + from.string() + ": " + std::strerror(errno);
            break;
        }
        if (n == 0) break;
        for (ssize_t done = 0; done < n && problem.empty();) {
            const ssize_t w = ::write(o, buffer.data() + done, static_cast<std::size_t>(n - done));
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) problem = std::string("writing failed: ") + (w < 0 ? std::strerror(errno) : "nothing could be written");
            else done += w;
        }
        if (!problem.empty()) break;
    }
    ::close(in);
    if (::close(o) != 0 && problem.empty()) problem = std::string("writing failed: ") + std::strerror(errno);
    if (!problem.empty()) throw Error(problem, to.string());
    ::chmod(out.path().c_str(), 0644);
    out.commit();
}

// The page's template filled in one pass: a title holding "{{FACE}}" stays as it is.
std::string fillTemplate(const std::string& page, const std::map<std::string, std::string>& values) {
    std::string out;
    std::size_t at = 0;
    while (at < page.size()) {
        const auto open = page.find("{{", at);
        if (open == std::string::npos) break;
        const auto close = page.find("}}", open + 2);
        if (close == std::string::npos) break;
        const auto it = values.find(page.substr(open + 2, close - open - 2));
        out.append(page, at, open - at);
        if (it == values.end()) out.append(page, open, close + 2 - open);
        else out += it->second;
        at = close + 2;
    }
    out.append(page, at, std::string::npos);
    return out;
}

bool isUtf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (n == 0 || i + n > s.size()) return false;
        std::uint32_t code = n == 1 ? c : c & (0x7f >> n);
        for (std::size_t k = 1; k < n; ++k) {
            const auto d = static_cast<unsigned char>(s[i + k]);
            if ((d >> 6) != 2) return false;
            code = (code << 6) | (d & 0x3f);
        }
        // Overlong forms, surrogates and code points beyond Unicode are not UTF-8.
        if ((n == 2 && code < 0x80) || (n == 3 && code < 0x800) || (n == 4 && (code < 0x10000 || code > 0x10ffff)) || (code >= 0xd800 && code <= 0xdfff))
            return false;
        i += n;
    }
    return true;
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
// face/images/, decoded and written anew as PNG under a name of its own: only the picture
// travels, not whatever else the file held after it. The component is pointed there, so that
// the face saved into face/ names it relative to itself.
void gatherPictures(std::vector<ComponentPtr>& list, const fs::path& out, std::map<fs::path, fs::path>& copied,
                    std::set<std::string>& taken, std::vector<std::string>& provenance) {
    for (auto& c : list) {
        if (auto* kids = c->mutableChildren()) gatherPictures(*kids, out, copied, taken, provenance);
        const std::string& key = c->type().fileProperty;
        if (key.empty()) continue;
        const auto file = c->property(key);
        std::error_code ec;
        if (!file || file->empty() || !fs::is_regular_file(*file, ec)) continue; // the face's warning says so
        const fs::path from = fs::weakly_canonical(*file, ec);
        auto it = copied.find(from);
        if (it == copied.end()) {
            const std::string name = webName(from.stem().string()), ext = ".png";
            std::string candidate = name + ext;
            for (int n = 2; taken.count(candidate); ++n) candidate = name + "-" + std::to_string(n) + ext;
            taken.insert(candidate);
            const auto picture = RasterImage::load(from); // the face read it: it decodes
            const fs::path imagesDir = out / "face" / "images"; // not a link: checked before anything was written
            fs::create_directories(imagesDir);
            const fs::path to = inside(out, fs::path("face/images") / candidate);
            writeFileAtomically(to, picture->encodePng());
            provenance.push_back("face/images/" + candidate + ": the picture of " + from.string() + " (" + std::to_string(picture->width()) + "x" +
                                 std::to_string(picture->height()) + ", written anew as PNG)");
            it = copied.emplace(from, fs::absolute(to)).first;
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
            else if (!made.empty())
                std::cerr << "chartoon: warning: " << soundNamedBy(a->motion) << ": it was made to " << made.string() << ", which is not there; the page is silent\n";
        }
        if (!sound.empty() && a->motion.empty()) throw UserError("--audio plays along an animation: give MOTION too");
        // Only a sound goes into the site as its sound: an animation may name any file
        // (/etc/passwd, ../secret/id_rsa), and `validate` judges it the same way.
        std::string soundFile;
        if (!sound.empty()) {
            const auto heard = player::checkSound(sound);
            if (!heard.problem.empty()) {
                if (!a->audio.empty()) throw Error(heard.problem + "; --audio takes a sound", sound.string());
                throw Error(heard.problem + " (" + soundNamedBy(a->motion) + " names it as its sound); export-web copies only a sound", sound.string());
            }
            // Named for what it is, not for what its name says: a sound called index.html,
            // chartoon-player.js or face must not take the place of the page's own files.
            soundFile = webName(sound.stem().string()) + heard.extension;
        }
        if (!isUtf8(a->title)) throw UserError("--title is not UTF-8 text");

        // Folders the export fills that are links are refused before anything is written.
        for (const char* folder : {"face", "face/images"}) {
            const fs::path at = out / folder;
            // What the folder holds is no mistake of the command line's: exit 1, not 2.
            if (fs::is_symlink(fs::symlink_status(at, ec)))
                throw Error("is a link (to " + fs::read_symlink(at, ec).string() + "): export-web writes only inside its folder; remove the link", at.string());
            if (fs::exists(fs::symlink_status(at, ec)) && !fs::is_directory(fs::symlink_status(at, ec)))
                throw Error("is a file where export-web puts a folder; move it away", at.string());
        }
        fs::create_directories(out, ec);
        if (ec) throw UserError("cannot make the folder " + out.string() + ": " + ec.message());
        for (const char* f : playerFiles)
            if (std::string(f) != "index.html") copyAtomically(player / f, inside(out, f));

        std::map<fs::path, fs::path> copied;
        std::set<std::string> taken;
        std::vector<std::string> provenance;
        gatherPictures(face.mutableComponents(), out, copied, taken, provenance);
        face.bind();
        fs::create_directories(out / "face");
        saveFace(face, inside(out, fs::path("face") / (name + ".ctface")));
        if (motion) {
            if (motion->frames) saveMovieScript(*motion->frames, inside(out, motionFile));
            else saveAnimation(motion->animation, inside(out, motionFile));
        }
        if (!sound.empty()) {
            copyAtomically(sound, inside(out, soundFile));
            provenance.push_back(soundFile + ": a copy of " + fs::absolute(sound).lexically_normal().string());
        }

        const double aspect = face.height > 0 ? face.width / face.height : 1;
        const std::string page = readInputFile(player / "index.html", limits::documentBytes, "web page");
        writeFileAtomically(inside(out, "index.html"),
                            fillTemplate(page, {{"TITLE", htmlEscape(a->title.empty() ? (face.name.empty() ? name : face.name) : a->title)},
                                                {"FACE", "face/" + name + ".ctface"},
                                                {"MOTION", (motion ? "animation=\"" + motionFile + "\"" : std::string()) +
                                                               (sound.empty() ? std::string() : " audio=\"" + soundFile + "\"")},
                                                {"WIDTH", formatNumber(std::round(std::min(face.width, 1200.0)))},
                                                {"ASPECT", formatNumber(std::round(aspect * 10000) / 10000)}}));

        std::cout << "wrote " << out.string() << "/: index.html, the web player, face/" << name << ".ctface";
        if (!copied.empty()) std::cout << " with " << copied.size() << (copied.size() == 1 ? " picture" : " pictures");
        if (motion) std::cout << ", " << motionFile;
        if (!sound.empty()) std::cout << (a->audio.empty() ? " with its sound, " : " with the sound ") << soundFile;
        std::cout << "\n";
        // Where each file that did not come from the web build or the face itself came from.
        for (const auto& p : provenance) std::cout << "  " << p << "\n";
        std::cout << "serve the folder from any web server, e.g. `python3 -m http.server -d " << out.string() << "`, and open index.html\n";
        return 0;
    };
}

} // namespace chartoon::cli
