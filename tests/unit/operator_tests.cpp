// Every operator against hand-computed knots, run through the real operators plugin.
#include "test_support.hpp"

#include <chartoon/animation.hpp>
#include <chartoon/core/animation_document.hpp>
#include <chartoon/error.hpp>
#include <chartoon/operator.hpp>
#include <chartoon/parameter.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

namespace {

using Knots = std::vector<Knot>;

Animation two() {
    Animation a;
    a.channels.push_back({"a", {{0, 0}, {1, 1}, {2, 0}, {3, 1}}});
    a.channels.push_back({"b", {{0, 2}, {4, 2}}});
    return a;
}

Animation run(const std::string& op, Animation a, double t0, double t1, std::map<std::string, std::string> args = {},
              std::vector<std::string> channels = {}, const Profile* profile = nullptr, const Animation* source = nullptr,
              Animation* clip = nullptr) {
    const OperatorType* type = test::plugins().operatorType(op);
    REQUIRE(type);
    OperatorCall call;
    call.t0 = t0;
    call.t1 = t1;
    call.args = std::move(args);
    call.channels = std::move(channels);
    call.profile = profile;
    call.source = source;
    call.clip = clip;
    runOperator(*type, a, call);
    return a;
}

const Knots& knots(const Animation& a, const char* p) { return a.find(p)->knots; }

Profile profile() {
    Profile p;
    p.add({"a", "", "", -1, 0, 1, 0});
    p.add({"b", "", "", 0, 1, 5, 0});
    p.add({"brow.left.y", "", "", -1, 0, 1, 0});
    p.add({"brow.right.y", "", "", -1, 0, 1, 0});
    return p;
}

} // namespace

TEST_CASE("the plugin registers every operator with its schema") {
    for (const char* id : {"cut", "copy", "paste", "time-scale", "value-scale", "flip-time", "flip-value", "smooth", "tremble",
                           "sharpen", "speed", "exaggerate", "simplify", "combine", "shift", "insert-time"}) {
        INFO(id);
        const OperatorType* op = test::plugins().operatorType(id);
        REQUIRE(op);
        CHECK(op->pluginId == "chartoon.operators");
        CHECK_FALSE(op->description.empty());
    }
    CHECK(test::plugins().operatorType("paste")->arguments.size() == 4);
}

TEST_CASE("cut removes the slice, later knots move back, the clip holds it") {
    Animation clip;
    Animation a = run("cut", two(), 0.5, 1.5, {}, {"a"}, nullptr, nullptr, &clip);
    // Split at 0.5 (0.5) and 1.5 (0.5); what was at 1.5 follows at 0.5; 2 → 1, 3 → 2.
    CHECK(knots(a, "a") == Knots{{0, 0}, {0.5, 0.5}, {1, 0}, {2, 1}});
    CHECK(knots(a, "b") == Knots{{0, 2}, {4, 2}}); // not selected
    CHECK(knots(clip, "a") == Knots{{0, 0.5}, {0.5, 1}, {1, 0.5}});
}

TEST_CASE("copy fills the clip and changes nothing") {
    Animation clip;
    Animation a = run("copy", two(), 1, 2, {}, {}, nullptr, nullptr, &clip);
    CHECK(a == two());
    CHECK(knots(clip, "a") == Knots{{0, 1}, {1, 0}});
    CHECK(knots(clip, "b") == Knots{{0, 2}, {1, 2}});
}

