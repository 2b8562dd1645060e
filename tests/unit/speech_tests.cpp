// Lip-sync from the sound alone: phonemes into mouth shapes and loudness where none was heard,
// worked out by hand; and the real recogniser on speech synthesised by espeak-ng, whose own
// phoneme timings are the expected answer, and on the Papagayo example against its hand-made
// labels. The agreement figures are printed for the record.
#include "test_support.hpp"

#include <chartoon/core/lipsync.hpp>
#include <chartoon/error.hpp>
#include <chartoon/speech/sound_lipsync.hpp>

#include <catch2/catch.hpp>

#include <fstream>

#include <espeak-ng/speak_lib.h>
#include <sndfile.h>

#include <cstring>
#include <iostream>
#include <map>

using namespace chartoon;
using namespace chartoon::speech;
namespace fs = std::filesystem;

namespace {

// eSpeak's English phonemes as Rhubarb's shapes, by the CMU phoneme each one is (the same
// choices as the lip-sync importers make for CMU's: docs/mapping.md).
const std::map<std::string, std::string> espeakShapes = {
    {"a", "C"}, {"a#", "C"}, {"A:", "D"}, {"A@", "D"}, {"aa", "D"}, {"aI", "D"}, {"aI@", "D"}, {"aI3", "D"}, {"aU", "D"}, {"aU@", "D"},
    {"@", "C"}, {"@-", "C"}, {"@2", "C"}, {"@5", "C"}, {"V", "C"}, {"3", "E"}, {"3:", "E"}, {"@L", "H"},
    {"e", "C"}, {"E", "C"}, {"e@", "C"}, {"eI", "C"}, {"i", "B"}, {"i:", "B"}, {"I", "B"}, {"I#", "B"}, {"I2", "B"}, {"i@", "B"}, {"i@3", "B"},
    {"0", "E"}, {"O", "E"}, {"O:", "E"}, {"O@", "E"}, {"0@", "E"}, {"oU", "F"}, {"OI", "E"}, {"u:", "F"}, {"U", "F"}, {"U@", "F"},
    {"p", "A"}, {"b", "A"}, {"m", "A"}, {"f", "G"}, {"v", "G"}, {"T", "B"}, {"D", "B"}, {"s", "B"}, {"z", "B"}, {"S", "B"}, {"Z", "B"},
    {"tS", "B"}, {"dZ", "B"}, {"t", "B"}, {"d", "B"}, {"n", "B"}, {"n-", "B"}, {"k", "B"}, {"g", "B"}, {"N", "B"}, {"h", "C"}, {"j", "B"},
    {"r", "B"}, {"r-", "B"}, {"l", "H"}, {"l/", "H"}, {"w", "F"}, {"t#", "B"}, {"?", "B"}};

struct Synthesised {
    std::vector<Label> shapes;
    double duration = 0;
};

std::vector<short> pcm;
std::vector<std::pair<int, std::string>> events;

int collect(short* wav, int n, espeak_EVENT* ev) {
    if (wav && n > 0) pcm.insert(pcm.end(), wav, wav + n);
    for (; ev && ev->type != espeakEVENT_LIST_TERMINATED; ++ev)
        if (ev->type == espeakEVENT_PHONEME) events.emplace_back(ev->audio_position, ev->id.string);
    return 0;
}

// Speaks the text into a WAV and says which shape its phonemes show when.
Synthesised speak(const std::string& text, const fs::path& wav) {
    static const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
    REQUIRE(rate > 0);
    espeak_SetSynthCallback(collect);
    REQUIRE(espeak_SetVoiceByName("en-us") == EE_OK);
    pcm.clear();
    events.clear();
    REQUIRE(espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_AUTO, nullptr, nullptr) == EE_OK);
    espeak_Synchronize();
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = 1;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(wav.c_str(), SFM_WRITE, &info);
    REQUIRE(f);
    sf_writef_short(f, pcm.data(), static_cast<sf_count_t>(pcm.size()));
    sf_close(f);
    Synthesised out;
    out.duration = static_cast<double>(pcm.size()) / rate;
    for (std::size_t i = 0; i < events.size(); ++i) {
        const double start = events[i].first / 1000.0, end = i + 1 < events.size() ? events[i + 1].first / 1000.0 : out.duration;
        const std::string& ph = events[i].second;
        std::string shape = "X";
        if (ph.empty() || ph[0] != '_') {
            const auto it = espeakShapes.find(ph);
            INFO("eSpeak's phoneme " << ph << " has no shape in the test's table");
            REQUIRE(it != espeakShapes.end());
            shape = it->second;
        }
        if (end > start) out.shapes.push_back({start, end, shape});
    }
    return out;
}

} // namespace

