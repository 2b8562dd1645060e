// Drawing only what changed (docs/architecture.md, "Drawing only what changed"): the pixels a
// component can touch, worked out by hand; what differs between two frames; and a player's
// frames drawn change by change into one canvas, pixel for pixel the frames drawn whole.
#include "test_support.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/cairo_renderer.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/frame_damage.hpp>
#include <chartoon/pose.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;
namespace fs = std::filesystem;

namespace {

// A filled square with a 4-wide outline, its corners at (x, y) and (x + 20, y + 20).
PosedComponent square(int node, double x, double y, Colour fill = {200, 40, 40, 255}) {
    PosedComponent pc;
    pc.node = node;
    Drawable& d = pc.drawables.emplace_back();
    d.fill.moveTo({x, y});
    d.fill.lineTo({x + 20, y});
    d.fill.lineTo({x + 20, y + 20});
    d.fill.lineTo({x, y + 20});
    d.fill.close();
    d.strokeIsFill = true;
    d.style.filled = true;
    d.style.fill = fill;
    d.style.strokeWidth = 4;
    return pc;
}

Pose poseOf(std::vector<PosedComponent> components) {
    Pose p;
    p.components = std::move(components);
    return p;
}

} // namespace

TEST_CASE("the pixels a component can touch: its points, half its stroke, a pixel of antialiasing each side") {
    // (10, 10)–(30, 30), half the stroke out: 8–32; doubled by the view: 16–64; whole pixels
    // and one more each side: 15–65.
    const PixelRect r = devicePixels(square(0, 10, 10), Affine::scaling(2, 2));
    CHECK(r == PixelRect{15, 15, 65, 65});
    // A translated view moves it; an unstroked one is only its fill.
    CHECK(devicePixels(square(0, 10, 10), Affine::translation(0.5, 100)) == PixelRect{7, 107, 34, 133});
    PosedComponent unstroked = square(0, 10, 10);
    unstroked.drawables[0].style.strokeWidth = 0;
    CHECK(devicePixels(unstroked, Affine::identity()) == PixelRect{9, 9, 31, 31});
    // Nothing drawn, nothing touched.
    PosedComponent hidden = square(0, 10, 10);
    hidden.visible = false;
    CHECK(devicePixels(hidden, Affine::identity()).empty());
}

TEST_CASE("frame damage: the whole canvas first, then where a changed component was and is") {
    FrameDamage damage;
    const Affine view = Affine::scaling(2, 2);
    const std::vector<char> skip = {0, 1}; // node 1 is in the cached background
    CHECK(damage.update(poseOf({square(0, 10, 10), square(1, 60, 10)}), skip, view, 200, 100) == PixelRect{0, 0, 200, 100});
    // The same frame again: nothing.
    CHECK(damage.update(poseOf({square(0, 10, 10), square(1, 60, 10)}), skip, view, 200, 100).empty());
    // Moved 5 to the right: 15–65 before, 25–75 after.
    CHECK(damage.update(poseOf({square(0, 15, 10), square(1, 60, 10)}), skip, view, 200, 100) == PixelRect{15, 15, 75, 65});
    CHECK(damage.pixels(0) == PixelRect{25, 15, 75, 65});
    CHECK(damage.pixels(1).empty()); // skipped: never measured
    // Its colour alone: where it is.
    CHECK(damage.update(poseOf({square(0, 15, 10, {0, 0, 255, 255}), square(1, 60, 10)}), skip, view, 200, 100) == PixelRect{25, 15, 75, 65});
    // A component of the cached background is not the player's to draw.
    CHECK(damage.update(poseOf({square(0, 15, 10, {0, 0, 255, 255}), square(1, 0, 0)}), skip, view, 200, 100).empty());
    // Hidden: where it was. Shown again: where it is.
    Pose hidden = poseOf({square(0, 15, 10, {0, 0, 255, 255}), square(1, 0, 0)});
    hidden.components[0].visible = false;
    CHECK(damage.update(hidden, skip, view, 200, 100) == PixelRect{25, 15, 75, 65});
    CHECK(damage.update(poseOf({square(0, 15, 10), square(1, 0, 0)}), skip, view, 200, 100) == PixelRect{25, 15, 75, 65});
    // Partly off the canvas: cut at its edge (x 95–115, 93–117 with half the stroke, is
    // 186–234 on the canvas).
    CHECK(damage.update(poseOf({square(0, 95, 10), square(1, 0, 0)}), skip, view, 200, 100) == PixelRect{25, 15, 200, 65});
    // Another view, another size, a reset, another component in its place: all of it.
    CHECK(damage.update(poseOf({square(0, 95, 10), square(1, 0, 0)}), skip, Affine::scaling(3, 3), 200, 100) == PixelRect{0, 0, 200, 100});
    CHECK(damage.update(poseOf({square(0, 95, 10), square(1, 0, 0)}), skip, Affine::scaling(3, 3), 300, 100) == PixelRect{0, 0, 300, 100});
    damage.reset();
    CHECK(damage.update(poseOf({square(0, 95, 10), square(1, 0, 0)}), skip, Affine::scaling(3, 3), 300, 100) == PixelRect{0, 0, 300, 100});
    // A pose of another length (another face): all of it.
    CHECK(damage.update(poseOf({square(0, 95, 10)}), skip, Affine::scaling(3, 3), 300, 100) == PixelRect{0, 0, 300, 100});

    // Two drawn components trading places in the drawing order: both, where they are
    // (7–33 and 17–43).
    FrameDamage order;
    const std::vector<char> none;
    order.update(poseOf({square(0, 10, 10), square(1, 20, 10)}), none, Affine::identity(), 100, 100);
    CHECK(order.update(poseOf({square(1, 20, 10), square(0, 10, 10)}), none, Affine::identity(), 100, 100) == PixelRect{7, 7, 43, 33});

    // What is drawn again is drawn whole: a component the damage reaches into joins it
    // (B, 25–51, overlaps A, 7–33; C, 57–83, is clear of both).
    FrameDamage whole;
    whole.update(poseOf({square(0, 10, 10), square(1, 28, 10), square(2, 60, 10)}), none, Affine::identity(), 100, 100);
    CHECK(whole.update(poseOf({square(0, 10, 10, {0, 0, 0, 255}), square(1, 28, 10), square(2, 60, 10)}), none, Affine::identity(), 100, 100) ==
          PixelRect{7, 7, 51, 33});
    PixelRect reaching{50, 10, 58, 12};
    CHECK(whole.growToWhole(reaching)); // into B and C, and with B into A: all three whole
    CHECK(reaching == PixelRect{7, 7, 83, 33});
    PixelRect clear{0, 50, 100, 60};
    CHECK_FALSE(whole.growToWhole(clear));
}

