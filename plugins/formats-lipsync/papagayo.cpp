#include "papagayo.hpp"
#include "mouth_cues.hpp"
#include <chartoon/phoneme_shapes.hpp>

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <sstream>

namespace chartoon::formats {
namespace {

// Counts in a document are bounded only loosely: each counted item takes a line, so a count
// larger than the file runs into its end, which is reported where it happens.
constexpr long countLimit = 10'000'000;

// The document's lines, trimmed (its tabs only show the nesting), read in order.
class Lines {
public:
    Lines(const std::string& text, std::string file) : file_(std::move(file)) {
        std::istringstream in(text);
        for (std::string l; std::getline(in, l);) {
            const auto b = l.find_first_not_of(" \t\r");
            const auto e = l.find_last_not_of(" \t\r");
            lines_.push_back(b == std::string::npos ? std::string() : l.substr(b, e - b + 1));
        }
    }
    int line() const { return static_cast<int>(at_); } // of the last line read, from 1
    std::size_t left() const { return lines_.size() - at_; }
    const std::string& next(const std::string& what) {
        if (at_ >= lines_.size()) throw Error("the document ends where " + what + " should be", file_, static_cast<int>(lines_.size()));
        return lines_[at_++];
    }
    long integer(const std::string& what, long lo, long hi) {
        const std::string& s = next(what);
        const auto v = parseNumber(s);
        if (!v || std::floor(*v) != *v) fail(what + " should be a whole number, not '" + s + "'");
        if (*v < static_cast<double>(lo) || *v > static_cast<double>(hi))
            fail(what + " " + s + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
        return static_cast<long>(*v);
    }
    [[noreturn]] void fail(const std::string& message) const { throw Error(message, file_, line()); }
    const std::string& file() const { return file_; }

private:
    std::string file_;
    std::vector<std::string> lines_;
    std::size_t at_ = 0;
};

struct Phoneme {
    long frame;
    std::string name;
    int line;
};
struct Word {
    std::string text;
    long start, end; // frames, both inclusive
    std::vector<Phoneme> phonemes;
    int line;
};
struct Voice {
    std::string name;
    std::vector<Label> phrases;
    std::vector<Word> words;
};

// Whole numbers on a word line: "treasury 19 33 6".
std::vector<std::string> splitWords(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

long wordNumber(Lines& in, const std::string& token, const std::string& what, long lo, long hi) {
    const auto v = parseNumber(token);
    if (!v || std::floor(*v) != *v || *v < static_cast<double>(lo) || *v > static_cast<double>(hi))
        in.fail(what + " should be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", not '" + token + "'");
    return static_cast<long>(*v);
}

Voice readVoice(Lines& in, long lastFrame) {
    Voice v;
    v.name = in.next("a voice's name");
    (void)in.next("the voice's text");
    const long phrases = in.integer("the number of phrases", 0, countLimit);
    for (long p = 0; p < phrases; ++p) {
        Label phrase;
        phrase.text = in.next("a phrase's text");
        const long start = in.integer("the phrase's first frame", 0, lastFrame);
        const long end = in.integer("the phrase's last frame", start, lastFrame);
        phrase.start = static_cast<double>(start);
        phrase.end = static_cast<double>(end + 1);
        v.phrases.push_back(phrase);
        const long words = in.integer("the number of words", 0, countLimit);
        for (long w = 0; w < words; ++w) {
            const auto parts = splitWords(in.next("a word"));
            if (parts.size() != 4) in.fail("a word line is the word, its first and last frames and its number of phonemes, like 'term 9 18 3'");
            Word word{parts[0], 0, 0, {}, in.line()};
            word.start = wordNumber(in, parts[1], "the word's first frame", 0, lastFrame);
            word.end = wordNumber(in, parts[2], "the word's last frame", word.start, lastFrame);
            if (!v.words.empty() && word.start <= v.words.back().end)
                in.fail("'" + word.text + "' starts at frame " + std::to_string(word.start) + ", before '" + v.words.back().text +
                        "' ends (frame " + std::to_string(v.words.back().end) + ")");
            const long count = wordNumber(in, parts[3], "the number of phonemes", 0, countLimit);
            for (long i = 0; i < count; ++i) {
                const auto ph = splitWords(in.next("a phoneme"));
                if (ph.size() != 2) in.fail("a phoneme line is a frame and a phoneme, like '12 E'");
                Phoneme x{wordNumber(in, ph[0], "the phoneme's frame", word.start, word.end), ph[1], in.line()};
                if (!word.phonemes.empty() && x.frame < word.phonemes.back().frame)
                    in.fail("the phoneme at frame " + std::to_string(x.frame) + " comes after one at frame " + std::to_string(word.phonemes.back().frame));
                word.phonemes.push_back(std::move(x));
            }
            v.words.push_back(std::move(word));
        }
    }
    return v;
}

ImportedData toData(const std::vector<Voice>& voices, double fps, long duration, const std::string& file) {
    // Mouth shapes of the first voice: each phoneme until the next of its word, the last until
    // its word ends, rest between words.
    std::vector<std::string> names;
    for (const auto& w : voices.front().words)
        for (const auto& p : w.phonemes) names.push_back(p.name);
    const PhonemeSet set = guessPhonemeSet(names);
    std::vector<MouthCue> cues;
    auto addCue = [&](double start, double end, std::string shape, int line) {
        if (!cues.empty() && cues.back().end < start) cues.push_back({cues.back().end, start, "X", line});
        cues.push_back({start, end, std::move(shape), line});
    };
    for (const auto& w : voices.front().words) {
        for (std::size_t i = 0; i < w.phonemes.size(); ++i) {
            const auto& p = w.phonemes[i];
            const auto shape = shapeOfPhoneme(p.name, set);
            if (!shape) throw Error("'" + p.name + "' is not a phoneme of Papagayo's sets (Preston Blair, CMU, Rhubarb)", file, p.line);
            const long endFrame = i + 1 < w.phonemes.size() ? w.phonemes[i + 1].frame : w.end + 1;
            if (cues.empty() && p.frame > 0) cues.push_back({0, static_cast<double>(p.frame) / fps, "X", p.line});
            addCue(static_cast<double>(p.frame) / fps, static_cast<double>(endFrame) / fps, *shape, p.line);
        }
    }
    const double end = static_cast<double>(duration) / fps;
    if (cues.empty()) cues.push_back({0, end, "X", 0});
    else if (cues.back().end < end) cues.push_back({cues.back().end, end, "X", 0});
    ImportedData d = mouthCuesToData(std::move(cues), file);
    d.rate = fps;

    for (std::size_t v = 0; v < voices.size(); ++v) {
        const std::string prefix = v == 0 ? "" : voices[v].name + "/";
        LabelTrack phrases{prefix + "phrases", {}}, words{prefix + "words", {}}, phonemes{prefix + "phonemes", {}};
        for (auto p : voices[v].phrases) {
            p.start /= fps;
            p.end /= fps;
            phrases.labels.push_back(p);
        }
        for (const auto& w : voices[v].words) {
            words.labels.push_back({static_cast<double>(w.start) / fps, static_cast<double>(w.end + 1) / fps, w.text});
            for (std::size_t i = 0; i < w.phonemes.size(); ++i) {
                const long endFrame = i + 1 < w.phonemes.size() ? w.phonemes[i + 1].frame : w.end + 1;
                phonemes.labels.push_back({static_cast<double>(w.phonemes[i].frame) / fps, static_cast<double>(endFrame) / fps, w.phonemes[i].name});
            }
        }
        d.labels.push_back(std::move(phrases));
        d.labels.push_back(std::move(words));
        d.labels.push_back(std::move(phonemes));
    }
    return d;
}

} // namespace

ImporterType papagayoImporter() {
    ImporterType t;
    t.id = "papagayo.pgo";
    t.displayName = "Papagayo lip-sync document";
    t.extensions = {".pgo"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) { return head.substr(0, 15) == "lipsync version"; };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        const std::string name = file.string();
        Lines in(readInputFile(file, limits::documentBytes, "Papagayo document"), name);
        const std::string& header = in.next("the header");
        if (header.rfind("lipsync version", 0) != 0) in.fail("a Papagayo document starts with 'lipsync version 1'");
        (void)in.next("the sound file");
        const long fps = in.integer("the frame rate", 1, static_cast<long>(limits::frameRate));
        const long lastAllowed = static_cast<long>(limits::duration * static_cast<double>(fps));
        const long duration = in.integer("the sound's length in frames", 0, lastAllowed);
        const long voiceCount = in.integer("the number of voices", 1, countLimit);
        std::vector<Voice> voices;
        for (long v = 0; v < voiceCount; ++v) voices.push_back(readVoice(in, lastAllowed));
        if (voices.size() > 1 && warnings)
            warnings->warn(Error(std::to_string(voices.size()) + " voices: the first ('" + voices.front().name +
                                     "') gives the mouth channels, the others only their label tracks",
                                 name));
        long end = duration;
        for (const auto& v : voices)
            if (!v.words.empty()) end = std::max(end, v.words.back().end + 1);
        return toData(voices, static_cast<double>(fps), end, name);
    };
    return t;
}

} // namespace chartoon::formats
