// chartoon-fuzz: a mutation fuzzer for every file reader (docs/fuzzing.md).
//
//   chartoon-fuzz READER --corpus DIR... [--seconds S] [--runs N] [--seed K] [--crashes DIR]
//                 [--timeout S] [--memory MIB] [--replay FILE...] [--verbose]
//
// Seeds are the corpus files of the reader's kind. Each run picks one, applies 1–8 random
// mutations and reads the result. chartoon::Error is what bad input should give; any other
// exception, a fatal signal (a stack overflow, an abort) or an input that takes longer than
// --timeout is a finding: it is printed and the input saved to the crashes directory. What
// reads back is exercised further (posed, written and read again) and must not fail there.
// The sequence of inputs depends only on --seed and the corpus.

#include "test_support.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/animation_file.hpp>
#include <chartoon/core/express.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/mapping/map_file.hpp>
#include <chartoon/mapping/mapper.hpp>
#include <chartoon/live_source.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/player/live_input.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cxxabi.h>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <sys/resource.h>
#include <typeinfo>
#include <unistd.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define CHARTOON_FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CHARTOON_FUZZ_ASAN 1
#endif
#endif
#ifdef CHARTOON_FUZZ_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace fs = std::filesystem;
using namespace chartoon;

namespace {

constexpr std::size_t maxInputBytes = 1u << 20; // no input is larger than 1 MiB

// ---------------------------------------------------------------------------------------
// Randomness: splitmix64, so that a seed gives the same inputs with every standard library.

class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // In [0, n); 0 when n is 0.
    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
    std::size_t between(std::size_t lo, std::size_t hi) { return lo + below(hi - lo + 1); } // inclusive
    bool chance(int percent) { return below(100) < static_cast<std::size_t>(percent); }
    double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    template <class T> const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }
    // Mostly short lengths, now and then long ones.
    std::size_t length(std::size_t most) {
        if (most == 0) return 0;
        std::size_t cap = chance(80) ? std::min<std::size_t>(most, 16) : chance(80) ? std::min<std::size_t>(most, 512) : most;
        return between(1, cap);
    }

private:
    std::uint64_t state_;
};

// ---------------------------------------------------------------------------------------
// Readers.

enum class Reader { Face, Part, Profile, Animation, Movie, Xml, Import, Map, Live, Expression };

struct ReaderInfo {
    Reader reader;
    std::string_view name;
    std::string_view extension; // of the saved inputs; seeds: see seedExtensions()
};

constexpr std::array<ReaderInfo, 10> readers{{
    {Reader::Face, "face", ".ctface"},
    {Reader::Part, "part", ".ctpart"},
    {Reader::Profile, "profile", ".ctprofile"},
    {Reader::Animation, "animation", ".ctanim"},
    {Reader::Movie, "movie", ".ctmovie"},
    {Reader::Xml, "xml", ".xml"},
    {Reader::Import, "import", ".csv"}, // the importers of other tools' files (a tracker's CSV)
    {Reader::Map, "map", ".ctmap"},     // source → face maps, bound and evaluated
    {Reader::Live, "live", ".packet"},  // live packets, through every protocol's decoder into a face
    {Reader::Expression, "expression", ".ctexpr"}, // expressions and their timelines
}};

std::vector<std::string> seedExtensions(Reader r) {
    switch (r) {
    case Reader::Face: return {".ctface"};
    case Reader::Part: return {".ctpart"};
    case Reader::Profile: return {".ctprofile"};
    case Reader::Animation: return {".ctanim"};
    case Reader::Movie: return {".ctmovie"};
    case Reader::Xml: return {".ctface", ".ctpart", ".ctprofile", ".ctanim", ".ctmovie", ".ctmap"};
    case Reader::Import: return {".csv", ".tsv", ".json", ".pbtxt", ".fap", ".pgo", ".txt"}; // and .xml: Rhubarb's, see seeds()
    case Reader::Map: return {".ctmap"};
    case Reader::Live: return {".packet"};
    case Reader::Expression: return {".ctexpr", ".cttimeline"};
    }
    return {};
}

// What the run is doing: a chartoon::Error is the expected outcome only while reading the
// input itself; everything after a successful read must succeed.
const char* volatile gPhase = "read";

struct Outcome {
    bool accepted = false; // the input was read successfully (and everything after worked)
};

fs::path gProfileFile, gProfileBackFile, gImportFile;
// The import reader writes its input under the seed's extension, so that the importers of
// that extension (and the sniffs of the others) are the ones tried.
std::string gSeedExtension = ".csv";

void writeBytes(const fs::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("chartoon-fuzz: cannot write " + p.string());
}

double randomValue(const Parameter& p, Rng& rng) {
    switch (rng.below(8)) {
    case 0: return p.min;
    case 1: return p.max;
    case 2: return p.neutral;
    case 3: return p.min - (p.max - p.min) * (1 + rng.unit() * 10); // below the range: clamped
    case 4: return p.max + (p.max - p.min) * (1 + rng.unit() * 10); // above the range
    default: return p.min + rng.unit() * (p.max - p.min);
    }
}

