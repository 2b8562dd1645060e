// Animations and movie scripts: interpolation at exact times, sampling, files and every
// kind of broken input.
#include "test_support.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/error.hpp>
#include <chartoon/movie_script.hpp>
#include <chartoon/parameter.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

Channel ramp() { return {"a", {{1, 0}, {3, 10}, {3, 20}, {4, 20}}}; }

Profile profile() {
    Profile p;
    p.add({"a", "", "", -100, 0, 100, 0});
    p.add({"b", "", "", -1, 0.5, 1, 0});
    return p;
}

} // namespace

TEST_CASE("interpolation between knots, on knots, before, after and at a step") {
    Channel c = ramp();
    CHECK(c.valueAt(0, 99) == 0);   // before the first: held
    CHECK(c.valueAt(1, 99) == 0);   // on a knot
    CHECK(c.valueAt(2, 99) == 5);   // halfway
    CHECK(c.valueAt(2.5, 99) == 7.5);
    CHECK(c.valueAt(3, 99) == 20);  // a step: the later knot counts
    CHECK(c.valueAt(3.5, 99) == 20);
    CHECK(c.valueAt(10, 99) == 20); // after the last: held
    CHECK(Channel{"e", {}}.valueAt(2, 0.25) == 0.25); // an empty channel is the neutral
}

TEST_CASE("an animation gives every parameter a value, missing ones are neutral") {
    Profile p = profile();
    Animation a;
    a.channels.push_back(ramp());
    a.channels.push_back({"unknown", {{0, 5}}});
    ParameterValues v(p);
    a.valuesAt(2, v);
    CHECK(v.get("a") == 5);
    CHECK(v.get("b") == 0.5);
    CHECK(a.duration() == 4);
}

TEST_CASE("just before a step a channel has the earlier knot's value") {
    const Channel c{"a", {{0, 0}, {1, 1}, {1, 5}, {2, 5}}};
    CHECK(c.valueBefore(1, 0) == 1);
    CHECK(c.valueAt(1, 0) == 5);
    CHECK(c.valueBefore(0.5, 0) == 0.5);
    CHECK(Channel{"b", {}}.valueBefore(3, 7) == 7);
}

