// The neighbouring doubles of x, as std::nextafter(x, ±INFINITY) gives them, without its libm
// call: the shadow-ray callbacks need one per ray, and nextafter was a tenth of a frame.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cc {

// Stepping the bit pattern by one moves to the adjacent double of the same sign (IEEE 754
// orders finite doubles of one sign like their bit patterns); zero and infinities are the
// edges.
inline double next_double_up(double x) {
    if (std::isnan(x) || x == std::numeric_limits<double>::infinity()) return x;
    if (x == 0) return std::numeric_limits<double>::denorm_min();
    const auto bits = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0 ? bits + 1 : bits - 1);
}

inline double next_double_down(double x) {
    return -next_double_up(-x);
}

}  // namespace cc