// Reads `input`; for what reads, poses (faces), writes and reads back.
Outcome execute(Reader reader, const std::string& input, const fs::path& base, Rng& rng) {
    gPhase = "read";
    switch (reader) {
    case Reader::Xml: {
        XmlDocument doc = readXmlText(input, "fuzz.xml");
        gPhase = "write back";
        std::string text = writeXmlText(doc.root);
        gPhase = "read back";
        readXmlText(text, "fuzz-back.xml");
        break;
    }
    case Reader::Face: {
        Face face = readFace(readXmlText(input, "fuzz.ctface"), test::plugins(), base);
        gPhase = "pose at neutral";
        ParameterValues values(face.profile);
        pose(face, values);
        gPhase = "pose at random values";
        for (int n = 0; n < 2; ++n) {
            for (std::size_t i = 0; i < face.profile.size(); ++i) values.setAt(i, randomValue(face.profile[i], rng));
            pose(face, values);
        }
        pose(face, values, true, false);
        pose(face, values, false, true);
        gPhase = "write back";
        std::string text = writeXmlText(faceToXml(face, base));
        gPhase = "read back";
        Face back = readFace(readXmlText(text, "fuzz-back.ctface"), test::plugins(), base);
        gPhase = "pose read back";
        ParameterValues backValues(back.profile);
        pose(back, backValues);
        break;
    }
    case Reader::Part: {
        Part part = readPart(readXmlText(input, "fuzz.ctpart"), test::plugins(), base);
        gPhase = "write back";
        std::string text = writeXmlText(partToXml(part, base));
        gPhase = "read back";
        readPart(readXmlText(text, "fuzz-back.ctpart"), test::plugins(), base);
        break;
    }
    case Reader::Profile: {
        // There is no reader of profile text: loadProfile reads a file.
        gPhase = "write input file";
        writeBytes(gProfileFile, input);
        gPhase = "read";
        Profile profile = loadProfile(gProfileFile);
        gPhase = "write back";
        saveProfile(profile, "fuzz", gProfileBackFile);
        gPhase = "read back";
        loadProfile(gProfileBackFile);
        break;
    }
    case Reader::Animation: {
        // With its label tracks and sound (format 2).
        AnimationFile a = readAnimationFile(readXmlText(input, "fuzz.ctanim"));
        gPhase = "write back";
        std::string text = writeXmlText(animationFileToXml(a, "fuzz.ctanim"));
        gPhase = "read back";
        if (!(readAnimationFile(readXmlText(text, "fuzz.ctanim")) == a)) throw std::logic_error("an animation read back differs");
        break;
    }
    case Reader::Expression: {
        const XmlDocument doc = readXmlText(input, "fuzz.ctexpr");
        if (doc.root.name == "chartoon-timeline") {
            ExpressionTimeline t = readTimeline(doc);
            gPhase = "write back";
            std::string text = writeXmlText(timelineToXml(t, "fuzz.cttimeline"));
            gPhase = "read back";
            if (!(readTimeline(readXmlText(text, "fuzz.cttimeline")) == t)) throw std::logic_error("a timeline read back differs");
        } else {
            Expression x = readExpression(doc);
            gPhase = "write back";
            std::string text = writeXmlText(expressionToXml(x));
            gPhase = "read back";
            if (!(readExpression(readXmlText(text, "fuzz.ctexpr")) == x)) throw std::logic_error("an expression read back differs");
            // And played on a profile of its own targets, under no prefix.
            gPhase = "express";
            Profile p;
            for (const auto& t : x.targets) p.add({t.parameter, "", "", -1, 0, 1, 0});
            (void)core::express({{&x, 0.5, 1, -1, "", ""}}, p, {});
        }
        break;
    }
    case Reader::Import: {
        // Through the registry, as every command reads such a file; what it gives is written
        // back as a movie script (or an animation) and read again.
        gPhase = "write input file";
        const fs::path file = fs::path(gImportFile).replace_extension(gSeedExtension);
        writeBytes(file, input);
        gPhase = "read";
        ImportedData d = test::plugins().importFile(file);
        gPhase = "write back";
        if (d.frames) {
            std::string text = writeMovieScript(*d.frames);
            gPhase = "read back";
            readMovieScript(text, "fuzz-back.ctmovie");
        } else {
            std::string text = writeXmlText(animationToXml(d.animation));
            gPhase = "read back";
            readAnimation(readXmlText(text, "fuzz-back.ctanim"));
        }
        break;
    }
    case Reader::Map: {
        mapping::MapFile m = mapping::readMapText(input, "fuzz.ctmap");
        gPhase = "write back";
        const std::string text = mapping::writeMapText(m);
        gPhase = "read back";
        mapping::MapFile back = mapping::readMapText(text, "fuzz-back.ctmap");
        if (back.defines != m.defines || back.entries != m.entries || !(back.rest == m.rest) || back.combine != m.combine)
            throw std::logic_error("the map read back differs from the map written");
        // Bound to a source with every name its expressions use and a face with every
        // parameter it names, then evaluated: muParser on whatever the mutations made.
        gPhase = "bind";
        std::set<std::string> names;
        for (const auto& d : m.defines)
            for (auto& n : mapping::expressionNames(d.expression)) names.insert(n);
        for (const auto& e : m.entries)
            for (auto& n : mapping::expressionNames(e.expression)) names.insert(n);
        Profile profile;
        for (const auto& e : m.entries)
            if (!profile.find(e.parameter)) profile.add({e.parameter, "", "", -1, 0, 1, 0});
        Diagnostics warnings;
        std::unique_ptr<mapping::Mapper> mapper;
        try {
            mapper = std::make_unique<mapping::Mapper>(m, std::vector<std::string>(names.begin(), names.end()), profile, &warnings);
        } catch (const Error&) {
            break; // nothing bound: said so, and that is all
        }
        gPhase = "map";
        ParameterValues values(profile);
        for (int frame = 0; frame < 3; ++frame) {
            for (auto& v : mapper->inputs()) v = frame == 2 ? std::numeric_limits<double>::quiet_NaN() : rng.unit() * 4 - 2;
            mapper->observe();
            mapper->map(values);
            for (std::size_t i = 0; i < profile.size(); ++i)
                if (!(values.at(i) >= profile[i].min && values.at(i) <= profile[i].max))
                    throw std::logic_error("a mapped value is outside its parameter's range");
        }
        break;
    }
    case Reader::Live: {
        // Any bytes are a packet: each protocol's decoder must take them without a throw, a
        // crash or a frame that is not whole, and a face they drive stays within its ranges.
        gPhase = "decode";
        static const Profile profile = [] {
            Profile p;
            for (const char* id : {"mouth.open", "gaze.x", "eye.left.open", "Blink_L", "A", "JawOpen", "EyeBlinkLeft", "eye_l", "mouth_open", "Head.yaw"})
                p.add({id, "", "", -1, 0, 1, 0});
            return p;
        }();
        const std::span<const unsigned char> packet(reinterpret_cast<const unsigned char*>(input.data()), input.size());
        for (const auto* type : test::plugins().liveSourceTypes()) {
            struct Check final : LiveFrameSink {
                void frame(const LiveFrame& f) override {
                    if (!f.channels || f.values.size() != f.channels->size()) throw std::logic_error("a frame whose values are not one per channel");
                    for (double v : f.values)
                        if (std::isinf(v)) throw std::logic_error("an infinite value in a frame");
                }
            } check;
            auto decoder = type->createDecoder();
            std::string problem;
            (void)decoder->decode(packet, check, &problem);
            (void)decoder->decode(packet, check, &problem); // with whatever state the first left
            // One face driven by name, one through a map whose entries need channels the
            // packet may or may not bring (a map that fits none of them once crashed).
            static const mapping::MapFile map = mapping::readMapText(R"m(<chartoon-map format="1" combine="add" rest="0">
  <parameter id="mouth.open" expr="max(A, JawOpen)"/>
  <parameter id="gaze.x" expr="Head.yaw / 30"/>
  <parameter id="eye.left.open" expr="Blink_L" gain="-1"/>
</chartoon-map>)m", "fuzz.ctmap");
            player::LiveMixer mixer(profile), mapped(profile);
            player::LiveInputOptions o;
            o.maxPacketsPerSecond = 0;
            player::LiveInput in("fuzz", *type, player::parseEndpoint("udp://127.0.0.1:0", 0), o);
            for (player::LiveMixer* m : {&mixer, &mapped}) {
                player::LiveTarget t;
                t.name = "fuzz";
                t.mixer = m;
                t.profile = &profile;
                t.hold = -1;
                if (m == &mapped) t.map = map;
                in.addTarget(std::move(t));
            }
            in.receive(packet, player::LiveClock::now());
            in.receive(packet, player::LiveClock::now());
            const auto st = in.stats();
            if (st.packets != 2 || st.malformed + st.truncated + st.oversized + st.flooded > 2) throw std::logic_error("a packet counted wrongly");
            for (player::LiveMixer* m : {&mixer, &mapped}) {
                const ParameterValues v = m->snapshot();
                for (std::size_t i = 0; i < profile.size(); ++i)
                    if (!(v.at(i) >= -1 && v.at(i) <= 1)) throw std::logic_error("a live value outside its parameter's range");
            }
        }
        break;
    }
    case Reader::Movie: {
        MovieScript m = readMovieScript(input, "fuzz.ctmovie");
        gPhase = "write back";
        std::string text = writeMovieScript(m);
        gPhase = "read back";
        readMovieScript(text, "fuzz-back.ctmovie");
        break;
    }
    }
    gPhase = "done";
    return {true};
}

