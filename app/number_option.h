// The check of a floating-point option: a finite number in a closed range, or bad input (exit 2)
// naming the option, the value and the range. CLI11's Range lets NaN through (every comparison
// with NaN is false), so `--fail nan` or `--roughness nan` reached the command.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace cc::app {

inline std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// A finite number in [lo, hi]; hi = infinity for no upper bound.
inline CLI::Validator finite_number(double lo,
                                    double hi = std::numeric_limits<double>::infinity()) {
    const std::string range = std::isinf(hi)
                                  ? ">= " + number_text(lo)
                                  : "in [" + number_text(lo) + ", " + number_text(hi) + "]";
    return CLI::Validator(
        [lo, hi, range](const std::string& text) {
            double v = 0;
            const bool parsed = CLI::detail::lexical_cast(text, v);
            if (parsed && std::isfinite(v) && v >= lo && v <= hi) return std::string();
            return "got " + text + ", expected a finite number " + range;
        },
        "NUMBER " + range);
}

// An integer >= 0 (CLI's NonNegativeNumber would print the double range to 300 digits).
inline CLI::Validator non_negative_integer() {
    return CLI::Validator(
        [](const std::string& text) {
            long long v = 0;
            if (CLI::detail::lexical_cast(text, v) && v >= 0) return std::string();
            return "got " + text + ", expected an integer >= 0";
        },
        "INTEGER >= 0");
}

// A percentage: a finite number in [0, 100].
inline CLI::Validator percentage() {
    return finite_number(0, 100);
}

}  // namespace cc::app
