// chartoon lipsync FACE LABELS -o OUT.ctanim: a lip-sync file's mouth shapes as the face's
// mouth motion, merged into an animation when asked (docs/lipsync.md).
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/animation_file.hpp>
#include <chartoon/core/lipsync.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/viseme_map.hpp>
#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/speech/sound_lipsync.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>

namespace chartoon::cli {

namespace fs = std::filesystem;

namespace {

// The "mouth" track of shapes the lip-sync importers make, or none.
const LabelTrack* mouthTrack(const std::vector<LabelTrack>& tracks) {
    for (const auto& t : tracks)
        if (t.name == "mouth" && !t.labels.empty()) return &t;
    return nullptr;
}

} // namespace

Action addLipsyncCommand(CLI::App& app) {
    struct Args {
        std::string face, labels, output, audio, merge, visemes, map, prefix, name, transcript, transcriptFile, compare;
        double blend = 0.1, intensity = 1;
        bool transcriptGiven = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("lipsync", "Turn a lip-sync file's mouth shapes (Rhubarb, Papagayo, Audacity labels), or speech itself (WAV, OGG, FLAC), into a face's mouth motion");
    cmd->add_option("FACE", a->face, "The face (.ctface) or its profile (.ctprofile)")->required()->check(CLI::ExistingFile);
    cmd->add_option("LABELS", a->labels, "A lip-sync file: Rhubarb's TSV, XML or JSON, a Papagayo .pgo, Audacity labels of shapes or phonemes; or the speech (.wav, .ogg, .flac, .aiff), its phonemes recognised (about three times as long as the speech takes)")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", a->output, "The .ctanim to write (with the label tracks and the sound)")->required();
    cmd->add_option("--audio", a->audio, "The sound the labels are of, kept in the animation for playing and exporting")->check(CLI::ExistingFile);
    cmd->add_option("--merge", a->merge, "An animation (.ctanim) to speak in: its mouth channels follow the speech while it lasts, the rest of it kept")->check(CLI::ExistingFile);
    cmd->add_option("--visemes", a->visemes, "The folder of the nine mouth shapes, A.ctexpr … H.ctexpr and X.ctexpr (default: the repertoire's)");
    cmd->add_option("--map", a->map, "A .ctmap of the shapes' channels (viseme.A … viseme.X) onto the face's own parameters, for a mouth not built like the repertoire's: each shape's pose is the map's value while its channel is 1")->check(CLI::ExistingFile);
    cmd->add_option("--prefix", a->prefix, "Only the mouth under this prefix (default: every mouth the shapes fit)");
    cmd->add_option("--blend", a->blend, "Seconds a shape takes to become the next, 0 to 1 (default 0.1)");
    cmd->add_option("--intensity", a->intensity, "0 to 1 (default 1)");
    cmd->add_option("--name", a->name, "The animation's name");
    cmd->add_option("--transcript", a->transcript, "For speech: the words spoken, to align the phonemes to (English)")->each([a](const std::string&) { a->transcriptGiven = true; });
    cmd->add_option("--transcript-file", a->transcriptFile, "For speech: a text file of the words spoken")->check(CLI::ExistingFile);
    cmd->add_option("--compare", a->compare, "A lip-sync file of the same speech: say how much of the time the two show the same mouth shape")->check(CLI::ExistingFile);
    return [a] {
        if (fs::path(a->output).extension() != ".ctanim") throw UserError("lipsync writes an animation (.ctanim), not '" + a->output + "'");
        if (!(a->blend >= 0 && a->blend <= 1)) throw UserError("--blend is 0 to 1 s");
        if (!(a->intensity >= 0 && a->intensity <= 1)) throw UserError("--intensity is from 0 to 1");
        if (!a->merge.empty() && fs::path(a->merge).extension() != ".ctanim") throw UserError("--merge takes an animation (.ctanim), not '" + a->merge + "'");
        if (!a->transcript.empty() && !a->transcriptFile.empty()) throw UserError("--transcript and --transcript-file are two ways to say one thing: give one");
        if (a->transcriptGiven && a->transcript.find_first_not_of(" \t\r\n") == std::string::npos && a->transcriptFile.empty())
            throw UserError("--transcript is empty: give the words spoken, or leave it out to recognise them freely");
        // What to compare with is read first: a mistake there should not cost a recognition.
        const LabelTrack* theirs = nullptr;
        ImportedData known;
        if (!a->compare.empty()) {
            known = registry().importFile(a->compare);
            theirs = mouthTrack(known.labels);
            if (!theirs) throw Error("no mouth shapes in it to compare with", a->compare);
        }
        if (!a->map.empty() && !a->visemes.empty()) throw UserError("--map and --visemes are two ways to give the mouth shapes: give one");
        if (!a->map.empty() && !a->prefix.empty())
            throw UserError("--prefix is for the repertoire's shapes, which fit a mouth under a prefix; a map names the face's parameters itself");
        const Profile profile = loadProfileOf(a->face);
        Diagnostics warnings;
        core::VisemeSet shapes;
        if (!a->map.empty()) {
            shapes = core::visemesFromMap(mapping::loadMap(a->map, &warnings), profile, &warnings);
        } else {
            const fs::path visemes = a->visemes.empty() ? core::PartLibrary::bundledRepertoire() / "expressions/mouths/visemes" : fs::path(a->visemes);
            shapes = core::loadVisemes(visemes);
        }

        std::string ext = fs::path(a->labels).extension().string();
        for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        const bool sound = ext == ".wav" || ext == ".ogg" || ext == ".oga" || ext == ".flac" || ext == ".aiff" || ext == ".aif";
        if (!sound && (!a->transcript.empty() || !a->transcriptFile.empty()))
            throw UserError("--transcript is for speech (a .wav, .ogg or .flac): a lip-sync file has its shapes already");
        ImportedData in;
        double byLoudness = -1;
        if (sound) {
            speech::RecogniserOptions ro;
            ro.transcript = a->transcript;
            if (!a->transcriptFile.empty()) ro.transcript += " " + readInputFile(a->transcriptFile, 1 << 20, "transcript");
            speech::SoundLipsync heard = speech::lipsyncFromSound(a->labels, ro, &warnings);
            byLoudness = heard.loudnessShare;
            in.labels = {std::move(heard.phonemes), std::move(heard.mouth)};
            if (a->audio.empty()) a->audio = a->labels; // the speech is the sound
        } else {
            in = registry().importFile(a->labels, &warnings);
        }
        const LabelTrack* mouth = mouthTrack(in.labels);
        if (!mouth)
            throw Error(sound ? "no speech heard in it" : "no mouth shapes in it: a lip-sync file of shapes (A–H, X) or of phonemes (Preston Blair's, CMU's) is needed",
                        a->labels);

        core::LipsyncOptions o;
        o.blend = a->blend;
        o.intensity = a->intensity;
        o.prefix = a->prefix;
        const Animation motion = core::lipsync(mouth->labels, shapes, profile, o, &warnings);

        AnimationFile out;
        if (!a->merge.empty()) out = loadAnimationFile(a->merge, &warnings);
        const auto [from, to] = core::speechSpan(mouth->labels, a->blend);
        if (from <= to) out.animation = core::mergeChannels(out.animation, motion, from, to);
        if (!a->name.empty()) out.animation.name = a->name;
        else if (out.animation.name.empty()) out.animation.name = fs::path(a->labels).stem().string();
        // The lip-sync file's tracks (mouth, words, phrases…) beside the animation's own. A
        // track of the animation's of the same name is the user's work: the same labels are kept
        // once; other labels are kept under a name of their own ("words (before)"), said.
        for (const auto& t : in.labels) {
            auto same = std::find_if(out.labels.begin(), out.labels.end(), [&](const LabelTrack& x) { return x.name == t.name; });
            if (same == out.labels.end()) {
                out.labels.push_back(t);
                continue;
            }
            if (same->labels == t.labels) continue;
            std::string kept = t.name + " (before)";
            for (int n = 2; std::any_of(out.labels.begin(), out.labels.end(), [&](const LabelTrack& x) { return x.name == kept; }); ++n)
                kept = t.name + " (before " + std::to_string(n) + ")";
            warnings.warn(Error("its label track '" + t.name + "' is kept as '" + kept + "': the lip-sync's own '" + t.name + "' takes its name", a->merge));
            same->name = kept;
            out.labels.push_back(t);
        }
        if (!a->audio.empty()) out.audio = fs::absolute(a->audio);
        for (const auto& w : warnings.warnings()) std::cerr << "chartoon: warning: " << w.what() << "\n";
        saveAnimationFile(out, a->output);
        std::cout << "wrote " << a->output << ": " << mouth->labels.size() << " mouth shapes on " << motion.channels.size()
                  << (motion.channels.size() == 1 ? " channel, " : " channels, ") << formatNumber(std::round(out.animation.duration() * 1000) / 1000)
                  << " s";
        if (byLoudness >= 0) std::cout << " (" << formatNumber(std::round(byLoudness * 1000) / 10) << "% of the time by loudness, where no phoneme was heard)";
        std::cout << "\n";
        if (theirs) {
            double end = 0;
            for (const auto* t : {theirs, mouth})
                for (const auto& l : t->labels) end = std::max(end, l.end);
            std::cout << "the same mouth shape as " << a->compare << " for " << formatNumber(std::round(core::shapeAgreement(mouth->labels, theirs->labels, end) * 1000) / 10)
                      << "% of " << formatNumber(std::round(end * 1000) / 1000) << " s, the same group of shapes (closed, B, open, rounded, G/H) for "
                      << formatNumber(std::round(core::shapeAgreement(mouth->labels, theirs->labels, end, true) * 1000) / 10) << "%\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