// ---------------------------------------------------------------------------------------
// Seeds.

struct Seed {
    std::string text;
    fs::path base;     // the directory relative paths (images) are resolved from
    std::string name;  // for messages
};

std::optional<std::string> readSmallFile(const fs::path& p) {
    std::error_code ec;
    auto size = fs::file_size(p, ec);
    if (ec || size > maxInputBytes) return std::nullopt;
    std::ifstream in(p, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<fs::path> corpusFiles(const std::vector<fs::path>& dirs, const std::vector<std::string>& extensions) {
    std::set<fs::path> found; // sorted: the order of a directory listing is not deterministic
    for (const auto& dir : dirs) {
        std::error_code ec;
        if (fs::is_regular_file(dir, ec)) {
            found.insert(fs::weakly_canonical(dir, ec));
            continue;
        }
        for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
             !ec && it != end; it.increment(ec)) {
            if (!it->is_regular_file(ec)) continue;
            std::string ext = it->path().extension().string();
            if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end())
                found.insert(fs::weakly_canonical(it->path(), ec));
        }
        if (ec) std::cerr << "chartoon-fuzz: cannot read " << dir << ": " << ec.message() << "\n";
    }
    return {found.begin(), found.end()};
}

// Seeds the corpus lacks, made from what it has: movie scripts sampled from its animations,
// profiles from its faces' parameters; plus a small hand-written one for each.
void addDerivedSeeds(Reader reader, const std::vector<fs::path>& dirs, std::vector<Seed>& seeds) {
    if (reader == Reader::Movie) {
        for (const auto& p : corpusFiles(dirs, {".ctanim"})) {
            try {
                Animation a = loadAnimation(p);
                for (double fps : {25.0, 7.0})
                    if (a.duration() * fps < 20000)
                        seeds.push_back({writeMovieScript(sampleAnimation(a, nullptr, fps)), p.parent_path(),
                                         p.string() + " (sampled at " + formatNumber(fps) + " fps)"});
            } catch (const std::exception&) {
            }
        }
        seeds.push_back({"\xEF\xBB\xBF# made by hand\r\n#fps=12.5\r\nframe,time,\"mouth.open\",gaze.x,,\r\n"
                         "0,0,0,-1,,\r\n1,0.08,0.5,\"0.25\",\r\n2,0.16,1,1e-3\r\n\r\n",
                         fs::current_path(), "(built in: commas, quotes, CRLF)"});
        seeds.push_back({"# fps: 25\ntime\ta\tb\n0\t1\t2\n0.04\t3\t4\n", fs::current_path(), "(built in: time column)"});
    }
    if (reader == Reader::Profile) {
        for (const auto& p : corpusFiles(dirs, {".ctface"})) {
            try {
                Face f = loadFace(p, test::plugins());
                seeds.push_back({writeXmlText(profileToXml(f.profile, f.name)), p.parent_path(), p.string() + " (its profile)"});
            } catch (const std::exception&) {
            }
        }
        seeds.push_back({"<?xml version=\"1.0\"?>\n<chartoon-profile format=\"1\" face=\"hand\">\n"
                         "  <parameter id=\"a\" label=\"A\" group=\"g\" min=\"-2\" neutral=\"0\" max=\"3\" step=\"0.5\"/>\n"
                         "  <parameter id=\"b\" mirror=\"screen\"/>\n</chartoon-profile>\n",
                         fs::current_path(), "(built in)"});
    }
}

// Attribute pairs, attribute values and element names found in the seeds, for mutations that
// put real vocabulary in the wrong places.
struct Dictionary {
    std::vector<std::string> tokens;     // name="value", <name, </name>
    std::vector<std::string> values;     // attribute values
};

Dictionary harvest(const std::vector<Seed>& seeds) {
    std::set<std::string> tokens, values;
    for (const auto& s : seeds) {
        const std::string& t = s.text;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (t[i] == '<' && i + 1 < t.size() && std::isalpha(static_cast<unsigned char>(t[i + 1]))) {
                std::size_t j = i + 1;
                while (j < t.size() && (std::isalnum(static_cast<unsigned char>(t[j])) || t[j] == '-' || t[j] == '.' || t[j] == '_'))
                    ++j;
                std::string name = t.substr(i + 1, j - i - 1);
                tokens.insert("<" + name);
                tokens.insert("</" + name + ">");
                tokens.insert("<" + name + "/>");
            } else if (t[i] == '=' && i + 1 < t.size() && t[i + 1] == '"') {
                std::size_t k = i;
                while (k > 0 && (std::isalnum(static_cast<unsigned char>(t[k - 1])) || t[k - 1] == '-' || t[k - 1] == '_')) --k;
                std::size_t close = t.find('"', i + 2);
                if (close == std::string::npos || close - i > 200 || k == i) continue;
                values.insert(t.substr(i + 2, close - i - 2));
                tokens.insert(" " + t.substr(k, close + 1 - k));
            }
        }
    }
    Dictionary d;
    d.tokens.assign(tokens.begin(), tokens.end());
    d.values.assign(values.begin(), values.end());
    for (const char* v : {"", " ", "-", "..", "/", ".", "/dev/zero", "/dev/stdin", "/proc/self/mem", "../../../../../../etc/passwd",
                          "missing.png", "images", "0-4294967297", "5-0", "0--1", "0-2147483647", ",,,", "-1", "a/b/c", "x/",
                          "/x", "#", "#fff", "#ffffffff", "#12345", "rgb(1,2,3)", "bg10", "fg-1", "fg9", "bg9", "true",
                          "false", "yes", "1", "nan", "inf", "1e308", "chartoon.composite", "chartoon.image",
                          "chartoon.point-skeleton", "chartoon.edge-skeleton", "chartoon.ellipse", "chartoon.polygon",
                          "chartoon.polyline", "master", "slave", "frozen", "fixed", "screen", "anatomical"})
        d.values.emplace_back(v);
    std::string longValue(70000, 'x');
    d.values.push_back(longValue);
    for (const char* t : {"<!--", "-->", "<!-->", "<?>", "<![CDATA[", "]]>", "<?xml version=\"1.0\"?>", "<?", "?>", "\"", "'", "/>", "</", ">", "<",
                          "&amp;", "&lt;", "&#0;", "&#x0;", "&#xFFFFFFFF;", "&#1114112;", "&bogus;", "&", "\0", "\r\n", "\r",
                          "\xEF\xBB\xBF", "\xFF\xFE", "\xC0\x80", "\xED\xA0\x80", "<!DOCTYPE x [<!ENTITY a \"aaaaaaaa\">]>",
                          "<!ENTITY", " xmlns=\"urn:x\"", " format=\"1\"", " format=\"2\"", " format=\"0\"", " version=\"0\"",
                          " version=\"99\"", " id=\"\"", " type=\"chartoon.composite\"", " layer=\"bg10\"", " kind=\"slave\"",
                          " master=\"\"", " master=\"nowhere/x\"", " src=\"/dev/zero\"", " src=\"\"", " smooth=\"0-4294967297\"",
                          " invisible=\"0-2147483647\"", "\t", ",", "# fps 25\n", "# fps 0\n", "#fps=1e308\n", "# fps: nan\n",
                          "# fps -1\n", "frame\ttime\n", "frame", "time", "\"\"", "\n\n\n"})
        d.tokens.emplace_back(t, std::strlen(t) == 0 ? 1 : std::strlen(t)); // "\0" as one byte
    return d;
}

