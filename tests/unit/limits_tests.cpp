// Hostile and mistaken input as a user or a fuzzer gives it: every case ends in a clear
// message and a non-zero exit, never a crash, a hang, a file CharToon cannot read back, or
// a changed input.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/output_file.hpp>
#include <chartoon/xml.hpp>

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cfloat>
#include <csignal>
#include <cstdio>
#include <cstdint>
#include <fstream>
#include <iterator>

#include <zlib.h>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";
const fs::path face = repertoire / "faces/default.ctface";
const fs::path anim = repertoire / "animations/default.ctanim";

fs::path scratch(const std::string& name) {
    fs::path dir = test::outputDir() / "limits";
    fs::create_directories(dir);
    fs::path p = dir / name;
    std::error_code ec;
    fs::remove_all(p, ec);
    return p;
}

std::string nested(const std::string& root, const std::string& open, const std::string& close, int depth) {
    std::string s = root;
    for (int i = 0; i < depth; ++i) s += open;
    for (int i = 0; i < depth; ++i) s += close;
    return s;
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

} // namespace

TEST_CASE("limits: 100,000 nested elements are refused before parsing, in every kind of file") {
    const std::string deep = nested("", "<a>", "</a>", 100000);
    for (const char* name : {"deep.ctface", "deep.ctpart", "deep.ctanim", "deep.ctprofile"}) {
        INFO(name);
        fs::path f = scratch(name);
        test::writeFile(f, deep);
        auto r = test::runChartoon("validate " + q(f));
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains(std::string(name) + ":1: elements are nested more than 256 deep"));
    }
    // At the limit it still parses (and fails only for not being a face).
    CHECK_NOTHROW(readXmlText(nested("", "<a>", "</a>", 256), "ok.xml"));
    CHECK_THROWS_WITH(readXmlText(nested("", "<a>", "</a>", 257), "x.xml"), Catch::Contains("x.xml:1: elements are nested more than 256 deep"));
    // Self-closing elements do not count as open.
    std::string flat = "<a>";
    for (int i = 0; i < 1000; ++i) flat += "<b/>";
    CHECK_NOTHROW(readXmlText(flat + "</a>", "flat.xml"));
}

TEST_CASE("limits: composites nested more than 64 deep are refused with their line") {
    std::string open, close;
    for (int i = 0; i < 100; ++i) {
        open += "<component type=\"chartoon.composite\" id=\"c" + std::to_string(i) + "\"><components>\n";
        close += "</components></component>";
    }
    fs::path f = scratch("deep-composites.ctface");
    test::writeFile(f, test::faceXml("", open + close));
    auto r = test::runChartoon("validate " + q(f));
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("components are nested more than 64 deep"));
}

TEST_CASE("limits: operators refuse arguments and results that are not finite, and leave the input alone") {
    fs::path in = scratch("op-input.ctanim");
    fs::copy_file(anim, in);
    const std::string before = test::readFile(in);
    struct Case {
        std::string op, args, message;
        int status; // 2: a mistake in the arguments; 1: a run that would write what cannot be read back
    };
    for (const Case& c : std::vector<Case>{
             {"smooth", "--arg radius=2147483647", "argument 'radius' must be from 1 to 1000, not 2147483647", 2},
             {"smooth", "--arg passes=1000000000", "argument 'passes' must be from 1 to 100", 2},
             {"time-scale", "--arg factor=1e308", "argument 'factor' must be from 0.000001 to 1000000", 2},
             {"speed", "--arg factor=1e-308", "argument 'factor' must be from 0.000001 to 1000000", 2},
             {"tremble", "--arg frequency=1e7", "argument 'frequency' must be from 0.001 to 1000", 2},
             {"value-scale", "--arg factor=nan", "must be a finite number, not 'nan'", 2},
             {"combine", "--arg target=x --arg sources=brow.left.y,brow.right.y --arg mode=sum --arg weights=1e308,1e308",
              "would write a value that is not a finite number", 1},
         }) {
        INFO(c.op << " " << c.args);
        auto r = test::runChartoon("op " + c.op + " " + q(in) + " " + c.args + " -o " + q(in));
        CHECK(r.status == c.status);
        CHECK_THAT(r.err, Catch::Contains(c.message));
        CHECK(test::readFile(in) == before);
    }
    auto slice = test::runChartoon("op smooth " + q(in) + " --from nan -o " + q(in));
    CHECK(slice.status != 0);
    CHECK(test::readFile(in) == before);
}