TEST_CASE("speech: phonemes become mouth shapes, and silence that sounds opens the mouth by its loudness") {
    // Silence, HH (C) and AA (D) heard, then silence of which the first 80 ms is loud.
    const std::vector<Label> heard{{0, 0.2, "SIL"}, {0.2, 0.3, "HH"}, {0.3, 0.5, "AA"}, {0.5, 0.7, "SIL"}};
    std::vector<double> level(18, 0.0); // 40 ms windows to 0.72 s
    level[5] = level[6] = level[7] = 0.2; // 0.2–0.32 s, within the phonemes: ignored
    level[12] = level[13] = 0.2;          // 0.48–0.56 s: 0.5–0.56 is in the silence
    level[14] = 0.05;                     // 0.56–0.6: a quarter of the loudest (under 35 %), quiet speech: B
    const SoundLipsync s = shapesOf(heard, level, 0.04, 0.7);
    CHECK(s.mouth.labels == std::vector<Label>{{0, 0.2, "X"}, {0.2, 0.3, "C"}, {0.3, 0.56, "D"}, {0.56, 0.6, "B"}, {0.6, 0.7, "X"}});
    CHECK(s.phonemes.labels == std::vector<Label>{{0.2, 0.3, "HH"}, {0.3, 0.5, "AA"}});
    CHECK(s.loudnessShare == Approx(0.1 / 0.7));
}

TEST_CASE("speech: a short pause within speech takes the shape of what follows; a long one rests") {
    // AA (D), a 0.1 s pause, P (A), a 0.3 s pause, IY (B); all quiet outside the phonemes.
    const std::vector<Label> heard{{0, 0.1, "AA"}, {0.1, 0.2, "SIL"}, {0.2, 0.3, "P"}, {0.3, 0.6, "SIL"}, {0.6, 0.7, "IY"}};
    const std::vector<double> level(18, 0.0);
    const SoundLipsync s = shapesOf(heard, level, 0.04, 0.7);
    // The short pause is P's closure: the lips already meet (A from 0.1 s); the long one rests.
    CHECK(s.mouth.labels == std::vector<Label>{{0, 0.1, "D"}, {0.1, 0.3, "A"}, {0.3, 0.6, "X"}, {0.6, 0.7, "B"}});
    // A pause before anything is heard, or at the end, is rest whatever its length.
    const SoundLipsync edges = shapesOf({{0, 0.1, "SIL"}, {0.1, 0.2, "AA"}, {0.2, 0.3, "SIL"}}, level, 0.04, 0.3);
    CHECK(edges.mouth.labels == std::vector<Label>{{0, 0.1, "X"}, {0.1, 0.2, "D"}, {0.2, 0.3, "X"}});
}

TEST_CASE("speech: docs/lipsync.md gives the loudness thresholds the code uses") {
    // Each figure of the doc's sentence, made from the constants the code decides by.
    std::ifstream in(std::filesystem::path(CHARTOON_SOURCE_DIR) / "docs/lipsync.md");
    std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::replace(doc.begin(), doc.end(), '\n', ' ');
    auto percent = [](double share) { return std::to_string(static_cast<int>(std::lround(share * 100))) + " %"; };
    const std::string sentence = "up to " + percent(loudnessB) + " of that is B, up to " + percent(loudnessC) + " C, more D; quieter than " +
                                 percent(speechLoudness) + " of full scale, or " + percent(restLoudness) + " of the loud parts, is rest.";
    CHECK_THAT(doc, Catch::Contains(sentence));
    // And the code decides by them: just under and just over each threshold.
    const double loud = 0.5;
    std::vector<double> level(20, loud); // the loud parts: their 95th percentile is 0.5
    const double below[] = {restLoudness, loudnessB, loudnessC};
    const char* under[] = {"X", "B", "C"};
    const char* over[] = {"B", "C", "D"};
    for (int k = 0; k < 3; ++k) {
        level[0] = loud * (below[k] - 0.01);
        level[1] = loud * (below[k] + 0.01);
        const SoundLipsync s = shapesOf({}, level, 0.04, 0.08);
        REQUIRE(s.mouth.labels.size() == 2);
        CHECK(s.mouth.labels[0].text == under[k]);
        CHECK(s.mouth.labels[1].text == over[k]);
    }
}

