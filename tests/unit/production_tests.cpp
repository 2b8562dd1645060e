// The paper's productions as the issue asks for them: Nine Faces of 6 to 12 parameters built
// from the repertoire, each with its instance of one timeline; Line Heads of polylines only;
// Lily of 90 parameters or more with 30 s of animation or more; the Performer trio's faces all
// driven by one map; and every scene opening as the player opens it.
#include "test_support.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/component.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/player/scene.hpp>
#include <chartoon/player/scene_player.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

const fs::path productions = fs::path(CHARTOON_SOURCE_DIR) / "repertoire/productions";

std::vector<fs::path> faces(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".ctface") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// Every leaf component's type id, composites walked into.
void leafTypes(const Component& c, std::vector<std::string>& out) {
    const auto kids = c.children();
    if (!kids.empty()) {
        for (const auto& k : kids) leafTypes(*k, out);
        return;
    }
    out.push_back(c.type().id);
}

// The animation drives only the face's parameters, and at least `least` of them.
void drivesItsFace(const Animation& a, const Face& f, std::size_t least) {
    CHECK(a.channels.size() >= least);
    for (const auto& c : a.channels) {
        INFO(c.parameter);
        CHECK(f.profile.find(c.parameter));
    }
}

} // namespace

TEST_CASE("productions: Nine Faces are nine faces of 6 to 12 parameters, from the repertoire's features, each with its instance of one timeline") {
    const auto files = faces(productions / "nine-faces/faces");
    REQUIRE(files.size() == 9);
    std::vector<Animation> animations;
    for (const auto& file : files) {
        INFO(file);
        const Face f = loadFace(file, test::plugins());
        CHECK(f.profile.size() >= 6);
        CHECK(f.profile.size() <= 12);
        // Built from the repertoire: its parts are the repertoire's feature variants.
        int parts = 0;
        for (const auto& c : f.components()) {
            const auto part = c->property("part");
            if (part && (part->rfind("eyes-", 0) == 0 || part->rfind("brows-", 0) == 0 || part->rfind("mouths-", 0) == 0 || part->rfind("noses-", 0) == 0 ||
                         part->rfind("ears-", 0) == 0))
                ++parts;
        }
        CHECK(parts >= 3);
        const Animation a = loadAnimation(productions / "nine-faces/animations" / (file.stem().string() + ".ctanim"));
        drivesItsFace(a, f, 6);
        CHECK(a.duration() > 15);
        animations.push_back(a);
    }
    // One timeline, nine instances: the same shape of time, not nine copies.
    CHECK(animations[0].find("mouth.smile")->knots != animations[1].find("mouth.smile")->knots);
}

TEST_CASE("productions: Line Heads are drawn with polylines only, and animated") {
    const auto files = faces(productions / "line-heads/faces");
    REQUIRE(files.size() >= 3);
    for (const auto& file : files) {
        INFO(file);
        const Face f = loadFace(file, test::plugins());
        std::vector<std::string> types;
        for (const auto& c : f.components()) leafTypes(*c, types);
        CHECK_FALSE(types.empty());
        CHECK(std::all_of(types.begin(), types.end(), [](const std::string& t) { return t == "chartoon.polyline"; }));
        drivesItsFace(loadAnimation(productions / "line-heads/animations" / (file.stem().string() + ".ctanim")), f, 6);
    }
}

TEST_CASE("productions: Lily has 90 parameters or more and an animation of 30 s or more that moves them") {
    const Face lily = loadFace(productions / "lily/lily.ctface", test::plugins());
    CHECK(lily.profile.size() >= 90);
    for (const char* id : {"head.turn", "head.nod", "left.eye.open", "right.gaze.x", "mouth.open", "tongue.out", "left.cheek.blush", "lock01.lock.sway", "lock24.lock.lift"})
        CHECK(lily.profile.find(id));
    const Animation a = loadAnimation(productions / "lily/lily.ctanim");
    CHECK(a.duration() >= 30);
    // Nearly all of her is animated, and each channel moves.
    drivesItsFace(a, lily, 85);
    for (const auto& c : a.channels) {
        INFO(c.parameter);
        const auto [lo, hi] = std::minmax_element(c.knots.begin(), c.knots.end(), [](const Knot& x, const Knot& y) { return x.value < y.value; });
        CHECK(hi->value > lo->value);
    }
}

TEST_CASE("productions: every production's scene opens, its faces and sources read, the Performer trio's three faces on one map") {
    for (const char* s : {"nine-faces/nine-faces.ctscene", "line-heads/line-heads.ctscene", "performer-trio/performer-trio.ctscene"}) {
        INFO(s);
        Diagnostics warnings;
        player::Scene scene = player::loadScene(productions / s, &warnings);
        if (std::string(s).find("trio") != std::string::npos) {
            REQUIRE(scene.faces.size() == 3);
            for (const auto& f : scene.faces) {
                REQUIRE(f.sources.size() == 1);
                CHECK(f.sources[0].map == scene.faces[0].sources[0].map);
            }
        }
        // Live inputs stay shut in a test: the scene is opened as `render` opens it.
        CHECK_NOTHROW(player::ScenePlayer(test::plugins(), scene, {}, &warnings));
    }
    // The trio with the real take in the performer's place, as render.sh plays it.
    const fs::path take = fs::path(CHARTOON_REALDATA_DIR) / "livelinkface-jmtechart/MySlate_3_Jason_Millers_iPhone.csv";
    INFO("the real data must be there (CI has ../shared/realdata): " << take);
    REQUIRE(fs::exists(take));
    player::ScenePlayerOptions o;
    o.inputFiles["performer"] = take.string();
    player::ScenePlayer trio(test::plugins(), player::loadScene(productions / "performer-trio/performer-trio.ctscene"), o);
    CHECK(trio.duration() > 5);
}
