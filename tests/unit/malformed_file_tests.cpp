// Every kind of broken file is refused with "file:line: message" and changes nothing.
// Each file in tests/data/malformed/ starts with a comment naming the line and the message
// it must produce:  <!-- expect 7: unknown component type 'chartoon.nope' -->
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>

#include <catch2/catch.hpp>

#include <regex>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

struct Expectation {
    int line = 0;
    std::string message;
};

Expectation expectationOf(const fs::path& file) {
    std::string text = test::readFile(file);
    std::smatch m;
    static const std::regex re(R"(expect (\d+): ([^\n]*?) ?-->)");
    if (!std::regex_search(text, m, re)) return {};
    return {std::stoi(m[1]), m[2]};
}

std::vector<fs::path> malformedFiles() {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(fs::path(CHARTOON_TEST_DATA_DIR) / "malformed"))
        if (e.path().extension() == ".ctface" || e.path().extension() == ".ctprofile") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST_CASE("there are malformed samples for every rule") {
    CHECK(malformedFiles().size() >= 30);
}

TEST_CASE("each malformed file gives its file:line: message and changes nothing") {
    Face document = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/default.ctface", test::plugins());
    const std::string before = writeXmlText(faceToXml(document, CHARTOON_SOURCE_DIR));
    for (const auto& file : malformedFiles()) {
        Expectation want = expectationOf(file);
        INFO(file.filename().string());
        REQUIRE(want.line > 0);
        const std::string bytes = test::readFile(file);
        std::string what;
        try {
            if (file.extension() == ".ctprofile") (void)loadProfile(file);
            else document = loadFace(file, test::plugins());
            FAIL("accepted a malformed file");
        } catch (const Error& e) {
            what = e.what();
        }
        const std::string prefix = file.string() + ":" + std::to_string(want.line) + ": ";
        CHECK(what.find(prefix) != std::string::npos);
        CHECK(what.find(want.message) != std::string::npos);
        INFO("message: " << what);
        // The open document and the file on disk are untouched.
        CHECK(writeXmlText(faceToXml(document, CHARTOON_SOURCE_DIR)) == before);
        CHECK(test::readFile(file) == bytes);
    }
}

TEST_CASE("several problems in one file are all reported") {
    std::string xml = test::faceXml(R"(<parameter id="a"/>)", R"(
  <component type="chartoon.polyline" id="x"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>
  <component type="chartoon.polyline" id="x"><points><point kind="frozen" x="0" y="0"/><point kind="frozen" x="1" y="1"/></points></component>
  <component type="chartoon.polyline" id="y"><points><point kind="master" x="0" y="0"><x param="nope" at-min="0" at-max="1"/></point><point kind="frozen" x="1" y="1"/></points></component>)");
    try {
        test::faceFromText(xml, "many.ctface");
        FAIL("accepted");
    } catch (const ErrorList& e) {
        INFO(e.what());
        REQUIRE(e.errors().size() == 2);
        CHECK(std::string(e.errors()[0].what()).find("many.ctface:6: duplicate component id 'x' (first used at line 5)") == 0);
        CHECK(std::string(e.errors()[1].what()).find("many.ctface:7: ") == 0);
        CHECK(std::string(e.errors()[1].what()).find("unknown parameter 'nope'") != std::string::npos);
    }
}