TEST_CASE("speech: the agreement of two tracks of mouth shapes is the share of the time they show the same") {
    // Agree over 0–0.5 (A) and 1–2 (B); 0.5–1 is A against B. What neither covers is rest.
    CHECK(core::shapeAgreement({{0, 1, "A"}, {1, 2, "B"}}, {{0, 0.5, "A"}, {0.5, 2, "B"}}, 2) == Approx(0.75));
    CHECK(core::shapeAgreement({{0, 1, "A"}}, {{0, 1, "A"}, {1, 2, "X"}}, 2) == Approx(1));
    CHECK(core::shapeAgreement({}, {{0, 1, "D"}}, 4) == Approx(0.75));
    // By group: C for D is open either way, A for X closed; B for C is not.
    CHECK(core::shapeAgreement({{0, 1, "C"}, {1, 2, "A"}, {2, 3, "B"}}, {{0, 1, "D"}, {1, 2, "X"}, {2, 3, "C"}}, 3) == Approx(0));
    CHECK(core::shapeAgreement({{0, 1, "C"}, {1, 2, "A"}, {2, 3, "B"}}, {{0, 1, "D"}, {1, 2, "X"}, {2, 3, "C"}}, 3, true) == Approx(2.0 / 3));
    CHECK(core::shapeGroup("F") == core::shapeGroup("E"));
    CHECK(core::shapeGroup("H") == core::shapeGroup("G"));
}

