// Movie scripts (.ctmovie): an animation sampled at a frame rate — tab-separated text with
// "#" comment lines (one of them "# fps 25"), a header row "frame time <param ids…>" and
// one row per frame (docs/architecture.md, "Animations and movie scripts").
#pragma once

#include <chartoon/animation.hpp>
#include <chartoon/export.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace chartoon {

class Profile;
class ParameterValues;

struct CHARTOON_API MovieScript {
    double fps = 25;
    std::vector<std::string> columns;       // parameter ids
    std::vector<std::vector<double>> rows;  // one per frame, one value per column
    std::vector<std::string> comments;      // other "#" lines, kept

    std::size_t frames() const { return rows.size(); }
    double duration() const { return rows.empty() ? 0 : (static_cast<double>(rows.size()) - 1) / fps; }
    int column(const std::string& parameter) const; // -1 when absent
    // Frame i's values for a profile: columns it lacks are ignored, parameters without a
    // column are at their neutral.
    void valuesAt(std::size_t frame, ParameterValues& out) const;
    // The frame nearest to time t, as players show it (played at another rate, frames repeat
    // or drop); the last one past the end. Needs frames() > 0.
    std::size_t frameAt(double t) const;
};

struct CHARTOON_API MovieReadOptions {
    const Profile* profile = nullptr; // when given, columns it lacks are reported …
    bool keepUnknownColumns = false;  // … and dropped unless kept
};

struct CHARTOON_API MovieReadReport {
    std::vector<std::string> unknownColumns;
    std::vector<std::string> missingParameters; // of the profile, at their neutral
};

// Accepts what text editors, spreadsheets and trackers write: tabs (or commas, when the
// header has no tab), CRLF line ends, a byte-order mark, quoted cells, trailing empty cells,
// "# fps 25", "# fps: 25" or "#fps=25"; without an fps line the rate comes from the time
// column. A ragged or non-numeric row is refused with its line.
CHARTOON_API MovieScript readMovieScript(const std::string& text, const std::string& fileName,
                                         const MovieReadOptions& options = {}, MovieReadReport* report = nullptr);
CHARTOON_API MovieScript loadMovieScript(const std::filesystem::path& file, const MovieReadOptions& options = {},
                                         MovieReadReport* report = nullptr);
CHARTOON_API std::string writeMovieScript(const MovieScript& m);
CHARTOON_API void saveMovieScript(const MovieScript& m, const std::filesystem::path& file);

// Frames at `fps` from `from` to `to` (to < 0: the animation's end), every channel of the
// animation plus every parameter of the profile (when given).
CHARTOON_API MovieScript sampleAnimation(const Animation& a, const Profile* profile, double fps,
                                         double from = 0, double to = -1);
// One knot per frame, or fewer when simplified (tolerance > 0).
CHARTOON_API Animation movieToAnimation(const MovieScript& m, double tolerance = 0);

} // namespace chartoon