// ---------------------------------------------------------------------------------------
// Mutations.

const std::vector<std::string> extremeNumbers = {
    "1e308", "-1e308", "1e309", "-1e309", "-0", "nan", "-nan", "NaN", "inf", "-inf", "Infinity", "4294967297", "4294967296",
    "-1", "0", "1e-308", "4.9e-324", "2.2250738585072014e-308", "2147483647", "2147483648", "-2147483648", "-2147483649",
    "9223372036854775807", "9223372036854775808", "18446744073709551616", "1e-400", "0x10", "1.", ".5", "1e", "+", "",
    "00000000000000000000000000001", "1e+308", "0.1e1", "99999999999999999999999999999999999", "1.7976931348623157e308",
    "65536", "1000000", "100001", "16385", "-0.0", "1e22", "3.0000000000000004"};

bool isNumberChar(char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+'; }

// [begin, end) of every number-looking token.
std::vector<std::pair<std::size_t, std::size_t>> numberTokens(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        bool starts = std::isdigit(static_cast<unsigned char>(s[i])) ||
                      ((s[i] == '-' || s[i] == '.') && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])));
        if (!starts || (i > 0 && (std::isdigit(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '.'))) continue;
        std::size_t j = i + 1;
        while (j < s.size() && isNumberChar(s[j])) ++j;
        out.emplace_back(i, j);
        i = j;
    }
    return out;
}

// Where start tags begin.
std::vector<std::size_t> startTags(const std::string& s, std::string_view prefix = "<") {
    std::vector<std::size_t> out;
    for (std::size_t i = s.find(prefix); i != std::string::npos; i = s.find(prefix, i + 1))
        if (i + prefix.size() < s.size() && (prefix.size() > 1 || std::isalpha(static_cast<unsigned char>(s[i + 1]))))
            out.push_back(i);
    return out;
}

// The end (one past '>') of the start tag at `pos`, respecting quoted values; npos when unclosed.
std::size_t tagEnd(const std::string& s, std::size_t pos) {
    char quote = 0;
    for (std::size_t i = pos + 1; i < s.size(); ++i) {
        char c = s[i];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '>') {
            return i + 1;
        }
    }
    return std::string::npos;
}

// The end of the whole element starting at `pos` (its start tag, content and end tag).
std::size_t elementEnd(const std::string& s, std::size_t pos) {
    int depth = 0;
    std::size_t i = pos;
    while (i < s.size()) {
        i = s.find('<', i);
        if (i == std::string::npos) return i;
        std::string_view rest(s.data() + i, s.size() - i);
        auto skipTo = [&](std::string_view end) {
            std::size_t j = s.find(end, i);
            return j == std::string::npos ? j : j + end.size();
        };
        if (rest.starts_with("<!--")) i = skipTo("-->");
        else if (rest.starts_with("<![CDATA[")) i = skipTo("]]>");
        else if (rest.starts_with("<?")) i = skipTo("?>");
        else if (rest.starts_with("<!")) i = skipTo(">");
        else if (rest.starts_with("</")) {
            i = skipTo(">");
            if (--depth <= 0) return i;
        } else {
            std::size_t e = tagEnd(s, i);
            if (e == std::string::npos) return e;
            if (s[e - 2] != '/') ++depth;
            else if (depth == 0) return e;
            i = e;
        }
        if (i == std::string::npos) return i;
    }
    return std::string::npos;
}

std::string tagName(const std::string& s, std::size_t pos) {
    std::size_t j = pos + 1;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '>' && s[j] != '/') ++j;
    return s.substr(pos + 1, j - pos - 1);
}

std::string randomBytes(Rng& rng, std::size_t n) {
    static const std::string interesting = "<>/\"'=&;#!?-.0123456789eE \t\r\n,:[]";
    std::string out;
    if (rng.chance(15)) return std::string(n * rng.between(1, 256), static_cast<char>(interesting[rng.below(interesting.size())]));
    for (std::size_t i = 0; i < n; ++i)
        out += rng.chance(50) ? interesting[rng.below(interesting.size())] : static_cast<char>(rng.below(256));
    return out;
}

class Mutator {
public:
    Mutator(Reader reader, const std::vector<Seed>& seeds, Dictionary dict) : xml_(reader != Reader::Movie && reader != Reader::Import && reader != Reader::Live), seeds_(seeds), dict_(std::move(dict)) {}

    // Applies one mutation; returns its description.
    std::string mutate(std::string& s, Rng& rng) {
        // Weights: mostly small changes; now and then the structural ones that make inputs large.
        static constexpr std::array<int, 11> weights{14, 9, 11, 9, 8, 17, 11, 9, 3, 3, 6};
        int total = 0;
        for (int w : weights) total += w;
        int roll = static_cast<int>(rng.below(static_cast<std::size_t>(total)));
        std::size_t kind = 0;
        while (roll >= weights[kind]) roll -= weights[kind++];
        switch (kind) {
        case 0: return flipByte(s, rng);
        case 1: return insertBytes(s, rng);
        case 2: return deleteRange(s, rng);
        case 3: return duplicateRange(s, rng);
        case 4: return splice(s, rng);
        case 5: return extremeNumber(s, rng);
        case 6: return insertToken(s, rng);
        case 7: return replaceValue(s, rng);
        case 8: return xml_ ? nest(s, rng) : widen(s, rng);
        case 9: return xml_ ? repeatElement(s, rng) : repeatLine(s, rng);
        default: return swapLines(s, rng);
        }
    }

private:
    static std::size_t room(const std::string& s) { return s.size() >= maxInputBytes ? 0 : maxInputBytes - s.size(); }

    std::string flipByte(std::string& s, Rng& rng) {
        if (s.empty()) return insertBytes(s, rng);
        std::size_t at = rng.below(s.size());
        if (rng.chance(50)) s[at] = static_cast<char>(s[at] ^ (1 << rng.below(8)));
        else s[at] = randomBytes(rng, 1)[0];
        return "flip byte " + std::to_string(at);
    }

    std::string insertBytes(std::string& s, Rng& rng) {
        std::string bytes = randomBytes(rng, rng.length(64)).substr(0, room(s));
        std::size_t at = rng.below(s.size() + 1);
        s.insert(at, bytes);
        return "insert " + std::to_string(bytes.size()) + " bytes at " + std::to_string(at);
    }

    std::string deleteRange(std::string& s, Rng& rng) {
        if (s.empty()) return "delete nothing";
        std::size_t at = rng.below(s.size());
        std::size_t n = rng.length(s.size() - at);
        s.erase(at, n);
        return "delete " + std::to_string(n) + " bytes at " + std::to_string(at);
    }

    std::string duplicateRange(std::string& s, Rng& rng) {
        if (s.empty()) return "duplicate nothing";
        std::size_t at = rng.below(s.size());
        std::string chunk = s.substr(at, rng.length(s.size() - at));
        std::size_t times = rng.chance(80) ? 1 : rng.between(2, 64);
        std::string copies;
        for (std::size_t i = 0; i < times && copies.size() + chunk.size() <= room(s); ++i) copies += chunk;
        std::size_t to = rng.below(s.size() + 1);
        s.insert(to, copies);
        return "duplicate " + std::to_string(chunk.size()) + " bytes from " + std::to_string(at) + " to " + std::to_string(to) +
               (times > 1 ? " x" + std::to_string(times) : "");
    }