TEST_CASE("paste puts the clip exactly inside the slice and the original exactly outside") {
    // The clip x: (0,10)→(1,20) pasted at t=1 over x: (0,0)→(4,4).
    Animation base;
    base.channels.push_back({"x", {{0, 0}, {4, 4}}});
    Animation clip;
    clip.channels.push_back({"x", {{0, 10}, {1, 20}}});
    Animation over = run("paste", base, 1, 1, {{"from", "clip"}}, {}, nullptr, &clip);
    const Channel& o = *over.find("x");
    CHECK(o.valueAt(0.5, 0) == Approx(0.5)); // the original before the slice
    CHECK(o.valueAt(1.5, 0) == Approx(15));  // the clip inside it
    CHECK(o.valueAt(3, 0) == Approx(3));     // the original after it
    // A step at each end: 1 → 10 at t=1, 20 → 2 at t=2.
    CHECK(o.knots == Knots{{0, 0}, {1, 1}, {1, 10}, {2, 20}, {2, 2}, {4, 4}});

    Animation ins = run("paste", base, 1, 1, {{"from", "clip"}, {"mode", "insert"}}, {}, nullptr, &clip);
    const Channel& i = *ins.find("x");
    CHECK(i.valueAt(1.5, 0) == Approx(15));
    // What was at t (t ≥ 1) is now at t + 1: the original's 2 (at t=2) is at t=3.
    CHECK(i.valueAt(3, 0) == Approx(2));
    CHECK(i.valueAt(5, 0) == Approx(4));
    CHECK(i.knots == Knots{{0, 0}, {1, 1}, {1, 10}, {2, 20}, {2, 1}, {5, 4}});

    // Mapped and mirrored pastes obey the same rule on their target channels.
    Animation side;
    side.channels.push_back({"brow.right.y", {{0, 0}, {4, 4}}});
    Animation leftClip;
    leftClip.channels.push_back({"brow.left.y", {{0, 10}, {1, 20}}});
    Animation mirrored = run("paste", side, 1, 1, {{"from", "x"}, {"mirror", "true"}}, {}, nullptr, &leftClip);
    CHECK(mirrored.find("brow.right.y")->knots == Knots{{0, 0}, {1, 1}, {1, 10}, {2, 20}, {2, 2}, {4, 4}});
    CHECK(mirrored.find("brow.left.y") == nullptr);
    Animation mapped = run("paste", base, 1, 1, {{"from", "x"}, {"map", "x=y"}, {"mode", "insert"}}, {}, nullptr, &clip);
    CHECK(mapped.find("x")->knots == Knots{{0, 0}, {4, 4}});
    CHECK(mapped.find("y")->knots == Knots{{1, 10}, {2, 20}}); // no original, no profile: the clip alone
}

TEST_CASE("paste holds a short clip channel to the clip's end, and fills an empty channel with the neutral") {
    Animation clip;
    clip.channels.push_back({"a", {{0, 5}, {0.5, 6}}});
    clip.channels.push_back({"b", {{0, 3}, {1, 3}}}); // the clip lasts 1 s
    Profile p = profile();
    Animation over = run("paste", two(), 1, 1, {{"from", "clip"}}, {}, &p, &clip);
    // a: 0→1 up to t=1, the clip 5→6 over [1, 1.5] held at 6 to t=2, then a as it was at 2 (0).
    CHECK(knots(over, "a") == Knots{{0, 0}, {1, 1}, {1, 5}, {1.5, 6}, {2, 6}, {2, 0}, {3, 1}});
    // b was 2 throughout: 2 up to 1, 3 over [1, 2], 2 again.
    CHECK(knots(over, "b") == Knots{{0, 2}, {1, 2}, {1, 3}, {2, 3}, {2, 2}, {4, 2}});
    Animation empty;
    empty.channels.push_back({"b", {}});
    Animation filled = run("paste", empty, 1, 1, {{"from", "clip"}}, {"b"}, &p, &clip);
    // b's neutral is 1: 1 before the slice, the clip inside, 1 after.
    CHECK(knots(filled, "b") == Knots{{1, 1}, {1, 3}, {2, 3}, {2, 1}});
}

TEST_CASE("mirrored parameter ids") {
    CHECK(mirrorParameterId("left.eye.open") == "right.eye.open");
    CHECK(mirrorParameterId("leftover.x") == "leftover.x");
}

