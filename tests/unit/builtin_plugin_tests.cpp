// Plugins linked in instead of loaded (the browser build's way): registered with the same
// checks as a plugin file, refused with the same reasons.
#include <chartoon/builtin_plugins.hpp>
#include <chartoon/registry.hpp>

#include <catch2/catch.hpp>

#include <algorithm>

using namespace chartoon;

TEST_CASE("plugins linked into a program are registered with the loader's checks") {
    Registry r;
    CHECK(loadBuiltinPlugins(r) == 1);
    REQUIRE(r.loadedPlugins().size() == 1);
    const LoadedPlugin& p = r.loadedPlugins()[0];
    CHECK(p.id == "test.builtin");
    CHECK(p.version == "1.0");
    CHECK(p.file == "built in");
    CHECK(p.types == std::vector<std::string>{"test.builtin-dot"});
    CHECK(r.create("test.builtin-dot") != nullptr);

    // The wrong ones are refused, each with its reason, and leave nothing behind.
    REQUIRE(r.rejectedPlugins().size() == 2);
    auto reason = [&](const std::string& text) {
        return std::any_of(r.rejectedPlugins().begin(), r.rejectedPlugins().end(),
                           [&](const RejectedPlugin& x) { return x.file == "built in" && x.reason.find(text) != std::string::npos; });
    };
    CHECK(reason("built for CharToon ABI 99.0"));
    CHECK(reason("plugin 'test.builtin-throws' failed while registering: out of ideas"));
    CHECK(r.componentType("test.builtin-half") == nullptr);

    // Twice into one registry: the second time each is already there.
    CHECK(loadBuiltinPlugins(r) == 0);
    CHECK(reason("plugin 'test.builtin' is already loaded from built in"));
}