    std::string splice(std::string& s, Rng& rng) {
        const Seed& other = seeds_[rng.below(seeds_.size())];
        if (other.text.empty()) return "splice nothing";
        std::size_t from = rng.below(other.text.size());
        std::string chunk = other.text.substr(from, rng.length(other.text.size() - from)).substr(0, room(s));
        std::size_t at = rng.below(s.size() + 1);
        std::size_t replace = rng.chance(50) ? rng.below(s.size() - at + 1) : 0;
        s.replace(at, replace, chunk);
        return "splice " + std::to_string(chunk.size()) + " bytes of " + fs::path(other.name).filename().string() + " at " +
               std::to_string(at);
    }

    std::string extremeNumber(std::string& s, Rng& rng) {
        auto tokens = numberTokens(s);
        if (tokens.empty()) return insertToken(s, rng);
        auto [b, e] = tokens[rng.below(tokens.size())];
        const std::string& v = rng.pick(extremeNumbers);
        std::string old = s.substr(b, e - b);
        s.replace(b, e - b, v);
        return "number '" + old.substr(0, 24) + "' at " + std::to_string(b) + " -> '" + v + "'";
    }

    std::string insertToken(std::string& s, Rng& rng) {
        const std::string& t = rng.pick(dict_.tokens);
        if (t.size() > room(s)) return "insert nothing";
        std::size_t at = rng.below(s.size() + 1);
        if (xml_ && t.starts_with(' ') && rng.chance(70)) { // an attribute: into a start tag
            auto tags = startTags(s);
            if (!tags.empty()) {
                std::size_t tag = rng.pick(tags);
                at = tag + 1 + tagName(s, tag).size();
            }
        }
        s.insert(at, t);
        return "insert token '" + printable(t.substr(0, 40)) + "' at " + std::to_string(at);
    }

    std::string replaceValue(std::string& s, Rng& rng) {
        std::vector<std::size_t> quotes;
        for (std::size_t i = s.find("=\""); i != std::string::npos; i = s.find("=\"", i + 1)) quotes.push_back(i + 2);
        if (quotes.empty()) return extremeNumber(s, rng);
        std::size_t b = rng.pick(quotes);
        std::size_t e = s.find('"', b);
        if (e == std::string::npos) return "replace nothing";
        std::string v = rng.pick(dict_.values).substr(0, room(s));
        s.replace(b, e - b, v);
        return "attribute value at " + std::to_string(b) + " -> '" + printable(v.substr(0, 40)) + (v.size() > 40 ? "...'" : "'") +
               " (" + std::to_string(v.size()) + " bytes)";
    }

    std::size_t depth(Rng& rng) {
        static const std::vector<std::size_t> near = {63, 64, 65, 66, 127, 128, 255, 256, 257, 258};
        return rng.chance(70) ? rng.pick(near) : rng.between(259, 150000);
    }

    // Wraps an element in many nested copies of a container: composites round a component
    // (beyond the composite limit) or the element's own start tag (beyond the XML depth limit).
    // Now and then end tags come first, inside markup that a depth count done before parsing
    // may read differently from the parser (a comment, a processing instruction, a DOCTYPE).
    std::string nest(std::string& s, Rng& rng) {
        std::string decoy;
        if (rng.chance(25)) {
            static const std::vector<std::pair<std::string, std::string>> wrappers = {
                {"<!-->", "-->"}, {"<!-- -->", ""}, {"<?>", "?>"}, {"<?x ", "?>"}, {"<!DOCTYPE x [", "]>"}, {"<![CDATA[", "]]>"}};
            const auto& [before, after] = rng.pick(wrappers);
            std::size_t n = rng.chance(50) ? rng.between(1, 300) : rng.between(300, 60000);
            n = std::min(n, room(s) / 8);
            std::string closes;
            for (std::size_t i = 0; i < n; ++i) closes += "</a>";
            decoy = before + closes + after; // "<!-- -->": end tags both see, a control
            s.insert(0, decoy);
        }
        std::string what = nestOnly(s, rng);
        return decoy.empty() ? what : "end tags in " + printable(decoy.substr(0, 16)) + "… (" + std::to_string(decoy.size()) + " bytes) at 0; " + what;
    }

    std::string nestOnly(std::string& s, Rng& rng) {
        auto components = startTags(s, "<component ");
        bool composite = !components.empty() && rng.chance(60);
        auto tags = composite ? components : startTags(s);
        std::size_t n = depth(rng);
        if (tags.empty() || (!composite && rng.chance(30))) { // short tags: the deepest nesting 1 MiB holds
            std::string open = "<a>", close = "</a>";
            n = std::min(n, room(s) / (open.size() + close.size()));
            std::string wrapped;
            for (std::size_t i = 0; i < n; ++i) wrapped += open;
            for (std::size_t i = 0; i < n; ++i) wrapped += close;
            s.insert(rng.below(s.size() + 1), wrapped);
            return "nest <a> " + std::to_string(n) + " deep";
        }
        std::size_t at = rng.pick(tags);
        std::size_t end = elementEnd(s, at);
        if (end == std::string::npos) end = std::min(s.size(), tagEnd(s, at));
        std::string open, close, what;
        if (composite) {
            what = "<component type=\"chartoon.composite\"><components>";
            std::size_t per = 90; // bytes per level, with the id
            n = std::min(n, room(s) / per);
            std::string opens, closes;
            for (std::size_t i = 0; i < n; ++i) {
                opens += "<component type=\"chartoon.composite\" id=\"fuzz.c" + std::to_string(i) + "\"><components>";
                closes += "</components></component>";
            }
            s.insert(end, closes);
            s.insert(at, opens);
        } else {
            std::size_t startEnd = tagEnd(s, at);
            if (startEnd == std::string::npos) return "nest nothing";
            open = s.substr(at, startEnd - at);
            std::string name = tagName(s, at);
            if (open.size() >= 2 && open[open.size() - 2] == '/') open.erase(open.size() - 2, 1); // <x/> -> <x>
            close = "</" + name + ">";
            what = open.substr(0, 40);
            n = std::min(n, room(s) / (open.size() + close.size()));
            std::string opens, closes;
            for (std::size_t i = 0; i < n; ++i) opens += open, closes += close;
            s.insert(end, closes);
            s.insert(at, opens);
        }
        return "nest " + printable(what) + " " + std::to_string(n) + " deep at " + std::to_string(at);
    }

    // Repeats an element thousands of times in place.
    std::string repeatElement(std::string& s, Rng& rng) {
        auto tags = startTags(s);
        if (tags.empty()) return duplicateRange(s, rng);
        std::size_t at = rng.pick(tags);
        std::size_t end = elementEnd(s, at);
        if (end == std::string::npos) return duplicateRange(s, rng);
        std::string element = s.substr(at, end - at);
        std::size_t n = std::min<std::size_t>(rng.between(1000, 30000), room(s) / std::max<std::size_t>(1, element.size()));
        std::string copies;
        copies.reserve(n * element.size());
        for (std::size_t i = 0; i < n; ++i) copies += element;
        s.insert(end, copies);
        return "repeat <" + tagName(s, at) + "> (" + std::to_string(element.size()) + " bytes) " + std::to_string(n) + " times";
    }