TEST_CASE("time scale stretches the slice and moves later knots") {
    Animation a = run("time-scale", two(), 1, 2, {{"factor", "2"}}, {"a"});
    CHECK(knots(a, "a") == Knots{{0, 0}, {1, 1}, {3, 0}, {4, 1}});
    Animation c = run("time-scale", two(), 0, 2, {{"factor", "0.5"}}, {"a"});
    CHECK(knots(c, "a") == Knots{{0, 0}, {0.5, 1}, {1, 0}, {2, 1}});
}

TEST_CASE("value scale and flip are about the neutral, exaggerate is clamped per side") {
    Profile p = profile();
    Animation a = run("value-scale", two(), 0, 10, {{"factor", "3"}}, {}, &p);
    CHECK(knots(a, "a") == Knots{{0, 0}, {1, 3}, {2, 0}, {3, 3}});
    CHECK(knots(a, "b") == Knots{{0, 4}, {4, 4}}); // neutral 1: 1 + 3 × (2 − 1)
    Animation f = run("flip-value", two(), 0, 10, {}, {}, &p);
    CHECK(knots(f, "a") == Knots{{0, 0}, {1, -1}, {2, 0}, {3, -1}});
    CHECK(knots(f, "b") == Knots{{0, 0}, {4, 0}}); // 2·1 − 2 = 0, inside [0, 5]
    Animation e = run("exaggerate", two(), 0, 10, {{"factor", "3"}}, {}, &p);
    CHECK(knots(e, "a")[1].value == 1); // 3 × 1 clamped to the max
    CHECK(knots(e, "b")[0].value == Approx(4)); // normalized 0.25 → 0.75 of the way up to 5
}

TEST_CASE("insert time opens a gap the channel holds across; later knots move later") {
    // a at 1.5 s is 0.5 (between 1 and 2 s): held over the inserted second.
    Animation a = run("insert-time", two(), 1.5, 2.5, {}, {"a"});
    CHECK(knots(a, "a") == Knots{{0, 0}, {1, 1}, {1.5, 0.5}, {2.5, 0.5}, {3, 0}, {4, 1}});
    CHECK(knots(a, "b") == Knots{{0, 2}, {4, 2}}); // not selected
    // At a knot, with a length given: the knot stays, the rest moves by 2 s.
    Animation b = run("insert-time", two(), 1, std::numeric_limits<double>::infinity(), {{"length", "2"}});
    CHECK(knots(b, "a") == Knots{{0, 0}, {1, 1}, {3, 1}, {4, 0}, {5, 1}});
    CHECK(knots(b, "b") == Knots{{0, 2}, {1, 2}, {3, 2}, {6, 2}});
    // After a channel's end nothing changes: it holds anyway.
    CHECK(knots(run("insert-time", two(), 3, 4, {}, {"a"}), "a") == knots(two(), "a"));
    CHECK_THROWS_WITH(run("insert-time", two(), 1, std::numeric_limits<double>::infinity()), Catch::Contains("give the length"));
}

TEST_CASE("flip in time reverses the slice") {
    Animation a = run("flip-time", two(), 0, 3, {}, {"a"});
    CHECK(knots(a, "a") == Knots{{0, 1}, {1, 0}, {2, 1}, {3, 0}});
}

