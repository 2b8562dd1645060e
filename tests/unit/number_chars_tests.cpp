// The browser build writes and reads numbers with a fallback (its libc++ has no floating-point
// to_chars/from_chars). Files must read and write the same in both builds: here the fallback is
// held to the standard functions, natively, digit for digit.
#include "../../sdk/src/number_chars.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

using namespace chartoon::detail;

namespace {
bool fixedFor(double v) {
    const double a = std::abs(v);
    return std::isfinite(v) && a >= 1e-6 && a < 1e16;
}
} // namespace

TEST_CASE("the number fallback writes what std::to_chars writes") {
    for (double v : {0.25, -0.5, 1000000.0, 1e-6, 9.999999e15, 1e16, 0.1, 1.0 / 3, 123.456, 5e-324, 1.7976931348623157e308, -2.5e-7, 100.0})
        CHECK(fallbackShortestDigits(v, fixedFor(v)) == standardShortestDigits(v, fixedFor(v)));
    // Random bit patterns and random short decimals, both forms.
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> near(-1000, 1000);
    int compared = 0;
    for (int i = 0; i < 100000; ++i) {
        double v = i % 2 ? std::bit_cast<double>(rng()) : std::round(near(rng) * 1000) / 1000;
        if (!std::isfinite(v)) continue;
        const bool fixed = fixedFor(v);
        const std::string a = fallbackShortestDigits(v, fixed), b = standardShortestDigits(v, fixed);
        if (a != b) FAIL_CHECK(v << ": fallback " << a << ", std " << b);
        double back = 0;
        if (!fallbackReadDouble(a, back) || back != v) FAIL_CHECK(a << " does not read back as " << v);
        ++compared;
    }
    CHECK(compared > 90000);
}

TEST_CASE("the number fallback accepts and refuses what std::from_chars does") {
    for (const char* text : {"0.25", "-1e-3", ".5", "1.", "1e5", "4.9e-324", "007", "-0"}) {
        double a = 0, b = 0;
        CHECK(fallbackReadDouble(text, a));
        CHECK(standardReadDouble(text, b));
        CHECK(a == b);
    }
    for (const char* text : {"", "+1", " 1", "1 ", "0x10", "1e400", "1e-400", "abc", "1,5", "--1", "1e"}) {
        double a = 0, b = 0;
        INFO(text);
        CHECK_FALSE(fallbackReadDouble(text, a));
        CHECK_FALSE(standardReadDouble(text, b));
    }
}
