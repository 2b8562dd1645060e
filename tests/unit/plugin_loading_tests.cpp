// Loading real plugins and test-only bad ones.
#include "test_support.hpp"

#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/plugin.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

fs::path badPlugin(const std::string& name) { return fs::path(CHARTOON_BAD_PLUGIN_DIR) / (name + ".so"); }

std::string rejection(const Registry& r, const fs::path& file) {
    for (const auto& rej : r.rejectedPlugins())
        if (rej.file == file.string()) return rej.reason;
    return "(not rejected)";
}

} // namespace

TEST_CASE("the first-party plugins load and register the four contour types") {
    Registry r;
    loadPlugins(r, defaultPluginDirectories());
    CHECK(r.rejectedPlugins().empty());
    for (const char* id : {"chartoon.polyline", "chartoon.polygon", "chartoon.ellipse", "chartoon.image"}) {
        INFO(id);
        const ComponentType* t = r.componentType(id);
        REQUIRE(t);
        CHECK(t->version == 1);
        CHECK_FALSE(t->displayName.empty());
        CHECK(t->category == "Contour");
        CHECK(t->pluginId == id);
    }
}

TEST_CASE("each bad plugin is refused with its reason, the good one loads") {
    Registry r;
    loadPlugins(r, defaultPluginDirectories());
    loadPlugins(r, {CHARTOON_BAD_PLUGIN_DIR});
    const std::string host = std::to_string(CHARTOON_ABI_MAJOR) + "." + std::to_string(CHARTOON_ABI_MINOR);
    CHECK_THAT(rejection(r, badPlugin("test-bad-abi")),
               Catch::Contains("built for CharToon ABI " + std::to_string(CHARTOON_ABI_MAJOR + 1) + ".0, this host has ABI " + host));
    CHECK_THAT(rejection(r, badPlugin("test-newer-minor")),
               Catch::Contains("newer CharToon ABI " + std::to_string(CHARTOON_ABI_MAJOR) + "." + std::to_string(CHARTOON_ABI_MINOR + 1)));
    CHECK_THAT(rejection(r, badPlugin("test-big-manifest")), Catch::Contains("larger than this host knows"));
    CHECK_THAT(rejection(r, badPlugin("test-throwing")), Catch::Contains("failed while registering: boom while registering"));
    CHECK_THAT(rejection(r, badPlugin("test-partial")), Catch::Contains("failed while registering"));
    CHECK_THAT(rejection(r, badPlugin("test-duplicate-type")),
               Catch::Contains("component type 'chartoon.polygon' is already registered by plugin 'chartoon.polygon'"));
    CHECK_THAT(rejection(r, badPlugin("test-no-manifest")), Catch::Contains("not a CharToon plugin"));
    CHECK(rejection(r, badPlugin("test-garbage")) == "not a shared library (it does not start with an ELF header)");
    CHECK_THAT(rejection(r, badPlugin("test-unresolved")), Catch::Contains("undefined symbol: chartoon_test_symbol_nobody_defines"));
    CHECK_THAT(rejection(r, badPlugin("test-small-struct")),
               Catch::Contains("component type 'test.small-struct' was registered with a 8-byte component type struct; this host reads " +
                               std::to_string(sizeof(ComponentType)) + " bytes"));
    // Nothing of the failed ones stayed behind; the real polygon is untouched.
    CHECK_FALSE(r.componentType("test.half-registered"));
    CHECK(r.componentType("chartoon.polygon")->pluginId == "chartoon.polygon");
    // The good one is there.
    REQUIRE(r.componentType("test.star"));
    bool found = false;
    for (const auto& p : r.loadedPlugins()) found = found || (p.id == "test.star" && p.version == "2.0");
    CHECK(found);
}

TEST_CASE("the same plugin found twice is loaded once") {
    Registry r;
    CHECK(loadPlugin(r, badPlugin("test-star")));
    CHECK_FALSE(loadPlugin(r, badPlugin("test-star")));
    CHECK_THAT(r.rejectedPlugins().back().reason, Catch::Contains("already loaded"));
}

TEST_CASE("a third-party type is read from a face, posed and drawn") {
    Registry r;
    loadPlugins(r, defaultPluginDirectories());
    REQUIRE(loadPlugin(r, badPlugin("test-star")));
    auto doc = readXmlText(test::faceXml("", R"(
  <component type="test.star" id="s"><points><point kind="frozen" x="50" y="50"/><point kind="frozen" x="50" y="10"/></points></component>)"),
                           "star.ctface");
    Face face = readFace(doc, r, ".");
    ParameterValues v(face.profile);
    Bounds b = pose(face, v).find("s")->bounds();
    CHECK(b.minY == Approx(10));
}

