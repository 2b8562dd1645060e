#include <chartoon/phoneme_shapes.hpp>

#include <cctype>

namespace chartoon {

namespace {

struct Entry {
    const char* phoneme;
    const char* shape;
};

// Chosen from the shapes' descriptions in Rhubarb's documentation: A closed (M B P), B teeth
// together (most consonants, EE), C open (EH AE), D wide open (AA), E slightly rounded (AO ER),
// F puckered (UW OW W), G upper teeth on the lower lip (F V), H tongue up (L), X rest.
constexpr Entry rhubarb[] = {{"A", "A"}, {"B", "B"}, {"C", "C"}, {"D", "D"}, {"E", "E"},
                             {"F", "F"}, {"G", "G"}, {"H", "H"}, {"X", "X"}};
constexpr Entry blair[] = {{"AI", "D"}, {"E", "C"},  {"O", "E"},   {"U", "F"},  {"ETC", "B"},
                           {"L", "H"},  {"WQ", "F"}, {"MBP", "A"}, {"FV", "G"}};
constexpr Entry cmu[] = {
    {"AA", "D"}, {"AE", "C"}, {"AH", "C"}, {"AO", "E"}, {"AW", "D"}, {"AY", "D"}, {"B", "A"},  {"CH", "B"},
    {"D", "B"},  {"DH", "B"}, {"EH", "C"}, {"ER", "E"}, {"EY", "C"}, {"F", "G"},  {"G", "B"},  {"HH", "C"},
    {"IH", "B"}, {"IY", "B"}, {"JH", "B"}, {"K", "B"},  {"L", "H"},  {"M", "A"},  {"N", "B"},  {"NG", "B"},
    {"OW", "F"}, {"OY", "E"}, {"P", "A"},  {"R", "B"},  {"S", "B"},  {"SH", "B"}, {"T", "B"},  {"TH", "B"},
    {"UH", "F"}, {"UW", "F"}, {"V", "G"},  {"W", "F"},  {"Y", "B"},  {"Z", "B"},  {"ZH", "B"},
};

std::string key(std::string_view phoneme, bool stripStress) {
    std::string k;
    for (char c : phoneme) k += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (stripStress)
        while (k.size() > 1 && std::isdigit(static_cast<unsigned char>(k.back()))) k.pop_back();
    return k;
}

template <std::size_t N>
const char* find(const Entry (&table)[N], const std::string& k) {
    for (const auto& e : table)
        if (k == e.phoneme) return e.shape;
    return nullptr;
}

bool silence(const std::string& k) { return k == "REST" || k == "SIL" || k == "SP"; }

} // namespace

PhonemeSet guessPhonemeSet(const std::vector<std::string>& phonemes) {
    bool isBlair = false;
    for (const auto& p : phonemes) {
        const std::string k = key(p, true);
        if (find(cmu, k) && !find(rhubarb, k) && !find(blair, k)) return PhonemeSet::Cmu;
        const std::string exact = key(p, false);
        if (find(blair, exact) && !find(rhubarb, exact)) isBlair = true;
    }
    return isBlair ? PhonemeSet::PrestonBlair : PhonemeSet::Rhubarb;
}

std::optional<std::string> shapeOfPhoneme(std::string_view phoneme, PhonemeSet set) {
    const std::string k = key(phoneme, set == PhonemeSet::Cmu);
    if (silence(k)) return std::string("X");
    const char* s = nullptr;
    switch (set) {
    case PhonemeSet::Rhubarb: s = find(rhubarb, k); break;
    case PhonemeSet::PrestonBlair: s = find(blair, k); break;
    case PhonemeSet::Cmu: s = find(cmu, k); break;
    }
    return s ? std::optional<std::string>(s) : std::nullopt;
}

} // namespace chartoon
