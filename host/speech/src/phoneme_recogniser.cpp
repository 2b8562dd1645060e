#include <chartoon/speech/phoneme_recogniser.hpp>

#include <chartoon/error.hpp>

#include <pocketsphinx.h>

#include <cctype>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace chartoon::speech {

namespace fs = std::filesystem;

namespace {

// PocketSphinx counts in frames of 10 ms.
// PocketSphinx's frames: 100 a second. Times are frames divided by it, the double nearest the
// decimal (47 / 100 is 0.47; 47 × 0.01 would be saved as 0.47000000000000003).
constexpr double framesPerSecond = 100;

struct Config {
    cmd_ln_t* c = nullptr;
    ~Config() {
        if (c) cmd_ln_free_r(c);
    }
};
struct Decoder {
    ps_decoder_t* d = nullptr;
    ~Decoder() {
        if (d) ps_free(d);
    }
};

std::vector<Label> segments(ps_decoder_t* ps, bool phoneWords) {
    std::vector<Label> out;
    for (ps_seg_t* seg = ps_seg_iter(ps); seg; seg = ps_seg_next(seg)) {
        int sf = 0, ef = 0;
        ps_seg_frames(seg, &sf, &ef);
        std::string w = ps_seg_word(seg);
        // Fillers (<sil>, [NOISE], +BREATH+) and silences are silence.
        if (w.empty() || w[0] == '<' || w[0] == '[' || w[0] == '+' || w == "SIL") w = "SIL";
        else if (phoneWords && w.rfind("ph_", 0) == 0) w = w.substr(3);
        for (auto& ch : w) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        out.push_back({sf / framesPerSecond, (ef + 1) / framesPerSecond, w});
    }
    return out;
}

bool decode(ps_decoder_t* ps, const Speech& s) {
    if (ps_start_utt(ps) < 0) return false;
    ps_process_raw(ps, s.samples.data(), s.samples.size(), FALSE, TRUE);
    return ps_end_utt(ps) >= 0;
}

// The dictionary's first pronunciation of each word the transcript says, in order.
std::vector<std::vector<std::string>> pronunciations(const fs::path& dict, const std::string& transcript, std::vector<std::string>& unknown) {
    std::vector<std::string> words;
    std::string w;
    for (char ch : transcript + " ") {
        if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '\'') w += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        else if (!w.empty()) {
            words.push_back(w);
            w.clear();
        }
    }
    std::map<std::string, std::vector<std::string>> wanted;
    for (const auto& x : words) wanted[x];
    std::ifstream in(dict);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string word;
        ls >> word;
        auto it = wanted.find(word);
        if (it == wanted.end() || !it->second.empty()) continue; // "word(2)" is another entry, never matched
        std::string ph;
        while (ls >> ph) it->second.push_back(ph);
    }
    std::vector<std::vector<std::string>> out;
    for (const auto& x : words) {
        if (wanted[x].empty()) unknown.push_back(x);
        else out.push_back(wanted[x]);
    }
    return out;
}

} // namespace

std::vector<Label> recognisePhonemes(const Speech& speech, const RecogniserOptions& o, Diagnostics* warnings) {
    const fs::path model = o.model.empty() ? fs::path(CHARTOON_POCKETSPHINX_MODEL) : o.model;
    const fs::path hmm = model / "en-us", phoneLm = model / "en-us-phone.lm.bin", dict = model / "cmudict-en-us.dict";
    for (const auto& p : {hmm, phoneLm, dict}) {
        std::error_code ec;
        if (!fs::exists(p, ec))
            throw Error("the speech recogniser's model is not there (Debian's pocketsphinx-en-us installs it)", p.string());
    }
    if (speech.samples.empty()) return {};

    if (!o.transcript.empty()) {
        // Aligned to the transcript: every phoneme a word of its own (ph_aa), the grammar the
        // transcript's phonemes in order with a silence allowed between words.
        std::vector<std::string> unknown;
        const auto words = pronunciations(dict, o.transcript, unknown);
        if (warnings && !unknown.empty()) {
            std::string u;
            for (const auto& x : unknown) u += (u.empty() ? "" : ", ") + x;
            warnings->warn(Error("the dictionary does not know " + u + ": left out of the alignment"));
        }
        if (!words.empty()) {
            Config config;
            config.c = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", dict.c_str(), "-logfn", "/dev/null", "-bestpath", "no", "-beam", "1e-80", "-pbeam", "1e-80", "-wbeam", "1e-60", nullptr);
            Decoder dec;
            if (config.c) dec.d = ps_init(config.c);
            if (!dec.d) throw Error("the speech recogniser does not start with its model", model.string());
            std::string grammar = "#JSGF V1.0;\ngrammar transcript;\npublic <speech> = [ <sil> ]";
            std::map<std::string, bool> added;
            for (const auto& w : words) {
                for (const auto& ph : w) {
                    std::string id = "ph_" + ph;
                    for (auto& ch : id) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
                    if (!added[id]) {
                        ps_add_word(dec.d, id.c_str(), ph.c_str(), FALSE);
                        added[id] = true;
                    }
                    grammar += " " + id;
                }
                grammar += " [ <sil> ]";
            }
            grammar += ";\n<sil> = sil_;\n";
            ps_add_word(dec.d, "sil_", "SIL", TRUE);
            if (ps_set_jsgf_string(dec.d, "transcript", grammar.c_str()) == 0 && ps_set_search(dec.d, "transcript") == 0 && decode(dec.d, speech)) {
                auto out = segments(dec.d, true);
                for (auto& l : out)
                    if (l.text == "SIL_") l.text = "SIL";
                if (!out.empty()) return out;
            }
            if (warnings) warnings->warn(Error("the transcript could not be aligned to the sound: its phonemes are recognised freely"));
        }
    }

    Config config;
    config.c = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-allphone", phoneLm.c_str(), "-logfn", "/dev/null", "-backtrace", "no",
                           "-beam", "1e-20", "-pbeam", "1e-20", "-lw", "2.0", nullptr);
    Decoder dec;
    if (config.c) dec.d = ps_init(config.c);
    if (!dec.d) throw Error("the speech recogniser does not start with its model", model.string());
    if (!decode(dec.d, speech)) throw Error("the speech recogniser could not decode the sound");
    return segments(dec.d, false);
}

} // namespace chartoon::speech