TEST_CASE(".ctanim round trip is lossless, broken ones say where") {
    Animation a;
    a.name = "test";
    a.channels.push_back(ramp());
    a.channels.push_back({"b", {{0, 0.1}, {0.04, 1.0 / 3}}});
    auto file = test::outputDir() / "rt.ctanim";
    saveAnimation(a, file);
    CHECK(loadAnimation(file) == a);
    auto bad = [](const std::string& body) {
        try {
            readAnimation(readXmlText(body, "b.ctanim"));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    CHECK_THAT(bad("<chartoon-animation>\n</chartoon-animation>"), Catch::Contains("b.ctanim:1: <chartoon-animation> has no format version"));
    CHECK_THAT(bad("<chartoon-animation format=\"3\"/>"), Catch::Contains("format version 3 is newer than this CharToon reads (2)"));
    CHECK_THAT(bad("<chartoon-animation format=\"1\">\n<channel param=\"a\">\n<knot t=\"1\" v=\"0\"/>\n<knot t=\"0.5\" v=\"0\"/>\n</channel>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:4: knot at 0.5 s comes after one at 1 s; knots must be in time order"));
    CHECK_THAT(bad("<chartoon-animation format=\"1\">\n<channel param=\"a\"><knot t=\"x\" v=\"0\"/></channel>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:2: <knot> attribute 't' must be a number, not 'x'"));
    CHECK_THAT(bad("<chartoon-animation format=\"1\">\n<channel/>\n</chartoon-animation>"), Catch::Contains("b.ctanim:2: <channel> needs the attribute 'param'"));
    CHECK_THAT(bad("<chartoon-animation format=\"1\">\n<channel param=\"a\"/>\n<channel param=\"a\"/>\n</chartoon-animation>"),
               Catch::Contains("b.ctanim:3: a second channel for 'a'"));
    CHECK_THAT(bad("<chartoon-animation format=\"1\">\n<channel param=\"a\"><knot t=\"-1\" v=\"0\"/></channel>\n</chartoon-animation>"),
               Catch::Contains("knot time -1 is before 0"));
}

TEST_CASE("sampling takes exact frame times and every parameter of the profile") {
    Profile p = profile();
    Animation a;
    a.channels.push_back(ramp());
    MovieScript m = sampleAnimation(a, &p, 2); // frames at 0, 0.5, …, 4
    REQUIRE(m.frames() == 9);
    CHECK(m.columns == std::vector<std::string>{"a", "b"});
    CHECK(m.rows[4][0] == 5);   // t = 2
    CHECK(m.rows[5][0] == 7.5); // t = 2.5
    CHECK(m.rows[6][0] == 20);  // t = 3, the step
    CHECK(m.rows[8][1] == 0.5); // b has no channel: neutral
    MovieScript part = sampleAnimation(a, nullptr, 4, 1, 2);
    CHECK(part.frames() == 5);
    CHECK(part.rows[2][0] == 2.5); // t = 1.5
}

TEST_CASE("movie script round trip, and back to an animation") {
    Profile p = profile();
    Animation a;
    a.channels.push_back(ramp());
    MovieScript m = sampleAnimation(a, &p, 10);
    std::string text = writeMovieScript(m);
    CHECK_THAT(text, Catch::StartsWith("# CharToon movie script\n# fps 10\nframe\ttime\ta\tb\n0\t0\t0\t0.5\n"));
    MovieScript back = readMovieScript(text, "m.ctmovie");
    CHECK(back.fps == 10);
    CHECK(back.rows == m.rows);
    Animation dense = movieToAnimation(back);
    CHECK(dense.find("a")->knots.size() == 41);
    Animation lean = movieToAnimation(back, 1e-9);
    // The ramp from 1 s to 3 s is straight: only its ends (and the jump) stay.
    CHECK(lean.find("a")->knots.size() < 10);
    for (double t : {0.0, 1.7, 2.2, 3.5}) CHECK(lean.find("a")->valueAt(t, 0) == Approx(dense.find("a")->valueAt(t, 0)).margin(1e-9));
}

TEST_CASE("movie scripts from editors, spreadsheets and trackers") {
    Profile p = profile();
    MovieReadOptions o;
    o.profile = &p;
    MovieReadReport report;
    // A spreadsheet's CSV: a byte-order mark, CRLF, quotes, padding cells, an unknown column.
    std::string csv = "\xEF\xBB\xBF#fps=30\r\n\"frame\",\"time\",\"a\",\"jaw\",,\r\n0,0,1.5,9,,\r\n1,0.0333,2,9,,\r\n";
    MovieScript m = readMovieScript(csv, "s.csv", o, &report);
    CHECK(m.fps == 30);
    CHECK(m.columns == std::vector<std::string>{"a"});
    CHECK(report.unknownColumns == std::vector<std::string>{"jaw"});
    CHECK(report.missingParameters == std::vector<std::string>{"b"});
    CHECK(m.rows[1][0] == 2);
    o.keepUnknownColumns = true;
    CHECK(readMovieScript(csv, "s.csv", o).columns == std::vector<std::string>{"a", "jaw"});
    // No fps line: the rate comes from the time column.
    MovieScript t = readMovieScript("time\ta\n0\t1\n0.04\t2\n", "t.ctmovie");
    CHECK(t.fps == Approx(25));
    ParameterValues v(p);
    t.valuesAt(1, v);
    CHECK(v.get("a") == 2);
    CHECK(v.get("b") == 0.5);
}

TEST_CASE("broken movie scripts are refused with their line") {
    auto bad = [](const std::string& text) {
        try {
            readMovieScript(text, "bad.ctmovie");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    CHECK_THAT(bad("# fps 25\nframe\ttime\ta\n0\t0\t1\n1\t0.04\n"), Catch::Contains("bad.ctmovie:4: this row has 2 cells, the header (line 2) has 3"));
    CHECK_THAT(bad("# fps 25\nframe\ttime\ta\n0\t0\tlots\n"), Catch::Contains("bad.ctmovie:3: column 'a': 'lots' is not a number"));
    CHECK_THAT(bad("# fps 25\nframe\ttime\ta\n0\t0\t1\n5\t0.04\t1\n"), Catch::Contains("bad.ctmovie:4: frame 5 where frame 1 comes next"));
    // One bad cell is one problem: the frames after it are still numbered as they should be.
    const std::string one = bad("# fps 25\nframe\ttime\ta\n0\t0\t1\n1\t0.04\tx.1\n2\t0.08\t1\n3\t0.12\t1\n");
    CHECK_THAT(one, Catch::Contains("bad.ctmovie:4: column 'a': 'x.1' is not a number"));
    CHECK_THAT(one, !Catch::Contains("comes next"));
    CHECK_THAT(bad("# fps 25\nframe\ta\ta\n"), Catch::Contains("bad.ctmovie:2: column 'a' appears twice"));
    CHECK_THAT(bad("# fps -3\nframe\ta\n"), Catch::Contains("bad.ctmovie:1: the frame rate must be from 0.001 to 1000 fps"));
    CHECK_THAT(bad("frame\ta\n0\t1\n"), Catch::Contains("no frame rate"));
    CHECK_THAT(bad("# only comments\n"), Catch::Contains("no header row"));
}

TEST_CASE("a real tracker export reads as a movie script") {
    // Live Link Face's CSV: a timecode column, 60 fps, ARKit blend shapes as columns.
    auto file = std::filesystem::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";
    INFO("the real data must be there (CI has ../shared/realdata): " << file);
    REQUIRE(std::filesystem::exists(file));
    std::string text = "# fps 60\n" + test::readFile(file);
    // Its first column is a timecode (text): the movie reader refuses it with the line …
    CHECK_THROWS_WITH(readMovieScript(text, file.string()), Catch::Contains(file.string() + ":3: column 'Timecode'"));
}
