// Parts: reading, making from a selection, inserting with placement, flip and prefix, and
// malformed part files.
#include "test_support.hpp"

#include <chartoon/core/document.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

#include <regex>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

fs::path feature(const char* name) { return fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features" / name; }

core::Document blank() {
    return core::Document(test::faceFromText(test::faceXml("", "")));
}

} // namespace

TEST_CASE("every repertoire feature loads, and the library lists them") {
    core::PartLibrary lib({fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features"}, test::outputDir() / "no-user-library");
    lib.scan(test::plugins());
    CHECK(lib.problems().empty());
    std::vector<std::string> names;
    for (const auto& e : lib.entries()) names.push_back(e.name);
    for (const char* want : {"brow-updown", "brow-joint", "brow-edge", "upper-lip-edge", "mouth", "eye"})
        CHECK(std::find(names.begin(), names.end(), want) != names.end());
    for (const auto& e : lib.entries()) CHECK_FALSE(e.description.empty());
}

TEST_CASE("inserting places, scales, flips and prefixes a part") {
    Part part = loadPart(feature("brow-updown.ctpart"), test::plugins());
    CHECK(part.origin == Point{0, 0});
    core::Document doc = blank();
    core::InsertOptions o;
    o.at = {100, 80};
    o.scale = 2;
    o.flip = 'h';
    o.prefix = "left.";
    std::string id = core::insertPart(doc, part, o, test::plugins());
    CHECK(id == "left.brow-updown");
    const Face& f = doc.face();
    REQUIRE(f.profile.find("left.brow.y"));
    CHECK_FALSE(f.profile.find("brow.y"));
    REQUIRE(f.find("left.brow"));
    ParameterValues v(f.profile);
    Pose p = pose(f, v);
    const auto& pts = p.find("left.brow")->points;
    CHECK(pts[0] == Point{164, 92}); // (-32, 6) × (-2, 2) + (100, 80)
    CHECK(pts[1] == Point{100, 68});
    v.set("left.brow.y", 1); // middle up by 16 in the part, 32 on the face; the slaves follow
    Pose up = pose(f, v);
    CHECK(up.find("left.brow")->points[1].y == Approx(36));
    CHECK(up.find("left.brow")->points[0].y == Approx(60));
    CHECK(doc.history().undoDescription() == "Insert brow-updown as left.brow-updown");
}

TEST_CASE("two eyes from one feature get their own parameters, slave references follow the prefix") {
    Part eye = loadPart(feature("eye.ctpart"), test::plugins());
    core::Document doc = blank();
    core::InsertOptions o;
    o.prefix = "left.";
    o.at = {60, 100};
    core::insertPart(doc, eye, o, test::plugins());
    o.prefix = "right.";
    o.at = {140, 100};
    o.flip = 'h';
    core::insertPart(doc, eye, o, test::plugins());
    const Face& f = doc.face();
    for (const char* id : {"left.eye.open", "left.gaze.x", "right.eye.open", "right.gaze.y"}) CHECK(f.profile.find(id));
    CHECK(f.find("right.lid")->points[1].master == "right.white/lid");
    ParameterValues v(f.profile);
    v.set("left.eye.open", 0);
    Pose p = pose(f, v);
    CHECK_FALSE(p.find("left.iris")->visible);
    CHECK(p.find("right.iris")->visible);
    // Closed: the white's top drops from -24 to -1; the lid (2 above it) follows by as much.
    CHECK(p.find("left.lid")->points[1].y == Approx(100 - 3));
}

TEST_CASE("a shared parameter must match, a taken id is refused, nothing changes on failure") {
    Part mouth = loadPart(feature("mouth.ctpart"), test::plugins());
    Part lip = loadPart(feature("upper-lip-edge.ctpart"), test::plugins());
    core::Document doc = blank();
    core::InsertOptions o;
    core::insertPart(doc, mouth, o, test::plugins());
    core::insertPart(doc, lip, o, test::plugins()); // shares mouth.smile: same range
    // The mouth's smile, opening, width and upper lip, and the edge lip's own lip.upper.up.
    CHECK(doc.face().profile.size() == 5);
    const std::string before = writeXmlText(faceToXml(doc.face(), "."));
    CHECK_THROWS_WITH(core::insertPart(doc, mouth, o, test::plugins()), Catch::Contains("already has a component 'lips'"));
    Part changed = mouth;
    Parameter smile = *changed.parameters.find("mouth.smile");
    smile.max = 2;
    changed.parameters.replace(*changed.parameters.indexOf("mouth.smile"), smile);
    o.prefix = "other.";
    core::insertPart(doc, changed, o, test::plugins()); // fine with a prefix
    o.prefix = "";
    o.id = "x";
    CHECK_THROWS_WITH(core::insertPart(doc, changed, o, test::plugins()), Catch::Contains("another range"));
    CHECK(doc.history().undoCount() == 3);
    doc.undo();
    CHECK(writeXmlText(faceToXml(doc.face(), ".")) == before);
}

TEST_CASE("a selection becomes a part with the parameters it uses") {
    Face face = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    Part part = makePart(face, {"eye.left.white", "pupil.left", "lid.left"}, "my eye");
    std::vector<std::string> ids;
    for (const auto& p : part.parameters.parameters()) ids.push_back(p.id);
    std::sort(ids.begin(), ids.end());
    CHECK(ids == std::vector<std::string>{"eye.left.open", "gaze.x", "gaze.y"});
    CHECK(part.origin.x == Approx(145)); // the centre of their rest bounds
    // Saved and read back, it is the same part.
    auto file = test::outputDir() / "my-eye.ctpart";
    savePart(part, file);
    Part back = loadPart(file, test::plugins());
    CHECK(back.components.size() == 3);
    CHECK(back.origin.x == Approx(part.origin.x));
    // A slave whose master is left out cannot travel alone.
    CHECK_THROWS_WITH(makePart(face, {"lid.left"}, "lid"), Catch::Contains("master 'eye.left.white/lid' is outside the selection"));
}

TEST_CASE("a part made from inside a flipped composite takes the flip along") {
    Part eye = loadPart(feature("eye.ctpart"), test::plugins());
    core::Document doc = blank();
    core::InsertOptions o;
    o.at = {100, 100};
    o.flip = 'h';
    core::insertPart(doc, eye, o, test::plugins());
    Part lidOnly = makePart(doc.face(), {"white", "lid"}, "lid");
    // The lid's left end (-32, 0) lies on the right once flipped: at x = 132.
    Face f = partAsFace(lidOnly);
    ParameterValues v(f.profile);
    Pose p = pose(f, v);
    const auto& pts = p.find("lid")->points;
    CHECK(pts[0].x > pts[2].x);
}

TEST_CASE("each malformed part file gives its file:line: message") {
    for (const auto& e : fs::directory_iterator(fs::path(CHARTOON_TEST_DATA_DIR) / "malformed-parts")) {
        INFO(e.path().filename().string());
        std::string text = test::readFile(e.path());
        std::smatch m;
        REQUIRE(std::regex_search(text, m, std::regex(R"(expect (\d+): ([^\n]*?) ?-->)")));
        try {
            loadPart(e.path(), test::plugins());
            FAIL("accepted");
        } catch (const Error& err) {
            std::string what = err.what();
            INFO(what);
            CHECK(what.find(e.path().string() + ":" + std::string(m[1]) + ": ") != std::string::npos);
            CHECK(what.find(m[2]) != std::string::npos);
        }
    }
}

TEST_CASE("a selection saved into the user library is listed there and inserts again") {
    auto user = test::outputDir() / "user-library";
    fs::remove_all(user);
    core::Document doc = core::Document::open(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    Part part = makePart(doc.face(), {"mouth", "mouth.inside"}, "my mouth");
    core::PartLibrary lib({fs::path(CHARTOON_SOURCE_DIR) / "repertoire/features"}, user);
    fs::path file = lib.saveToUser(part);
    CHECK(file == user / "my-mouth.ctpart");
    lib.scan(test::plugins());
    const core::LibraryEntry* e = lib.find("my mouth");
    REQUIRE(e);
    CHECK(e->user);
    core::Document blank(test::faceFromText(test::faceXml("", "")));
    core::InsertOptions o;
    o.at = {100, 100};
    o.prefix = "b.";
    core::insertPart(blank, loadPart(e->file, test::plugins()), o, test::plugins());
    CHECK(blank.face().find("b.mouth"));
    CHECK(blank.face().profile.find("b.mouth.open"));
    // The selection's slaves in mouth.inside still follow the prefixed mouth.
    CHECK(blank.face().find("b.mouth.inside")->points[0].master == "b.mouth/corner.left");
}