TEST_CASE("a player drawing only what changed draws the frames it would draw whole") {
    const fs::path repertoire = fs::path(CHARTOON_SOURCE_DIR) / "repertoire";
    // The default face has a picture among its components; each face has its own animation.
    for (const char* name : {"default", "round", "long"}) {
        INFO(name);
        const Face face = loadFace(repertoire / "faces" / (std::string(name) + ".ctface"), test::plugins());
        const Animation motion = loadAnimation(repertoire / "animations" / (std::string(name) + ".ctanim"));
        REQUIRE(motion.duration() > 1);
        for (auto [w, h] : {std::pair{320, 400}, std::pair{641, 480}}) {
            FramePainter painter(face, w, h, face.background);
            RasterCanvas changes(w, h), whole(w, h);
            ParameterValues v(face.profile);
            Pose frame;
            long drawn = 0, frames = 0, smaller = 0;
            for (double t = 0; t <= motion.duration(); t += 1.0 / 25, ++frames) {
                motion.valuesAt(t, v);
                poseInto(face, v, frame, false, true);
                const PixelRect r = painter.paintChanges(frame, changes);
                painter.paint(frame, whole);
                drawn += r.area();
                smaller += r.area() < static_cast<long>(w) * h ? 1 : 0;
                const auto d = test::compareImages(changes, whole, 0, test::outputDir() / ("frame-damage-diff-" + std::string(name) + ".png"));
                INFO("t = " << t << ", drawn " << r.x0 << "," << r.y0 << "–" << r.x1 << "," << r.y1);
                INFO("largest " << d.largest);
                REQUIRE(d.differing == 0);
            }
            // Only the first frame needs the whole canvas; a face never moves everywhere at once.
            CHECK(smaller == frames - 1);
            CHECK(drawn < frames * static_cast<long>(w) * h / 2);
            // A frame like the last one draws nothing and leaves the canvas as it is.
            CHECK(painter.paintChanges(frame, changes).empty());
            CHECK(test::compareImages(changes, whole, 0, {}).differing == 0);
            // Drawn over, forgotten: the next is drawn whole and right.
            changes.clear(Colour{0, 255, 0, 255});
            painter.forget();
            CHECK(painter.paintChanges(frame, changes) == PixelRect{0, 0, w, h});
            CHECK(test::compareImages(changes, whole, 0, {}).differing == 0);
        }
    }
}

TEST_CASE("a painter refuses a canvas of another size") {
    const Face face = loadFace(fs::path(CHARTOON_SOURCE_DIR) / "repertoire/faces/round.ctface", test::plugins());
    FramePainter painter(face, 100, 120, face.background);
    RasterCanvas wrong(120, 100);
    CHECK_THROWS_WITH(painter.paintChanges(pose(face, ParameterValues(face.profile), false, true), wrong), Catch::Contains("100x120") && Catch::Contains("120x100"));
}