    // Line-based structure for movie scripts.
    static std::vector<std::pair<std::size_t, std::size_t>> lines(const std::string& s) {
        std::vector<std::pair<std::size_t, std::size_t>> out;
        std::size_t b = 0;
        while (b < s.size()) {
            std::size_t e = s.find('\n', b);
            e = e == std::string::npos ? s.size() : e + 1;
            out.emplace_back(b, e);
            b = e;
        }
        return out;
    }

    std::string repeatLine(std::string& s, Rng& rng) {
        auto ls = lines(s);
        if (ls.empty()) return insertBytes(s, rng);
        auto [b, e] = rng.pick(ls);
        std::string line = s.substr(b, e - b);
        if (line.empty() || line.back() != '\n') line += '\n';
        std::size_t n = std::min<std::size_t>(rng.between(1000, 200000), room(s) / line.size());
        std::string copies;
        for (std::size_t i = 0; i < n; ++i) copies += line;
        s.insert(e, copies);
        return "repeat line at " + std::to_string(b) + " (" + std::to_string(line.size()) + " bytes) " + std::to_string(n) + " times";
    }

    // Many more cells on one line (or on every line).
    std::string widen(std::string& s, Rng& rng) {
        auto ls = lines(s);
        if (ls.empty()) return insertBytes(s, rng);
        bool all = rng.chance(50);
        std::size_t n = rng.chance(50) ? rng.between(1, 8) : rng.between(100, 20000);
        std::string cell = rng.chance(50) ? "\t0" : "\tc";
        std::size_t budget = room(s);
        std::size_t count = 0;
        for (std::size_t li = ls.size(); li-- > 0;) {
            if (!all && li != ls.size() / 2) continue;
            std::string cells;
            for (std::size_t i = 0; i < n && cells.size() + 8 < budget; ++i) cells += cell == "\tc" ? "\tc" + std::to_string(i) : cell;
            budget -= std::min(budget, cells.size());
            std::size_t at = ls[li].second;
            if (at > ls[li].first && s[at - 1] == '\n') --at;
            if (at > ls[li].first && s[at - 1] == '\r') --at;
            s.insert(at, cells);
            ++count;
        }
        return "widen " + std::to_string(count) + " lines by " + std::to_string(n) + " cells";
    }

    std::string swapLines(std::string& s, Rng& rng) {
        auto ls = lines(s);
        if (ls.size() < 2) return flipByte(s, rng);
        auto a = rng.pick(ls), b = rng.pick(ls);
        if (a.first > b.first) std::swap(a, b);
        if (a.first == b.first) return "swap nothing";
        std::string la = s.substr(a.first, a.second - a.first), lb = s.substr(b.first, b.second - b.first);
        s.replace(b.first, lb.size(), la);
        s.replace(a.first, la.size(), lb);
        return "swap lines at " + std::to_string(a.first) + " and " + std::to_string(b.first);
    }

public:
    static std::string printable(const std::string& t) {
        std::string out;
        for (unsigned char c : t) {
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else if (c < 32 || c >= 127) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\x%02x", c);
                out += buf;
            } else out += static_cast<char>(c);
        }
        return out;
    }

private:
    bool xml_;
    const std::vector<Seed>& seeds_;
    Dictionary dict_;
};

// ---------------------------------------------------------------------------------------
// Fatal signals and timeouts: the input of the run is saved from the signal handler (with
// async-signal-safe calls only), then the signal does what it would have done.

const char* volatile gInput = nullptr;
volatile std::size_t gInputSize = 0;
char gCrashPrefix[4096];  // "<crashes>/<reader>-signal-"
char gExtension[16];
char gDescription[2048];  // what the current run did (seed and mutations)
volatile std::uint64_t gRun = 0;
const char* gReaderName = "";
bool gFuzzing = false;    // false: replaying, the input is a file already

void writeAll(int fd, const char* p, std::size_t n) {
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w <= 0) return;
        p += w;
        n -= static_cast<std::size_t>(w);
    }
}
void writeString(int fd, const char* s) { writeAll(fd, s, std::strlen(s)); }

void saveInputFromSignal(const char* why) {
    char path[4200];
    char number[24];
    int n = 0;
    std::uint64_t run = gRun;
    char digits[24];
    do digits[n++] = static_cast<char>('0' + run % 10); while ((run /= 10) != 0);
    for (int i = 0; i < n; ++i) number[i] = digits[n - 1 - i];
    number[n] = 0;
    std::strcpy(path, gCrashPrefix);
    std::strcat(path, number);
    std::strcat(path, gExtension);
    writeString(2, "\nchartoon-fuzz ");
    writeString(2, gReaderName);
    writeString(2, ": FINDING: ");
    writeString(2, why);
    writeString(2, " during ");
    writeString(2, gPhase);
    writeString(2, " of run ");
    writeString(2, number);
    writeString(2, "\n  input: ");
    writeString(2, gDescription);
    if (gFuzzing && gInput) {
        int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            writeAll(fd, gInput, gInputSize);
            ::close(fd);
            writeString(2, "\n  saved to ");
            writeString(2, path);
        }
    }
    writeString(2, "\n");
}

void onFatalSignal(int sig) {
    const char* why = sig == SIGSEGV ? "fatal signal SIGSEGV (a stack overflow or a bad memory access)"
                      : sig == SIGBUS ? "fatal signal SIGBUS"
                      : sig == SIGFPE ? "fatal signal SIGFPE"
                      : sig == SIGILL ? "fatal signal SIGILL"
                      : sig == SIGABRT ? "abort (std::terminate, an assertion, a sanitizer)"
                      : sig == SIGALRM ? "timeout (the input took longer than --timeout)"
                                       : "fatal signal";
    saveInputFromSignal(why);
    std::signal(sig, SIG_DFL);
    if (sig == SIGALRM) ::_exit(3);
    std::raise(sig);
}

#ifdef CHARTOON_FUZZ_ASAN
void onSanitizerDeath() { saveInputFromSignal("sanitizer error (see its report above)"); }
#endif

void installSignalHandlers() {
    static std::vector<char> altStack(1 << 16);
    stack_t ss{};
    ss.ss_sp = altStack.data();
    ss.ss_size = altStack.size();
    ::sigaltstack(&ss, nullptr);
    struct sigaction sa{};
    sa.sa_handler = onFatalSignal;
    sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
#ifdef CHARTOON_FUZZ_ASAN
    // AddressSanitizer reports SIGSEGV (and stack overflows) itself; it calls us back.
    __sanitizer_set_death_callback(onSanitizerDeath);
    for (int sig : {SIGABRT, SIGALRM}) ::sigaction(sig, &sa, nullptr);
#else
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) ::sigaction(sig, &sa, nullptr);
#endif
}

// ---------------------------------------------------------------------------------------
// Findings.

std::string demangle(const char* name) {
    int status = 0;
    std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(name, nullptr, nullptr, &status), std::free);
    return status == 0 && d ? d.get() : name;
}

std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

// The same problem at another line, with other numbers or with more problems after it (an
// ErrorList) is the same finding.
std::string signatureOf(const std::string& phase, const std::string& type, const std::string& what) {
    std::string s = phase + " | " + type + " | ";
    bool inDigits = false;
    for (char c : what.substr(0, std::min<std::size_t>(300, what.find('\n')))) {
        bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
        if (digit && !inDigits) s += '#';
        if (!digit) s += c;
        inDigits = digit;
    }
    return s;
}