TEST_CASE("smooth averages neighbours, sharpen makes steps, simplify drops what a line covers") {
    Animation jerky;
    jerky.channels.push_back({"a", {{0, 0}, {1, 3}, {2, 0}, {3, 3}, {4, 0}}});
    Animation s = run("smooth", jerky, 0, 10, {{"radius", "1"}});
    CHECK(knots(s, "a") == Knots{{0, 1.5}, {1, 1}, {2, 2}, {3, 1}, {4, 1.5}});
    // Steps (two knots at one time, as a lip-sync shape's) are kept, and no average reaches
    // across one: a viseme that switches on at 1 s and off at 3 s stays a clean pulse, and the
    // jittery run between the steps is averaged among itself: (1 + 0.5) / 2, (1 + 0.5 + 1) / 3, …
    Animation shape;
    shape.channels.push_back({"v", {{0, 0}, {1, 0}, {1, 1}, {1.5, 0.5}, {2, 1}, {2.5, 0.5}, {3, 1}, {3, 0}, {4, 0}}});
    Animation ss = run("smooth", shape, 0, 10, {{"radius", "1"}});
    CHECK(knots(ss, "v") == Knots{{0, 0}, {1, 0}, {1, 1}, {1.5, 0.75}, {2, 2.0 / 3}, {2.5, 0.75}, {3, 1}, {3, 0}, {4, 0}});
    Animation sh = run("sharpen", two(), 0, 1, {});
    CHECK(knots(sh, "a") == Knots{{0, 0}, {0.5, 0}, {0.5, 1}, {1, 1}, {2, 0}, {3, 1}});
    Animation dense;
    dense.channels.push_back({"a", {{0, 0}, {1, 1}, {2, 2.001}, {3, 3}, {4, 0}}});
    Animation simple = run("simplify", dense, 0, 10, {{"tolerance", "0.01"}});
    CHECK(knots(simple, "a") == Knots{{0, 0}, {3, 3}, {4, 0}});
}

TEST_CASE("tremble is seeded, reproducible and stays in range") {
    Profile p = profile();
    Animation a = run("tremble", two(), 0, 1, {{"amplitude", "0.5"}, {"frequency", "4"}, {"seed", "7"}}, {"a"}, &p);
    Animation again = run("tremble", two(), 0, 1, {{"amplitude", "0.5"}, {"frequency", "4"}, {"seed", "7"}}, {"a"}, &p);
    Animation other = run("tremble", two(), 0, 1, {{"amplitude", "0.5"}, {"frequency", "4"}, {"seed", "8"}}, {"a"}, &p);
    CHECK(a == again);
    CHECK_FALSE(a == other);
    // Knots at 0, 0.25, …, 1 each within 0.5 of the original, within [-1, 1].
    int inside = 0;
    for (const auto& k : knots(a, "a")) {
        if (k.time > 1) continue;
        ++inside;
        CHECK(std::abs(k.value - two().find("a")->valueAt(k.time, 0)) <= 0.5);
        CHECK(k.value >= -1);
        CHECK(k.value <= 1);
    }
    CHECK(inside == 5);
}

TEST_CASE("speed changes the whole animation, shift moves a slice") {
    Animation fast = run("speed", two(), 0, 0, {{"factor", "2"}});
    CHECK(knots(fast, "a") == Knots{{0, 0}, {0.5, 1}, {1, 0}, {1.5, 1}});
    CHECK(knots(fast, "b") == Knots{{0, 2}, {2, 2}});
    Animation shifted = run("shift", two(), 1, 1, {{"by", "0.5"}}, {"a"});
    CHECK(knots(shifted, "a") == Knots{{0, 0}, {1.5, 1}, {2, 0}, {3, 1}});
    CHECK_THROWS_WITH(run("shift", two(), 0, 1, {{"by", "-1"}}), Catch::Contains("before 0"));
}

TEST_CASE("combine makes a channel from others") {
    Animation a = two();
    Animation mx = run("combine", a, 0, 4, {{"target", "c"}, {"sources", "a,b"}, {"mode", "max"}});
    CHECK(knots(mx, "c") == Knots{{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}});
    Animation sum = run("combine", a, 0, 4, {{"target", "c"}, {"sources", "a,b"}, {"mode", "sum"}, {"weights", "2,0.5"}});
    CHECK(knots(sum, "c") == Knots{{0, 1}, {1, 3}, {2, 1}, {3, 3}, {4, 3}});
    CHECK_THROWS_WITH(run("combine", a, 0, 4, {{"target", "c"}, {"sources", "a,zz"}}), Catch::Contains("no channel 'zz'"));
}

