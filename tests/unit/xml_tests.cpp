// The XML layer: line numbers, typed attributes with clear messages, atomic writes.
#include <chartoon/error.hpp>
#include <chartoon/xml.hpp>

#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace chartoon;

TEST_CASE("every element knows its line, through comments and multi-line tags") {
    auto doc = readXmlText("<?xml version=\"1.0\"?>\n<!-- a\ncomment -->\n<root a=\"1\">\n  <child\n    b=\"x\"/>\n  <child b=\"&lt;\"/>\n</root>\n", "t.xml");
    CHECK(doc.root.name == "root");
    CHECK(doc.root.line == 4);
    REQUIRE(doc.root.children.size() == 2);
    CHECK(doc.root.children[0].line == 5);
    CHECK(doc.root.children[1].line == 7);
    CHECK(*doc.root.children[1].attribute("b") == "<");
    CHECK_FALSE(doc.root.has("chartoon-source-line"));
}

TEST_CASE("malformed XML gives file and line") {
    try {
        readXmlText("<root>\n<a>\n<b c=></b>\n</a>\n</root>\n", "bad.xml");
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.file() == "bad.xml");
        CHECK(e.line() == 3);
        CHECK(std::string(e.what()).rfind("bad.xml:3: not well-formed XML", 0) == 0);
    }
    CHECK_THROWS_WITH(readXmlText("just text", "t.xml"), Catch::Contains("t.xml"));
}

TEST_CASE("typed attributes fail with the element's line") {
    auto doc = readXmlText("<root>\n<p x=\"abc\" n=\"2.5\" b=\"maybe\"/>\n</root>", "f.xml");
    XmlReader r(doc.file);
    const XmlElement& p = doc.root.children[0];
    CHECK_THROWS_WITH(r.requireNumber(p, "x"), "f.xml:2: <p> attribute 'x' must be a number, not 'abc'");
    CHECK_THROWS_WITH(r.requireNumber(p, "y"), "f.xml:2: <p> needs the attribute 'y'");
    CHECK_THROWS_WITH(r.integer(p, "n", 0), Catch::Contains("whole number"));
    CHECK_THROWS_WITH(r.boolean(p, "b", false), Catch::Contains("true or false"));
    CHECK(r.number(p, "n", 0) == 2.5);
}

TEST_CASE("numbers round-trip in their shortest form") {
    for (double v : {0.1, 1.0 / 3, 123456.789, -2.5e-7, 1e21}) CHECK(*parseNumber(formatNumber(v)) == v);
    CHECK(formatNumber(0.1) == "0.1");
    CHECK(formatNumber(-0.0) == "0");
    CHECK_FALSE(parseNumber("1.5x"));
    CHECK_FALSE(parseNumber("nan"));
    CHECK_FALSE(parseNumber(""));
    CHECK(*parseNumber(" +2 ") == 2);
}

TEST_CASE("write then read keeps attributes in order") {
    XmlElement root("a");
    root.set("z", "1").set("y", 2.5);
    root.addChild("b").set("q", "x&y");
    auto text = writeXmlText(root);
    auto back = readXmlText(text, "mem");
    CHECK(back.root.attributes[0].first == "z");
    CHECK(back.root.attributes[1].second == "2.5");
    CHECK(*back.root.children[0].attribute("q") == "x&y");
}

TEST_CASE("atomic writes replace the file and leave no temporary behind") {
    auto dir = test::outputDir() / "atomic";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto f = dir / "x.txt";
    writeFileAtomically(f, "one");
    writeFileAtomically(f, "two");
    CHECK(test::readFile(f) == "two");
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
    CHECK(files == 1);
    CHECK_THROWS_AS(writeFileAtomically(dir / "no-such-dir" / "x.txt", "three"), Error);
}

TEST_CASE("a deep document is written and read back whole") {
    // 200 levels (under the depth limit of 256): written without copying subtrees per level.
    XmlElement root("chartoon-animation");
    XmlElement* at = &root;
    for (int i = 0; i < 200; ++i) at = &at->addChild("level").set("n", i);
    at->text = "bottom";
    const std::string text = writeXmlText(root);
    XmlDocument back = readXmlText(text, "deep.xml");
    const XmlElement* e = &back.root;
    int depth = 0;
    while (!e->children.empty()) {
        e = &e->children.front();
        ++depth;
    }
    CHECK(depth == 200);
    CHECK(e->text == "bottom");
    CHECK(*e->attribute("n") == "199");
}