TEST_CASE("limits: exports refuse absurd rates, times, sizes and thread counts before rendering") {
    fs::path out = scratch("frames");
    fs::create_directories(out);
    const std::string base = "render " + q(face) + " -a " + q(anim) + " ";
    struct Case {
        std::string args, message;
    };
    for (const Case& c : std::vector<Case>{
             {"--fps 1e9", "--fps must be from 0.001 to 1000"},
             {"--fps 1e-300 --to 10", "--fps must be from 0.001 to 1000"},
             {"--to 1e300", "--to may be at most 86400 s"},
             {"--to -3", "--to must be a time of 0 s or later"},
             {"--from nan", "--from must be a time of 0 s or later"},
             {"--threads 100000", "threads (4 per core) render frames, not 100000"},
         }) {
        INFO(c.args);
        auto r = test::runChartoon(base + c.args + " -o " + q(out / "f_%04d.png"));
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains(c.message));
    }
    CHECK(fs::is_empty(out));
    auto gif = test::runChartoon(base + "--fps 200 -o " + q(scratch("fast.gif")));
    CHECK(gif.status == 1);
    CHECK_THAT(gif.err, Catch::Contains("a GIF plays at most 50 frames a second"));
    CHECK_FALSE(fs::exists(scratch("fast.gif")));
    for (const auto& e : fs::directory_iterator(scratch("x").parent_path()))
        CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("limits: a knot beyond a day, a huge canvas and a huge insert scale are refused with their place") {
    fs::path a = scratch("far.ctanim");
    test::writeFile(a, "<chartoon-animation format=\"1\">\n<channel param=\"x\"><knot t=\"1e6\" v=\"0\"/></channel>\n</chartoon-animation>\n");
    auto r = test::runChartoon("validate " + q(a));
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("far.ctanim:2: knot time 1000000 s is beyond the longest animation"));
    for (const char* w : {"4294967297", "1e10"}) {
        fs::path f = scratch("wide.ctface");
        test::writeFile(f, "<chartoon-face format=\"1\" width=\"" + std::string(w) + "\" height=\"10\">\n<parameters/><components/>\n</chartoon-face>\n");
        auto v = test::runChartoon("render " + q(f) + " -o " + q(scratch("wide.png")));
        INFO(w);
        CHECK(v.status == 1);
        CHECK_THAT(v.err, Catch::Contains("wide.ctface:1: the canvas may be at most 100000 units on a side"));
    }
    auto big = test::runChartoon("insert " + q(face) + " eye --at 10,10 --scale 1e308 --prefix x. -o " + q(scratch("big.ctface")));
    CHECK(big.status != 0);
    CHECK_THAT(big.err, Catch::Contains("the scale must be from 0.001 to 1000"));
    auto prefix = test::runChartoon("insert " + q(face) + " eye --at 10,10 --prefix 'a/b' -o " + q(scratch("p.ctface")));
    CHECK(prefix.status != 0);
    CHECK_THAT(prefix.err, Catch::Contains("the prefix 'a/b' may not hold '/'"));
    CHECK(prefix.err.find("ctface:") == std::string::npos); // not blamed on a line of the face
}

TEST_CASE("limits: devices, FIFOs and folders are refused as input instead of read forever") {
    auto zero = test::runChartoon("validate /dev/zero");
    CHECK(zero.status == 1);
    CHECK_THAT(zero.err, Catch::Contains("/dev/zero: is not a regular file"));
    fs::path fifo = scratch("pipe.ctface");
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    auto f = test::runChartoon("render " + q(fifo) + " -o " + q(scratch("pipe.png")));
    CHECK(f.status == 1);
    CHECK_THAT(f.err, Catch::Contains("is not a regular file"));
    auto dir = test::runChartoon("op smooth " + q(test::outputDir()) + " -o " + q(scratch("d.ctanim")));
    CHECK(dir.status != 0);
}

TEST_CASE("limits: a PNG that declares 16384x16384 is refused before it is decoded") {
    // A real PNG header (signature and IHDR with its CRC) declaring the size, and nothing else.
    std::string ihdr = "IHDR" + be32(16384) + be32(16384) + std::string("\x08\x06\x00\x00\x00", 5);
    std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(crc32(ihdr));
    fs::path img = scratch("bomb.png");
    test::writeFile(img, png);
    fs::path f = scratch("bomb.ctface");
    test::writeFile(f, test::faceXml("", R"(<component type="chartoon.image" id="i" src="bomb.png"><points>
      <point kind="frozen" x="0" y="0"/><point kind="frozen" x="10" y="10"/></points></component>)"));
    auto r = test::runChartoon("validate " + q(f));
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("the image declares 16384x16384 pixels; at most 64 million are read"));
}