TEST_CASE("a component keeps its plugin loaded after the registry is gone") {
    ComponentPtr c;
    {
        Registry r;
        REQUIRE(loadPlugin(r, badPlugin("test-star")));
        c = r.create("test.star");
    }
    // The plugin's code is still mapped: its virtual functions still run.
    CHECK(c->typeId() == "test.star");
    ComponentPtr copy = clone(*c);
    c.reset();
    CHECK(copy->typeId() == "test.star");
    copy.reset(); // unloads here, after the destructor has returned
}

TEST_CASE("registering a type twice in one registry is refused") {
    Registry r;
    ComponentType t;
    t.id = "x";
    t.create = [] { return static_cast<Component*>(nullptr); };
    r.addComponentType(t);
    CHECK_THROWS_WITH(r.addComponentType(t), Catch::Contains("already registered"));
    CHECK_THROWS_WITH(r.create("x"), Catch::Contains("created nothing"));
    CHECK_THROWS_WITH(r.create("y"), Catch::Contains("unknown component type 'y'"));
    ComponentType bad;
    bad.id = "z";
    CHECK_THROWS_WITH(r.addComponentType(bad), Catch::Contains("no factory"));
}

TEST_CASE("a library without a manifest is refused from its file: its constructors never run") {
    const fs::path mark = test::outputDir() / "constructor-ran";
    fs::remove(mark);
    ::setenv("CHARTOON_TEST_CONSTRUCTOR_MARK", mark.c_str(), 1);
    Registry r;
    loadPlugins(r, {CHARTOON_BAD_PLUGIN_DIR});
    ::unsetenv("CHARTOON_TEST_CONSTRUCTOR_MARK");
    CHECK(rejection(r, badPlugin("test-constructor-no-manifest")) ==
          "not a CharToon plugin: it exports no 'chartoon_plugin_manifest' (read from the file; nothing of it was run)");
    CHECK_FALSE(fs::exists(mark));
    // A real plugin's manifest is found the same way, and it loads.
    CHECK(rejection(r, badPlugin("test-star")) == "(not rejected)");
}

TEST_CASE("relative folders in CHARTOON_PLUGIN_PATH are refused, and empty entries are not the working directory") {
    ::setenv("CHARTOON_PLUGIN_PATH", "::plugins:./here:", 1);
    const auto dirs = defaultPluginDirectories();
    ::unsetenv("CHARTOON_PLUGIN_PATH");
    Registry r;
    loadPlugins(r, dirs);
    std::vector<std::string> refused;
    for (const auto& rej : r.rejectedPlugins()) refused.push_back(rej.file + ": " + rej.reason);
    REQUIRE(refused.size() == 2);
    CHECK_THAT(refused[0], Catch::StartsWith("plugins: is a relative folder: CHARTOON_PLUGIN_PATH and plugin folders are absolute paths"));
    CHECK_THAT(refused[1], Catch::StartsWith("./here: is a relative folder"));
    CHECK(r.componentType("chartoon.polygon")); // the build's own folder still loads
}

TEST_CASE("CHARTOON_PLUGIN_PATH adds folders to the search path") {
    ::setenv("CHARTOON_PLUGIN_PATH", (std::string(CHARTOON_BAD_PLUGIN_DIR) + ":/no/such/dir").c_str(), 1);
    auto dirs = defaultPluginDirectories();
    ::unsetenv("CHARTOON_PLUGIN_PATH");
    REQUIRE(dirs.size() == 3);
    CHECK(dirs[1] == fs::weakly_canonical(CHARTOON_BAD_PLUGIN_DIR));
    // A folder that is not there is kept, so that loading says so instead of dropping it.
    CHECK(dirs[2] == "/no/such/dir");
    Registry r;
    loadPlugins(r, {dirs[2]});
    REQUIRE(r.rejectedPlugins().size() == 1);
    CHECK(r.rejectedPlugins()[0].file == "/no/such/dir");
    CHECK_THAT(r.rejectedPlugins()[0].reason, Catch::Contains("no such folder (named in CHARTOON_PLUGIN_PATH"));
}