struct Findings {
    fs::path dir;
    std::string readerName, extension;
    std::size_t total = 0;
    std::map<std::string, std::size_t> bySignature; // signature → occurrences
    std::map<std::string, std::string> example;     // signature → first message
    std::set<std::uint64_t> printed;                // hashes of the inputs shown

    void report(const std::string& phase, const std::string& type, const std::string& what, const std::string& input,
                const std::string& description, bool save) {
        ++total;
        std::string sig = signatureOf(phase, type, what);
        std::size_t seen = bySignature[sig]++;
        if (seen == 0) example[sig] = type + " during " + phase + ": " + what.substr(0, 600);
        if (seen >= 3) return; // said often enough; counted at the end
        if (!printed.insert(fnv1a(input)).second) return; // the same input again
        std::string shown = what.size() > 600 ? what.substr(0, 600) + "…" : what;
        std::cerr << "chartoon-fuzz " << readerName << ": FINDING: " << type << " during " << phase << ": "
                  << Mutator::printable(shown) << "\n  input: " << description << "\n";
        if (!save) return;
        char hash[20];
        std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(input)));
        fs::path file = dir / (readerName + "-" + hash + extension);
        writeBytes(file, input);
        std::ofstream note(fs::path(file).concat(".txt"));
        note << type << " during " << phase << ":\n" << what << "\n\ninput: " << description << "\n";
        std::cerr << "  saved to " << file.string() << "\n";
    }
};

// ---------------------------------------------------------------------------------------

struct Options {
    Reader reader = Reader::Face;
    std::string readerName, extension;
    std::vector<fs::path> corpus, replay;
    double seconds = -1;
    std::uint64_t runs = 0; // 0: no limit
    std::uint64_t seed = 1;
    bool verbose = false;
    fs::path crashes = fs::path(CHARTOON_TEST_OUTPUT_DIR) / "fuzz-crashes";
    unsigned timeout = 10;  // seconds per input; 0: none
#ifdef CHARTOON_FUZZ_ASAN
    std::uint64_t memoryMiB = 0; // the sanitizer reserves far more address space than it uses
#else
    std::uint64_t memoryMiB = 4096;
#endif
};

[[noreturn]] void usage(const std::string& problem) {
    if (!problem.empty()) std::cerr << "chartoon-fuzz: " << problem << "\n";
    std::cerr << "usage: chartoon-fuzz READER --corpus DIR... [--seconds S] [--runs N] [--seed K] [--crashes DIR]\n"
                 "                     [--timeout S] [--memory MIB] [--replay FILE...] [--verbose]\n"
                 "  READER: face, part, profile, animation, movie, xml, import, map, live or expression\n"
                 "  --seconds S   stop after S seconds (default 60 unless --runs is given)\n"
                 "  --runs N      stop after N executions\n"
                 "  --seed K      the random seed (default 1); a seed and a corpus give the same inputs\n"
                 "  --crashes DIR where inputs of findings go (default build/tests/output/fuzz-crashes)\n"
                 "  --timeout S   an input that takes longer is a finding (default 10; 0: none)\n"
                 "  --memory MIB  address-space limit, so that runaway allocations fail (default 4096; 0: none)\n"
                 "  --replay F... read these files unmutated (to reproduce a finding) instead of fuzzing\n"
                 "  --verbose     say why each input was refused\n";
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    if (argc < 2) usage("");
    o.readerName = argv[1];
    auto info = std::find_if(readers.begin(), readers.end(), [&](const ReaderInfo& r) { return r.name == o.readerName; });
    if (info == readers.end()) usage("unknown reader '" + o.readerName + "'");
    o.reader = info->reader;
    o.extension = std::string(info->extension);
    std::vector<fs::path>* list = nullptr;
    auto number = [&](int& i, const std::string& flag) -> std::string {
        if (i + 1 >= argc) usage(flag + " needs a value");
        return argv[++i];
    };
    try {
        for (int i = 2; i < argc; ++i) {
            std::string a = argv[i];
            if (a == "--corpus") list = &o.corpus;
            else if (a == "--replay") list = &o.replay;
            else if (a == "--seconds") o.seconds = std::stod(number(i, a)), list = nullptr;
            else if (a == "--runs") o.runs = std::stoull(number(i, a)), list = nullptr;
            else if (a == "--seed") o.seed = std::stoull(number(i, a)), list = nullptr;
            else if (a == "--crashes") o.crashes = number(i, a), list = nullptr;
            else if (a == "--timeout") o.timeout = static_cast<unsigned>(std::stoul(number(i, a))), list = nullptr;
            else if (a == "--memory") o.memoryMiB = std::stoull(number(i, a)), list = nullptr;
            else if (a == "--verbose") o.verbose = true, list = nullptr;
            else if (a == "--help" || a == "-h") usage("");
            else if (!a.starts_with("--") && list) list->push_back(a);
            else usage("unexpected argument '" + a + "'");
        }
    } catch (const std::logic_error&) {
        usage("a number was expected");
    }
    if (o.replay.empty() && o.corpus.empty()) usage("--corpus DIR is required");
    if (o.seconds < 0 && o.runs == 0) o.seconds = 60;
    return o;
}

} // namespace

// The first of a refusal's problems that names a file but no line in it, if any.
const Error* withoutLine(const Error& e) {
    if (const auto* list = dynamic_cast<const ErrorList*>(&e)) {
        for (const auto& one : list->errors())
            if (const Error* found = withoutLine(one)) return found;
        return nullptr;
    }
    return !e.file().empty() && e.line() <= 0 ? &e : nullptr;
}

