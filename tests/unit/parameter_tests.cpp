// The min/neutral/max piecewise mapping and granularity (docs/architecture.md, "Model: parameters").
#include <chartoon/error.hpp>
#include <chartoon/parameter.hpp>

#include <catch2/catch.hpp>

using namespace chartoon;

TEST_CASE("normalized values are piecewise linear about the neutral") {
    Parameter p{"jaw", "", "", 0, 2, 10, 0};
    CHECK(p.normalized(2) == 0);
    CHECK(p.normalized(0) == -1);
    CHECK(p.normalized(1) == Approx(-0.5));
    CHECK(p.normalized(10) == 1);
    CHECK(p.normalized(6) == Approx(0.5)); // (6-2)/(10-2)
    CHECK(p.normalized(-5) == -1);         // clamped
    CHECK(p.normalized(99) == 1);
}

TEST_CASE("the same animation value drives different ranges") {
    // min → low end, neutral → rest, max → high end.
    CHECK(mapPiecewise(-1, 80, 100, 130) == 80);
    CHECK(mapPiecewise(0, 80, 100, 130) == 100);
    CHECK(mapPiecewise(1, 80, 100, 130) == 130);
    CHECK(mapPiecewise(-0.5, 80, 100, 130) == 90);
    CHECK(mapPiecewise(0.5, 80, 100, 130) == 115);
    // A range may run downwards (a brow that rises as y decreases).
    CHECK(mapPiecewise(1, 110, 100, 70) == 70);
    // Widening the range exaggerates the motion.
    CHECK(mapPiecewise(0.5, 80, 100, 160) == 130);
}

TEST_CASE("granularity snaps from the neutral and stays inside the range") {
    Parameter p{"blush", "", "", 0, 0, 1, 0.25};
    CHECK(p.quantize(0.3) == Approx(0.25));
    CHECK(p.quantize(0.4) == Approx(0.5));
    CHECK(p.quantize(0.9) == Approx(1));
    CHECK(p.quantize(7) == 1);
    Parameter q{"odd", "", "", -1, 0.1, 1, 0.3};
    CHECK(q.quantize(0.95) == Approx(1)); // 0.1 + 3*0.3 = 1.0
    CHECK(q.quantize(-1) == Approx(-0.8)); // 0.1 - 3*0.3; -1.1 would leave the range
    CHECK(q.normalized(0.1) == 0);
}

TEST_CASE("fromNormalized inverts normalized") {
    Parameter p{"x", "", "", -2, 1, 5, 0};
    for (double v : {-2.0, -0.5, 1.0, 3.0, 5.0}) CHECK(p.fromNormalized(p.normalized(v)) == Approx(v));
    CHECK(p.fromNormalized(3) == 5);
}

TEST_CASE("a parameter whose neutral is its min has no lower half") {
    Parameter p{"open", "", "", 0, 0, 1, 0};
    CHECK(p.normalized(-1) == 0);
    CHECK(p.normalized(0.5) == Approx(0.5));
}

TEST_CASE("invalid parameters and duplicates are refused") {
    Profile prof;
    prof.add({"a", "", "", -1, 0, 1, 0});
    CHECK_THROWS_WITH(prof.add({"a", "", "", -1, 0, 1, 0}), Catch::Contains("declared twice"));
    CHECK_THROWS_WITH(prof.add({"b", "", "", 1, 0, -1, 0}), Catch::Contains("must be below max"));
    CHECK_THROWS_WITH(prof.add({"c", "", "", -1, 2, 1, 0}), Catch::Contains("outside"));
    CHECK_THROWS_WITH(prof.add({"d", "", "", -1, 0, 1, -1}), Catch::Contains("step"));
    CHECK(prof.size() == 1);
}

TEST_CASE("parameter values start at the neutral and know the profile") {
    Profile prof;
    prof.add({"a", "", "", -1, 0.5, 1, 0});
    prof.add({"b", "", "", 0, 0, 3, 0});
    ParameterValues v(prof);
    CHECK(v.get("a") == 0.5);
    v.set("b", 2);
    CHECK(v.at(1) == 2);
    CHECK_THROWS_AS(v.set("zzz", 1), Error);
    v.resetToNeutral();
    CHECK(v.get("b") == 0);
}
