// Numbers to and from text, shortest round-trip digits: std::to_chars / std::from_chars for
// doubles, with a fallback where the standard library lacks them (the libc++ 13 of Debian's
// emscripten, which builds the browser player; docs/web.md). The fallback writes the same
// characters and accepts the same text as the standard functions.
#pragma once

#include <charconv>
#include <string>
#include <string_view>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace chartoon::detail {

// The fallback, compiled everywhere so that the native tests hold it to the standard
// functions (tests/unit/number_chars_tests.cpp).
// The fewest significant digits that read back as v (as to_chars finds them), then written in
// fixed notation when asked.
inline std::string fallbackShortestDigits(double v, bool fixed) {
    char buf[64];
    if (!std::isfinite(v)) {
        std::snprintf(buf, sizeof buf, "%e", v);
        return buf;
    }
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    if (!fixed) return buf; // "%.*e" is to_chars' scientific form: 1e-07, 1.5e+20
    std::string s(buf);     // [-]D[.DDD]e±XX
    const bool negative = s[0] == '-';
    if (negative) s.erase(0, 1);
    const auto e = s.find('e');
    const int exponent = std::atoi(s.c_str() + e + 1);
    std::string mantissa = s.substr(0, e);
    if (mantissa.size() > 1) mantissa.erase(1, 1); // the '.'
    std::string out;
    if (exponent >= 0) {
        const std::size_t whole = static_cast<std::size_t>(exponent) + 1;
        out = mantissa.size() <= whole ? mantissa + std::string(whole - mantissa.size(), '0')
                                       : mantissa.substr(0, whole) + "." + mantissa.substr(whole);
    } else {
        out = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + mantissa;
    }
    return negative ? "-" + out : out;
}

inline bool fallbackReadDouble(std::string_view s, double& out) {
    if (s.empty() || s[0] == '+') return false;
    for (char c : s)
        if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+')) return false;
    const std::string z(s);
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(z.c_str(), &end);
    if (end != z.c_str() + z.size()) return false;
    // Out of range either way is refused, as from_chars refuses it; a subnormal is kept.
    if (errno == ERANGE && (std::isinf(d) || d == 0)) return false;
    out = d;
    return true;
}

#if !defined(__EMSCRIPTEN__)

inline std::string standardShortestDigits(double v, bool fixed) {
    char buf[32];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, fixed ? std::chars_format::fixed : std::chars_format::scientific);
    return std::string(buf, p);
}

// The whole of `s` is a number (from_chars' rules: no '+', no spaces, no hex).
inline bool standardReadDouble(std::string_view s, double& out) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && p == s.data() + s.size();
}

inline std::string shortestDigits(double v, bool fixed) { return standardShortestDigits(v, fixed); }
inline bool readDouble(std::string_view s, double& out) { return standardReadDouble(s, out); }

#else

inline std::string shortestDigits(double v, bool fixed) { return fallbackShortestDigits(v, fixed); }
inline bool readDouble(std::string_view s, double& out) { return fallbackReadDouble(s, out); }

#endif

} // namespace chartoon::detail