TEST_CASE("arguments are checked before the operator runs, a failure changes nothing") {
    Animation a = two();
    CHECK_THROWS_WITH(run("smooth", a, 0, 1, {{"radious", "2"}}), "operator 'smooth' has no argument 'radious' (it takes: radius, passes)");
    CHECK_THROWS_WITH(run("time-scale", a, 0, 1), Catch::Contains("needs the argument 'factor'"));
    CHECK_THROWS_WITH(run("time-scale", a, 0, 1, {{"factor", "fast"}}), Catch::Contains("must be a finite number, not 'fast'"));
    CHECK_THROWS_WITH(run("paste", a, 0, 1, {{"from", "x"}, {"mode", "merge"}}, {}, nullptr, &a), Catch::Contains("one of overwrite, insert"));
    CHECK_THROWS_WITH(run("cut", a, 2, 1), Catch::Contains("the slice ends (1 s) before it starts (2 s)"));
}

TEST_CASE("operators compose, and each is one undoable step") {
    core::AnimationDocument doc(two());
    const auto& reg = test::plugins();
    OperatorCall scale;
    scale.args = {{"factor", "2"}};
    scale.t0 = 1;
    scale.t1 = 2;
    doc.apply(*reg.operatorType("time-scale"), scale);
    OperatorCall flip;
    doc.apply(*reg.operatorType("flip-value"), flip);
    CHECK(knots(doc.animation(), "a") == Knots{{0, 0}, {1, -1}, {3, 0}, {4, -1}});
    CHECK(doc.undoDescription() == "Flip in value 0–end s");
    CHECK(doc.modified());
    doc.undo();
    CHECK(knots(doc.animation(), "a") == Knots{{0, 0}, {1, 1}, {3, 0}, {4, 1}});
    doc.undo();
    CHECK(doc.animation() == two());
    CHECK_FALSE(doc.modified());
    doc.redo();
    doc.redo();
    CHECK(knots(doc.animation(), "a")[3].value == -1);
    // A failing operator adds no step.
    OperatorCall bad;
    bad.args = {{"factor", "-1"}};
    CHECK_THROWS(doc.apply(*reg.operatorType("time-scale"), bad));
    CHECK(doc.undoDescription() == "Flip in value 0–end s");
}

TEST_CASE("operators on a real animation do what their names say") {
    Animation a = loadAnimation(std::filesystem::path(CHARTOON_SOURCE_DIR) / "repertoire/animations/default.ctanim");
    const double d = a.duration();
    Animation slow = run("speed", a, 0, 0, {{"factor", "0.5"}});
    CHECK(slow.duration() == Approx(2 * d));
    CHECK(slow.find("mouth.open")->valueAt(4.9, 0) == Approx(a.find("mouth.open")->valueAt(2.45, 0)));
    Animation back = run("flip-time", a, 0, d, {});
    CHECK(back.find("mouth.smile")->valueAt(d - 1.4, 0) == Approx(a.find("mouth.smile")->valueAt(1.4, 0)));
    Animation calm = run("value-scale", a, 0, d, {{"factor", "0.5"}}, {"mouth.open"});
    CHECK(calm.find("mouth.open")->valueAt(2.45, 0) == Approx(0.4));
    Animation clip;
    Animation cut = run("cut", a, 2, 3.2, {}, {}, nullptr, nullptr, &clip);
    CHECK(cut.duration() == Approx(d - 1.2));
    CHECK(clip.duration() == Approx(1.2));
    Animation pasted = run("paste", cut, 2, 2, {{"from", "clip"}, {"mode", "insert"}}, {}, nullptr, &clip);
    for (double t : {0.5, 2.45, 4.0, 5.5}) CHECK(pasted.find("mouth.open")->valueAt(t, 0) == Approx(a.find("mouth.open")->valueAt(t, 0)));
}
