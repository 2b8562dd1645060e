#include "mpeg4_fap.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

namespace chartoon::formats {
namespace {

constexpr int fapCount = 68;

// FAPs 3 to 68: name, and whether the value is an angle (in 1e-5 rad) rather than a distance
// (in 1/1024 of a FAPU base distance).
struct FapInfo {
    const char* name;
    bool angle;
};
constexpr std::array<FapInfo, 66> faps = {{
    {"open_jaw", false}, {"lower_t_midlip", false}, {"raise_b_midlip", false}, {"stretch_l_cornerlip", false},
    {"stretch_r_cornerlip", false}, {"lower_t_lip_lm", false}, {"lower_t_lip_rm", false}, {"raise_b_lip_lm", false},
    {"raise_b_lip_rm", false}, {"raise_l_cornerlip", false}, {"raise_r_cornerlip", false}, {"thrust_jaw", false},
    {"shift_jaw", false}, {"push_b_lip", false}, {"push_t_lip", false}, {"depress_chin", false},
    {"close_t_l_eyelid", false}, {"close_t_r_eyelid", false}, {"close_b_l_eyelid", false}, {"close_b_r_eyelid", false},
    {"yaw_l_eyeball", true}, {"yaw_r_eyeball", true}, {"pitch_l_eyeball", true}, {"pitch_r_eyeball", true},
    {"thrust_l_eyeball", false}, {"thrust_r_eyeball", false}, {"dilate_l_pupil", false}, {"dilate_r_pupil", false},
    {"raise_l_i_eyebrow", false}, {"raise_r_i_eyebrow", false}, {"raise_l_m_eyebrow", false}, {"raise_r_m_eyebrow", false},
    {"raise_l_o_eyebrow", false}, {"raise_r_o_eyebrow", false}, {"squeeze_l_eyebrow", false}, {"squeeze_r_eyebrow", false},
    {"puff_l_cheek", false}, {"puff_r_cheek", false}, {"lift_l_cheek", false}, {"lift_r_cheek", false},
    {"shift_tongue_tip", false}, {"raise_tongue_tip", false}, {"thrust_tongue_tip", false}, {"raise_tongue", false},
    {"tongue_roll", true}, {"head_pitch", true}, {"head_yaw", true}, {"head_roll", true},
    {"lower_t_midlip_o", false}, {"raise_b_midlip_o", false}, {"stretch_l_cornerlip_o", false}, {"stretch_r_cornerlip_o", false},
    {"lower_t_lip_lm_o", false}, {"lower_t_lip_rm_o", false}, {"raise_b_lip_lm_o", false}, {"raise_b_lip_rm_o", false},
    {"raise_l_cornerlip_o", false}, {"raise_r_cornerlip_o", false}, {"stretch_l_nose", false}, {"stretch_r_nose", false},
    {"raise_nose", false}, {"bend_nose", false}, {"raise_l_ear", false}, {"raise_r_ear", false},
    {"pull_l_ear", false}, {"pull_r_ear", false},
}};
// FAP 1 and 2 carry several numbers each.
constexpr std::array<const char*, 4> visemeFields = {"viseme_select1", "viseme_select2", "viseme_blend", "viseme_def"};
constexpr std::array<const char*, 6> expressionFields = {"expression_select1", "expression_intensity1", "expression_select2",
                                                         "expression_intensity2", "init_face", "expression_def"};

std::vector<std::string> tokens(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> out;
    for (std::string t; in >> t;) out.push_back(t);
    return out;
}

// The lines that are not blank or comments, with their numbers.
class Reader {
public:
    Reader(const std::filesystem::path& file, std::string name) : in_(file, std::ios::binary), name_(std::move(name)) {
        if (!in_) throw Error("cannot open it", name_);
    }
    bool next(std::vector<std::string>& out) {
        for (std::string line; std::getline(in_, line);) {
            ++line_;
            out = tokens(line);
            if (out.empty() || out[0][0] == '#') continue;
            return true;
        }
        return false;
    }
    int line() const { return line_; }
    [[noreturn]] void fail(const std::string& m) const { throw Error(m, name_, line_); }

private:
    std::ifstream in_;
    std::string name_;
    int line_ = 0;
};

double number(const Reader& r, const std::string& token, const std::string& what) {
    const auto v = parseNumber(token);
    if (!v || !std::isfinite(*v)) r.fail(what + " '" + token + "' is not a number");
    return *v;
}

} // namespace

ImporterType mpeg4FapImporter() {
    ImporterType t;
    t.id = "mpeg4.fap";
    t.displayName = "MPEG-4 facial animation parameters (FAP)";
    t.extensions = {".fap"};
    // "2.1 name 25 108": a version, a name, a rate and a frame count. The name is everything
    // between the version and the last two numbers: writers put a path there, spaces and all.
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        const auto h = tokens(std::string(head.substr(0, head.find('\n'))));
        return h.size() >= 4 && parseNumber(h[0]) && parseNumber(h[h.size() - 2]) && parseNumber(h.back()) && h[0].find('.') != std::string::npos;
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        const std::string name = file.string();
        (void)checkInputFile(file, limits::movieBytes, "FAP file");
        Reader in(file, name);
        std::vector<std::string> tok;
        if (!in.next(tok)) throw Error("the file is empty", name, 1);
        if (tok.size() < 4) in.fail("the header should be 'version name fps frames', like '2.1 joy 25 108'");
        const double version = number(in, tok[0], "the version");
        if (version < 1 || version >= 3) in.fail("version " + tok[0] + " is not a FAP file version this reader knows (2.1)");
        const std::string& rate = tok[tok.size() - 2];
        const double fps = number(in, rate, "the frame rate");
        if (fps < limits::minFrameRate || fps > limits::frameRate) in.fail("frame rate " + rate + " is out of range");
        const double count = number(in, tok.back(), "the frame count");
        if (count < 0 || std::floor(count) != count || count / fps > limits::duration) in.fail("frame count " + tok.back() + " is not a whole number of frames CharToon can play");
        const auto frames = static_cast<std::size_t>(count);

        // Columns: every field of every FAP. FAPs 3–68 are all kept (one not set is 0, a
        // neutral face's value, so a map for any FAP binds); FAP 1 and 2 only when set.
        std::vector<std::string> columns;
        std::vector<double> scale;
        for (auto f : visemeFields) columns.push_back(f), scale.push_back(1);
        for (auto f : expressionFields) columns.push_back(f), scale.push_back(1);
        for (const auto& f : faps) columns.push_back(f.name), scale.push_back(f.angle ? 1e-5 : 1.0 / 1024);
        std::vector<std::size_t> firstColumn(fapCount + 1); // of FAP n
        firstColumn[1] = 0;
        firstColumn[2] = visemeFields.size();
        for (int n = 3; n <= fapCount; ++n) firstColumn[static_cast<std::size_t>(n)] = visemeFields.size() + expressionFields.size() + static_cast<std::size_t>(n - 3);
        auto width = [](int n) -> std::size_t { return n == 1 ? visemeFields.size() : n == 2 ? expressionFields.size() : 1; };

        std::vector<std::vector<double>> rows;
        std::vector<char> used(columns.size(), 0);
        std::fill(used.begin() + static_cast<std::ptrdiff_t>(visemeFields.size() + expressionFields.size()), used.end(), 1);
        // Greta's C# writer lays each mask out over its whole array of 69, index 0 (no FAP)
        // first: 69 flags, and a value for index 0 when its flag is set. The first mask line
        // tells which layout the file has; every line must then have it.
        std::size_t maskFlags = 0;
        for (std::size_t f = 0; f < frames; ++f) {
            if (!in.next(tok)) throw Error("the header promises " + std::to_string(frames) + " frames, the file ends after " + std::to_string(f), name, in.line());
            if (maskFlags == 0 && (tok.size() == fapCount || tok.size() == fapCount + 1)) {
                maskFlags = tok.size();
                if (maskFlags == fapCount + 1 && warnings)
                    warnings->warn(Error("its mask lines have 69 flags, the first for index 0 before FAPs 1 to 68, as Greta's writer lays them "
                                         "out: read so, index 0 left out",
                                         name, in.line()));
            }
            if (tok.size() != (maskFlags ? maskFlags : fapCount))
                in.fail(maskFlags == fapCount + 1 ? "a mask line of this file has 69 flags (index 0, then one per FAP, as its first has); this one has " +
                                                        std::to_string(tok.size())
                                                  : "a mask line has 68 flags (0 or 1), one per FAP; this one has " + std::to_string(tok.size()));
            const std::size_t skip = maskFlags - fapCount; // index 0's flag, in Greta's layout
            bool dummy = false;
            if (skip) {
                if (tok[0] != "0" && tok[0] != "1") in.fail("mask flag 0 (Greta's index 0) is '" + tok[0] + "', not 0 or 1");
                dummy = tok[0] == "1";
            }
            std::vector<int> set;
            std::size_t expected = 1 + (dummy ? 1 : 0); // the frame number, and index 0's value
            for (int n = 1; n <= fapCount; ++n) {
                const std::string& m = tok[static_cast<std::size_t>(n - 1) + skip];
                if (m != "0" && m != "1") in.fail("mask flag " + std::to_string(n) + " is '" + m + "', not 0 or 1");
                if (m == "1") set.push_back(n), expected += width(n);
            }
            if (!in.next(tok)) throw Error("frame " + std::to_string(f) + " has a mask line but no values", name, in.line());
            if (tok.size() != expected)
                in.fail("the mask sets " + std::to_string(set.size()) + (dummy ? " FAPs and index 0" : " FAPs") + ", so this line should hold the frame number and " +
                        std::to_string(expected - 1) + " values; it holds " + std::to_string(tok.size()) + " numbers");
            if (dummy) (void)number(in, tok[1], "the value of index 0");
            const double frameNo = number(in, tok[0], "the frame number");
            if (frameNo != static_cast<double>(f)) in.fail("frame " + tok[0] + " comes where frame " + std::to_string(f) + " should");
            std::vector<double> row(columns.size(), 0);
            std::size_t at = dummy ? 2 : 1;
            for (int n : set)
                for (std::size_t k = 0; k < width(n); ++k) {
                    const std::size_t c = firstColumn[static_cast<std::size_t>(n)] + k;
                    row[c] = number(in, tok[at++], "the value of FAP " + std::to_string(n)) * scale[c];
                    used[c] = 1;
                }
            rows.push_back(std::move(row));
        }
        if (in.next(tok)) in.fail("the header promises " + std::to_string(frames) + " frames, but more follow");

        MovieScript m;
        m.fps = fps;
        for (std::size_t c = 0; c < columns.size(); ++c)
            if (used[c]) m.columns.push_back(columns[c]);
        for (const auto& r : rows) {
            auto& out = m.rows.emplace_back();
            for (std::size_t c = 0; c < columns.size(); ++c)
                if (used[c]) out.push_back(r[c]);
        }
        ImportedData d;
        d.frames = std::move(m);
        return d;
    };
    return t;
}

} // namespace chartoon::formats