TEST_CASE("saving keeps what the user had: links, modes, read-only files and devices") {
    const fs::path dir = scratch("save");
    fs::create_directories(dir);
    // Through a symlink: the link stays, its target gets the content.
    fs::path real = dir / "real.svg", link = dir / "link.svg";
    test::writeFile(real, "old");
    fs::create_symlink("real.svg", link);
    writeFileAtomically(link, "new");
    CHECK(fs::is_symlink(link));
    CHECK(test::readFile(real) == "new");
    // Mode kept.
    fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    writeFileAtomically(real, "again");
    CHECK((fs::status(real).permissions() & fs::perms::all) == (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    // A hard link sees the new content.
    fs::path hard = dir / "hard.svg";
    fs::create_hard_link(real, hard);
    writeFileAtomically(real, "shared");
    CHECK(test::readFile(hard) == "shared");
    CHECK(fs::hard_link_count(real) == 2);
    // Read-only: refused, kept.
    fs::path ro = dir / "ro.svg";
    test::writeFile(ro, "keep");
    fs::permissions(ro, fs::perms::owner_read);
    CHECK_THROWS_WITH(writeFileAtomically(ro, "x"), Catch::Contains("ro.svg: is read-only"));
    CHECK(test::readFile(ro) == "keep");
    // A device is written, not replaced.
    CHECK_NOTHROW(writeFileAtomically("/dev/null", "gone"));
    CHECK(fs::is_character_file("/dev/null"));
    // Standard output through /dev/stdout, when it is a pipe (its /proc link names no path).
    auto piped = test::runChartoon("profile " + q(face) + " -o /dev/stdout");
    CHECK(piped.status == 0);
    CHECK_THAT(piped.out, Catch::StartsWith("<?xml") && Catch::Contains("<chartoon-profile"));
    // No temporaries left behind.
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("a killed run leaves temporaries the next removes, and a signal removes a live one") {
    const fs::path dir = scratch("killed");
    fs::create_directories(dir);
    // A temporary of a process that no longer exists (pid numbers this high are not in use).
    fs::path stale = dir / ".out.svg.tmp-2147483646-1", live = dir / (".out.svg.tmp-" + std::to_string(::getpid()) + "-1");
    test::writeFile(stale, "x");
    test::writeFile(live, "y");
    writeFileAtomically(dir / "out.svg", "<svg/>");
    CHECK_FALSE(fs::exists(stale));
    CHECK(fs::exists(live)); // its writer (this process) is alive
    fs::remove(live);

    // SIGTERM during a long GIF export: the temporary goes with the process.
    const fs::path gif = dir / "long.gif";
    const std::string cmd = std::string(CHARTOON_CLI) + " render " + q(face) + " -a " + q(anim) + " --fps 50 --to 600 --size 200x250 -o " +
                            q(gif) + " >/dev/null 2>&1 & pid=$!; for i in $(seq 1 100); do ls -a " + q(dir) +
                            " | grep -q 'long.gif.tmp-' && break; sleep 0.05; done; kill -TERM $pid; wait $pid; echo $?";
    FILE* p = ::popen(cmd.c_str(), "r");
    REQUIRE(p);
    char buf[64] = {};
    REQUIRE(std::fgets(buf, sizeof buf, p));
    ::pclose(p);
    CHECK(std::atoi(buf) == 128 + SIGTERM);
    CHECK_FALSE(fs::exists(gif));
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("numbers are written briefly and read back exactly") {
    CHECK(formatNumber(DBL_MAX) == "1.7976931348623157e+308");
    CHECK(parseNumber(formatNumber(DBL_MAX)) == DBL_MAX);
    CHECK(formatNumber(1e-7) == "1e-07");
    CHECK(formatNumber(123.5) == "123.5");
    CHECK(formatNumber(1e15) == "1000000000000000");
}

TEST_CASE("validate takes animations and movie scripts, and the animation tools take a profile") {
    auto v = test::runChartoon("validate " + q(anim));
    CHECK(v.status == 0);
    fs::path profile = scratch("default.ctprofile");
    REQUIRE(test::runChartoon("profile " + q(face) + " -o " + q(profile)).status == 0);
    fs::path movie = scratch("m.ctmovie");
    auto s = test::runChartoon("sample " + q(anim) + " --fps 10 --face " + q(profile) + " -o " + q(movie));
    CHECK(s.status == 0);
    CHECK(test::runChartoon("validate " + q(movie)).status == 0);
    // Every parameter of the profile has a column.
    const std::string text = test::readFile(movie);
    CHECK_THAT(text, Catch::Contains("gaze.x"));
    CHECK_THAT(text, Catch::Contains("mouth.open"));
    auto op = test::runChartoon("op flip-value " + q(anim) + " --face " + q(profile) + " -o " + q(scratch("flipped.ctanim")));
    CHECK(op.status == 0);
    auto wrong = test::runChartoon("sample " + q(anim) + " --face " + q(anim) + " -o " + q(movie));
    CHECK(wrong.status == 2);
    CHECK_THAT(wrong.err, Catch::Contains("the face is a .ctface or a .ctprofile"));
}

TEST_CASE("limits: nesting hidden behind comments, processing instructions or declarations is still counted") {
    const std::string deep = nested("", "<a>", "</a>", 5000);
    // "<!-->" and "<?>" must not end themselves; end tags inside them must not lower the count.
    std::string closers;
    for (int i = 0; i < 5000; ++i) closers += "</a>";
    CHECK_THROWS_WITH(readXmlText("<r><!--" + closers + "-->" + deep + "</r>", "c.xml"), Catch::Contains("nested more than 256 deep"));
    CHECK_THROWS_WITH(readXmlText("<r><?>" + closers + "?>" + deep + "</r>", "p.xml"), Catch::Contains("nested more than 256 deep"));
    CHECK_THROWS_WITH(readXmlText("<!DOCTYPE x [ <!ENTITY e 'v'> ]><r/>", "d.xml"), Catch::Contains("d.xml:1: <!DOCTYPE> and other declarations are not allowed"));
    // A NUL character cannot be written back, so it is refused when read.
    CHECK_THROWS_WITH(readXmlText("<r a=\"x&#0;y\"/>", "n.xml"), Catch::Contains("n.xml:1: a NUL character"));
    // Element and attribute names with dots are written as they are.
    XmlDocument dotted = readXmlText("<r><a.b c.d=\"1\"/></r>", "dots.xml");
    XmlDocument back = readXmlText(writeXmlText(dotted.root), "back.xml");
    REQUIRE(back.root.children.size() == 1);
    CHECK(back.root.children[0].name == "a.b");
    CHECK(*back.root.children[0].attribute("c.d") == "1");
}

TEST_CASE("limits: a gzip bomb in an LLV recording is refused after 1 GiB of reading, in bounded memory", "[slow]") {
    // gzip members may follow each other in one file, and read as one stream: one member holds
    // the recording's header, and one small member of a whole 65,507-byte datagram of zeros is
    // repeated 17,000 times, 1.1 GiB unzipped from a file of about 1 MB.
    const fs::path bomb = scratch("bomb.gesichter");
    auto member = [](const std::string& bytes) {
        const fs::path tmp = test::outputDir() / "limits" / "member.gz";
        gzFile z = gzopen(tmp.c_str(), "wb9");
        REQUIRE(z);
        gzwrite(z, bytes.data(), static_cast<unsigned>(bytes.size()));
        gzclose(z);
        std::ifstream in(tmp, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string header = member(std::string("\x06\x00\x1e\x84\x80", 5)); // version 6, 2,000,000 datagrams
    const std::string datagram = member(std::string("\x00\x00\xff\xe3", 4) + std::string(65507, '\0'));
    {
        std::ofstream out(bomb, std::ios::binary);
        out << header;
        for (int i = 0; i < 17000; ++i) out << datagram;
    }
    REQUIRE(fs::file_size(bomb) < (4u << 20));
    // In 1 GiB of address space: the recording used to be unzipped whole into memory, its
    // buffer doubling past 2 GiB before the cap was checked.
    const std::string command = "ulimit -v 1048576; exec '" + std::string(CHARTOON_CLI) + "' channels " + q(bomb) + " 2>&1";
    FILE* pipe = ::popen(("bash -c \"" + command + "\"").c_str(), "r");
    REQUIRE(pipe);
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
    const int status = ::pclose(pipe);
    INFO(out);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_THAT(out, Catch::Contains("bomb.gesichter: the recording unzips to more than 1 GiB"));
}