int main(int argc, char** argv) {
    Options opt = parse(argc, argv);
    gReaderName = opt.readerName.c_str();

    if (opt.memoryMiB > 0) {
        rlimit lim{};
        lim.rlim_cur = lim.rlim_max = static_cast<rlim_t>(opt.memoryMiB) << 20;
        ::setrlimit(RLIMIT_AS, &lim);
    }
    std::error_code ec;
    fs::create_directories(opt.crashes, ec);
    if (ec) {
        std::cerr << "chartoon-fuzz: cannot make " << opt.crashes << ": " << ec.message() << "\n";
        return 2;
    }
    std::string prefix = (opt.crashes / (opt.readerName + "-signal-")).string();
    if (prefix.size() >= sizeof gCrashPrefix - 64) {
        std::cerr << "chartoon-fuzz: the crashes directory's path is too long\n";
        return 2;
    }
    std::strcpy(gCrashPrefix, prefix.c_str());
    std::strcpy(gExtension, opt.extension.c_str());
    std::string tmpName = "chartoon-fuzz-" + std::to_string(::getpid());
    gProfileFile = fs::temp_directory_path() / (tmpName + ".ctprofile");
    gProfileBackFile = fs::temp_directory_path() / (tmpName + "-back.ctprofile");
    gImportFile = fs::temp_directory_path() / (tmpName + ".csv");

    // The component types must exist, or every face would be refused for the same reason.
    if (opt.reader == Reader::Face || opt.reader == Reader::Part || opt.reader == Reader::Profile) {
        const Registry& reg = test::plugins();
        for (const char* type : {"chartoon.polygon", "chartoon.composite", "chartoon.image", "chartoon.point-skeleton"})
            if (!reg.componentType(type)) {
                std::cerr << "chartoon-fuzz: component type " << type << " is missing: are the first-party plugins built?\n";
                return 2;
            }
    }

    Findings findings;
    findings.dir = opt.crashes;
    findings.readerName = opt.readerName;
    findings.extension = opt.extension;
    // The import reader's inputs (and so its saved findings) take their seed's extension.
    auto useSeedExtension = [&](const fs::path& seed) {
        gSeedExtension = seed.extension().string();
        if (opt.reader != Reader::Import || gSeedExtension.size() >= sizeof gExtension) return;
        std::strcpy(gExtension, gSeedExtension.c_str());
        findings.extension = gSeedExtension;
    };
    installSignalHandlers();
    Rng rng(opt.seed);
    std::uint64_t executions = 0, accepted = 0, refused = 0;
    double slowest = 0;
    std::string slowestWhat;
    auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

    // One execution: the reader's outcome sorted into expected and findings.
    auto run = [&](const std::string& input, const fs::path& base, const std::string& description, bool save) -> bool {
        gInput = input.data();
        gInputSize = input.size();
        std::snprintf(gDescription, sizeof gDescription, "%s", description.c_str());
        gRun = executions;
        if (opt.timeout) ::alarm(opt.timeout);
        auto start = std::chrono::steady_clock::now();
        bool ok = false;
        try {
            ok = execute(opt.reader, input, base, rng).accepted;
        } catch (const Error& e) {
            if (std::string_view(gPhase) == "read") {
                ++refused;
                if (opt.verbose) std::cout << "refused: " << Mutator::printable(std::string(e.what()).substr(0, 200)) << "\n";
                // Every refusal of a file's content says where in it (docs/fuzzing.md).
                if (const Error* unplaced = withoutLine(e))
                    findings.report(gPhase, "a refusal that names its file but no line", unplaced->what(), input, description, save);
            } else findings.report(gPhase, "chartoon::Error after a successful read", e.what(), input, description, save);
        } catch (const std::exception& e) {
            findings.report(gPhase, demangle(typeid(e).name()), e.what(), input, description, save);
        } catch (...) {
            findings.report(gPhase, "an exception of unknown type", "(no message)", input, description, save);
        }
        if (opt.timeout) ::alarm(0);
        // The input is the caller's and goes away: a report after this run (a sanitizer's at
        // exit) must not read it, nor blame it.
        gInput = nullptr;
        gInputSize = 0;
        gPhase = "exit";
        std::snprintf(gDescription, sizeof gDescription, "(none: after the runs; not caused by an input)");
        double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (took > slowest) slowest = took, slowestWhat = description;
        ++executions;
        if (ok) ++accepted;
        return ok;
    };

    if (!opt.replay.empty()) {
        for (const auto& f : opt.replay) {
            auto text = readSmallFile(f);
            if (!text) {
                std::cerr << "chartoon-fuzz: cannot read " << f << " (or it is over 1 MiB)\n";
                return 2;
            }
            std::size_t before = findings.total;
            useSeedExtension(f);
            bool ok = run(*text, fs::absolute(f).parent_path(), f.string(), false);
            std::cout << f.string() << ": " << (findings.total > before ? "FINDING" : ok ? "read" : "refused") << "\n";
        }
        fs::remove(gProfileFile, ec);
        fs::remove(gProfileBackFile, ec);
        for (const char* e : {".csv", ".tsv", ".json", ".xml", ".pbtxt", ".fap", ".pgo", ".txt"}) fs::remove(fs::path(gImportFile).replace_extension(e), ec);
        std::cout << "replay " << opt.readerName << ": " << executions << " inputs, " << findings.total << " findings\n";
        return findings.total ? 1 : 0;
    }
    gFuzzing = true;

    std::vector<Seed> seeds;
    for (const auto& p : corpusFiles(opt.corpus, seedExtensions(opt.reader)))
        if (auto text = readSmallFile(p)) seeds.push_back({std::move(*text), p.parent_path(), p.string()});
    std::size_t fromCorpus = seeds.size();
    addDerivedSeeds(opt.reader, opt.corpus, seeds);
    if (seeds.empty()) {
        std::cerr << "chartoon-fuzz: no seeds for " << opt.readerName << " in the corpus\n";
        return 2;
    }
    Mutator mutator(opt.reader, seeds, harvest(seeds));
    std::cout << "fuzz " << opt.readerName << ": " << fromCorpus << " seed files, " << seeds.size() - fromCorpus
              << " derived seeds, --seed " << opt.seed << "\n"
              << std::flush;

    // Mutants that read successfully join a bounded pool and are mutated further: they reach
    // deeper into the readers than mutants of the seeds alone.
    struct Grown {
        std::string text;
        std::size_t seed;
    };
    std::vector<Grown> pool;
    constexpr std::size_t poolSize = 256;

    // Each seed once as it is, then mutants until the time or the runs are used up.
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        useSeedExtension(seeds[i].name);
        run(seeds[i].text, seeds[i].base, seeds[i].name + " (unmutated)", true);
    }
    while ((opt.runs == 0 || executions < opt.runs) && (opt.seconds < 0 || elapsed() < opt.seconds)) {
        std::size_t seedIndex;
        std::string input;
        std::string description;
        if (!pool.empty() && rng.chance(30)) {
            const Grown& g = pool[rng.below(pool.size())];
            seedIndex = g.seed;
            input = g.text;
            description = "a readable mutant of " + seeds[seedIndex].name;
        } else {
            seedIndex = rng.below(seeds.size());
            input = seeds[seedIndex].text;
            description = seeds[seedIndex].name;
        }
        // 1–8, fewer more often: each mutation makes a readable result less likely.
        std::size_t count = 1;
        while (count < 8 && rng.chance(45)) ++count;
        description += "; mutations:";
        for (std::size_t m = 0; m < count; ++m) description += (m ? "; " : " ") + mutator.mutate(input, rng);
        if (input.size() > maxInputBytes) input.resize(maxInputBytes);
        useSeedExtension(seeds[seedIndex].name);
        if (run(input, seeds[seedIndex].base, description, true)) {
            if (pool.size() < poolSize) pool.push_back({input, seedIndex});
            else pool[rng.below(poolSize)] = {input, seedIndex};
        }
    }

    double took = elapsed();
    fs::remove(gProfileFile, ec);
    fs::remove(gProfileBackFile, ec);
    for (const char* e : {".csv", ".tsv", ".json", ".xml", ".pbtxt", ".fap", ".pgo", ".txt"}) fs::remove(fs::path(gImportFile).replace_extension(e), ec);
    std::cout << "  " << accepted << " read successfully, " << refused << " refused with chartoon::Error; slowest input "
              << static_cast<long>(slowest * 1000) << " ms (" << slowestWhat.substr(0, 300) << ")\n";
    for (const auto& [sig, n] : findings.bySignature)
        std::cout << "  finding x" << n << ": " << Mutator::printable(findings.example[sig].substr(0, 300)) << "\n";
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.1f", took);
    std::cout << "fuzz " << opt.readerName << ": " << executions << " executions in " << secs << " s, " << findings.total
              << " findings\n";
    return findings.total ? 1 : 0;
}
