// Importers on real files from other tools (../shared/realdata, see its SOURCES.txt) and on
// broken variants of them, each refused with file:line: message.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

const fs::path take = fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";

std::vector<std::string> linesOf(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

fs::path writeLines(const std::string& name, const std::vector<std::string>& lines) {
    const fs::path f = test::outputDir() / "formats" / name;
    fs::create_directories(f.parent_path());
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    test::writeFile(f, text);
    return f;
}

} // namespace

TEST_CASE("a real Live Link Face take: 328 frames at 60 fps, the 61 columns after the count") {
    REQUIRE(fs::exists(take)); // CI always has ../shared
    const ImporterType* imp = test::plugins().importerFor(take);
    REQUIRE(imp);
    CHECK(imp->id == "livelink.csv");
    Diagnostics warnings;
    ImportedData d = test::plugins().importFile(take, &warnings);
    CHECK(warnings.warnings().empty());
    REQUIRE(d.frames);
    const MovieScript& m = *d.frames;
    // Frame numbers count up to 59 within each second: 60 fps. 00:32:09:07.867 to
    // 00:32:14:35.066 is (14 + 35.066/60) − (9 + 7.867/60) = 5.4533 s: frames 0…327.
    CHECK(m.fps == 60);
    CHECK(m.frames() == 328);
    CHECK(d.nativeFps() == 60);
    CHECK(d.duration() == Approx(327.0 / 60));
    REQUIRE(m.columns.size() == 61);
    CHECK(m.columns.front() == "EyeBlinkLeft");
    CHECK(m.columns[17] == "JawOpen");
    CHECK(m.columns.back() == "RightEyeRoll");
    // The first two rows' EyeBlinkLeft, as written.
    CHECK(m.rows[0][0] == 0.0491091609);
    CHECK(m.rows[1][0] == 0.0468161702);
    CHECK(m.rows.back()[0] == 0.0001242031);
}

TEST_CASE("broken Live Link Face takes are refused with their line, a skipped frame is filled") {
    REQUIRE(fs::exists(take));
    const auto lines = linesOf(take);
    REQUIRE(lines.size() == 329);
    const Registry& r = test::plugins();
    auto refused = [&](const std::string& name, std::vector<std::string> changed, const std::string& message) {
        const fs::path f = writeLines(name, changed);
        INFO(name);
        CHECK_THROWS_WITH(r.importFile(f), f.string() + ":" + message);
    };
    {
        auto l = lines; // a row one cell short
        l[2] = l[2].substr(0, l[2].rfind(','));
        refused("ragged.csv", l, "3: this row has 62 cells; the header has 63");
    }
    {
        auto l = lines; // text in JawOpen (the 20th cell)
        std::vector<std::string> cells;
        std::stringstream in(l[3]);
        for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
        cells[19] = "wide";
        std::string row;
        for (const auto& c : cells) row += (row.empty() ? "" : ",") + c;
        l[3] = row;
        refused("text.csv", l, "4: column JawOpen: 'wide' is not a number");
    }
    {
        auto l = lines; // rows 2 and 3 swapped: time goes back
        std::swap(l[2], l[3]);
        refused("backwards.csv", l, "4: the timecode goes back or repeats (frame 1 after 2)");
    }
    {
        auto l = lines;
        l[5].replace(0, l[5].find(','), "32:09.1");
        refused("timecode.csv", l, "6: '32:09.1' is not a timecode like 00:32:09:07.867");
    }
    {
        auto l = lines; // named .csv, but not a take: its reader says why
        l[0].replace(0, 8, "Time");
        refused("other.csv", l, "1: not a Live Link Face take: the header must start with Timecode,BlendShapeCount");
    }
    // The other spelling of the count column, and a frame the app dropped: filled in between.
    auto l = lines;
    l[0].replace(l[0].find("BlendShapeCount"), 15, "BlendshapeCount");
    const std::string dropped = l[4];
    l.erase(l.begin() + 4);
    const fs::path f = writeLines("dropped.csv", l);
    Diagnostics warnings;
    ImportedData d = r.importFile(f, &warnings);
    REQUIRE(d.frames);
    CHECK(d.frames->frames() == 328);
    REQUIRE(warnings.warnings().size() == 1);
    CHECK_THAT(warnings.warnings()[0].message(), Catch::Contains("1 frames missing from the take were filled in between"));
    // Frame 3 (the dropped row) lies halfway between frames 2 and 4.
    const auto& rows = d.frames->rows;
    CHECK(rows[3][0] == Approx((rows[2][0] + rows[4][0]) / 2));
}

TEST_CASE("a Live Link Face take that jumps more than a second is refused, not filled") {
    REQUIRE(fs::exists(take));
    auto lines = linesOf(take);
    // 00:32:09:… becomes 00:32:19:… from line 11 on: ten seconds missing.
    for (std::size_t i = 10; i < lines.size(); ++i) lines[i].replace(0, 8, "00:32:19");
    const fs::path f = writeLines("jump.csv", lines);
    CHECK_THROWS_WITH(test::plugins().importFile(f), Catch::StartsWith(f.string() + ":11: the timecode jumps"));
}