TEST_CASE("speech: what cannot be heard is said, at its file") {
    CHECK_THROWS_WITH(readSpeech(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface"), Catch::Contains("default.ctface: cannot read the sound"));
    const fs::path wav = test::outputDir() / "speech-model.wav";
    (void)speak("Hello.", wav);
    RecogniserOptions o;
    o.model = test::outputDir() / "no-model";
    CHECK_THROWS_WITH(recognisePhonemes(readSpeech(wav), o), Catch::Contains("the speech recogniser's model is not there"));
}

TEST_CASE("speech: on speech synthesised by espeak-ng the recognised mouth shapes agree with espeak's own phonemes", "[slow]") {
    const std::vector<std::string> sentences = {
        "Hello there, how are you doing today?",
        "The quick brown fox jumps over the lazy dog.",
        "My mother bought five very fine apples at the market.",
    };
    double freeSum = 0, alignedSum = 0, restSum = 0, loudSum = 0, total = 0, freeGroupSum = 0, alignedGroupSum = 0;
    for (std::size_t i = 0; i < sentences.size(); ++i) {
        const fs::path wav = test::outputDir() / ("speech-" + std::to_string(i) + ".wav");
        const Synthesised said = speak(sentences[i], wav);
        const Speech speech = readSpeech(wav);
        CHECK(speech.duration() == Approx(said.duration).margin(0.01));
        const SoundLipsync free = lipsyncFromSound(wav, {});
        RecogniserOptions withText;
        withText.transcript = sentences[i];
        Diagnostics w;
        const SoundLipsync aligned = lipsyncFromSound(wav, withText, &w);
        CHECK(w.warnings().empty());
        // Baselines: the mouth always at rest, and the mouth by loudness alone.
        const SoundLipsync loud = shapesOf({}, loudness(speech, 0.04), 0.04, speech.duration());
        const double d = said.duration;
        const double a = core::shapeAgreement(free.mouth.labels, said.shapes, d), b = core::shapeAgreement(aligned.mouth.labels, said.shapes, d);
        const double r = core::shapeAgreement({}, said.shapes, d), l = core::shapeAgreement(loud.mouth.labels, said.shapes, d);
        const double ag = core::shapeAgreement(free.mouth.labels, said.shapes, d, true), bg = core::shapeAgreement(aligned.mouth.labels, said.shapes, d, true);
        std::cout << "speech agreement, \"" << sentences[i] << "\" (" << d << " s): recognised " << a << " (" << ag << " by group), aligned to the text " << b
                  << " (" << bg << " by group), rest only " << r << ", loudness only " << l << "\n";
        freeGroupSum += ag * d;
        alignedGroupSum += bg * d;
        freeSum += a * d;
        alignedSum += b * d;
        restSum += r * d;
        loudSum += l * d;
        total += d;
    }
    const double a = freeSum / total, b = alignedSum / total, r = restSum / total, l = loudSum / total;
    const double ag = freeGroupSum / total, bg = alignedGroupSum / total;
    std::cout << "speech agreement over " << total << " s: recognised " << a << " (" << ag << " by group), aligned " << b << " (" << bg
              << " by group), rest only " << r << ", loudness only " << l << "\n";
    // Both beat the baselines clearly; the figures are in docs/lipsync.md.
    CHECK(a > r + 0.15);
    CHECK(a > l + 0.15);
    CHECK(b > a);
    CHECK(a > 0.45);
    CHECK(b > 0.6);
}

TEST_CASE("speech: a transcript with punctuation and a one-letter word is aligned, not given up on", "[slow]") {
    // espeak-ng's "Hello, I am a cartoon face": alignment gave up on it and fell back to free
    // recognition.
    const std::string text = "Hello, I am a cartoon face";
    const fs::path wav = test::outputDir() / "speech-cartoon-face.wav";
    const Synthesised said = speak(text, wav);
    RecogniserOptions withText;
    withText.transcript = text;
    Diagnostics w;
    const SoundLipsync aligned = lipsyncFromSound(wav, withText, &w);
    for (const auto& x : w.warnings()) INFO(x.what());
    CHECK(w.warnings().empty());
    const SoundLipsync free = lipsyncFromSound(wav, {});
    const double a = core::shapeAgreement(free.mouth.labels, said.shapes, said.duration), b = core::shapeAgreement(aligned.mouth.labels, said.shapes, said.duration);
    std::cout << "speech agreement, \"" << text << "\": recognised " << a << ", aligned to the text " << b << "\n";
    CHECK(b > 0.5);
}

TEST_CASE("speech: on the Papagayo example the recognised mouth shapes agree with its hand-made labels", "[slow]") {
    const fs::path dir = fs::path(CHARTOON_REALDATA_DIR) / "papagayo-pgo";
    INFO("the real data must be there (CI has ../shared/realdata): " << dir);
    REQUIRE(fs::exists(dir / "example1.wav"));
    const ImportedData known = test::plugins().importFile(dir / "example1.pgo");
    const LabelTrack* theirs = nullptr;
    for (const auto& t : known.labels)
        if (t.name == "mouth") theirs = &t;
    REQUIRE(theirs);
    const double d = theirs->labels.back().end;
    const SoundLipsync free = lipsyncFromSound(dir / "example1.wav", {});
    RecogniserOptions withText;
    withText.transcript = "Short term treasury bills fell slightly.";
    const SoundLipsync aligned = lipsyncFromSound(dir / "example1.wav", withText);
    const double a = core::shapeAgreement(free.mouth.labels, theirs->labels, d), b = core::shapeAgreement(aligned.mouth.labels, theirs->labels, d);
    const double r = core::shapeAgreement({}, theirs->labels, d);
    const double ag = core::shapeAgreement(free.mouth.labels, theirs->labels, d, true), bg = core::shapeAgreement(aligned.mouth.labels, theirs->labels, d, true);
    std::cout << "speech agreement with example1.pgo (" << d << " s): recognised " << a << " (" << ag << " by group), aligned to its text " << b << " ("
              << bg << " by group), rest only " << r << "\n";
    CHECK(a > r + 0.1);
    CHECK(b > r + 0.1);
}

TEST_CASE("speech: agreement over long tracks is computed in one pass") {
    // 20,000 labels a track, offset by half a label: each half of every label agrees with a
    // shape of the same letter half of the time (A/B alternate), so exactly half agrees.
    std::vector<Label> a, b;
    for (int i = 0; i < 20000; ++i) {
        a.push_back({i * 0.1, (i + 1) * 0.1, i % 2 ? "B" : "A"});
        b.push_back({i * 0.1 + 0.05, (i + 1) * 0.1 + 0.05, i % 2 ? "B" : "A"});
    }
    CHECK(core::shapeAgreement(a, b, 2000) == Approx(0.5).margin(1e-3));
}
