#include <chartoon/speech/sound_lipsync.hpp>

#include <chartoon/phoneme_shapes.hpp>

#include <algorithm>
#include <cmath>

namespace chartoon::speech {

SoundLipsync shapesOf(const std::vector<Label>& phonemes, const std::vector<double>& level, double window, double duration) {
    SoundLipsync out;
    out.phonemes.name = "phonemes";
    out.mouth.name = "mouth";
    // Loudness relative to the sound's loud parts (its 95th percentile), so that a quiet
    // recording opens the mouth as a loud one does.
    std::vector<double> sorted = level;
    std::sort(sorted.begin(), sorted.end());
    const double loud = sorted.empty() ? 0 : std::max(sorted[static_cast<std::size_t>(0.95 * static_cast<double>(sorted.size() - 1))], 1e-6);
    auto byLoudness = [&](double from, double to) {
        for (double t = from; t < to - 1e-9;) {
            // The window t is in, allowing for t/window landing a hair below a whole number.
            const auto w = static_cast<std::size_t>(std::floor(t / window + 1e-9));
            const double next = std::min(to, (static_cast<double>(w) + 1) * window);
            if (!(next > t)) break; // to within a hair of t: nothing is left
            const double rms = w < level.size() ? level[w] : 0, r = rms / loud;
            std::string shape = "X";
            if (rms > speechLoudness && r > restLoudness) {
                shape = r < loudnessB ? "B" : r < loudnessC ? "C" : "D";
                out.loudnessShare += next - t;
            }
            out.mouth.labels.push_back({t, next, shape});
            t = next;
        }
    };
    double at = 0;
    // The phonemes heard, silence left out, to look across a short pause.
    std::vector<const Label*> heard;
    for (const auto& p : phonemes)
        if (p.text != "SIL" && shapeOfPhoneme(p.text, PhonemeSet::Cmu)) heard.push_back(&p);
    auto nextHeard = [&](double t) -> const Label* {
        for (const Label* h : heard)
            if (h->start >= t - 1e-9) return h;
        return nullptr;
    };
    auto lastHeardBefore = [&](double t) -> const Label* {
        const Label* last = nullptr;
        for (const Label* h : heard)
            if (h->end <= t + 1e-9) last = h;
        return last;
    };
    for (const auto& p : phonemes) {
        const double start = std::max(p.start, at), end = std::min(p.end, duration);
        if (end <= start) continue;
        if (start > at) byLoudness(at, start);
        auto shape = p.text == "SIL" ? std::optional<std::string>() : shapeOfPhoneme(p.text, PhonemeSet::Cmu);
        // A pause within speech shorter than a blink of the mouth is a stop's closure or the
        // breath before the next word: the mouth does not go to rest, it is already on its way
        // to what comes next.
        if (!shape && end - start < shortPause && lastHeardBefore(start))
            if (const Label* n = nextHeard(end); n && n->start - end < 1e-6) shape = shapeOfPhoneme(n->text, PhonemeSet::Cmu);
        if (shape) {
            out.phonemes.labels.push_back({start, end, p.text});
            out.mouth.labels.push_back({start, end, *shape});
        } else {
            byLoudness(start, end);
        }
        at = end;
    }
    if (at < duration) byLoudness(at, duration);
    // One label per run of a shape.
    std::vector<Label> merged;
    for (const auto& l : out.mouth.labels) {
        if (!merged.empty() && merged.back().text == l.text && std::abs(merged.back().end - l.start) < 1e-9) merged.back().end = l.end;
        else merged.push_back(l);
    }
    out.mouth.labels = std::move(merged);
    if (duration > 0) out.loudnessShare /= duration;
    return out;
}

SoundLipsync lipsyncFromSound(const std::filesystem::path& sound, const RecogniserOptions& options, Diagnostics* warnings) {
    const Speech s = readSpeech(sound);
    constexpr double window = 0.04;
    return shapesOf(recognisePhonemes(s, options, warnings), loudness(s, window), window, s.duration());
}

} // namespace chartoon::speech
