// Directions drawn for Monte Carlo estimates, and the keys of their random numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/vec3.h"

namespace cc {

// A direction about unit N with density cos θ/π, from (ξ1, ξ2) ∈ [0, 1)² (Malley's method: a
// uniform point on the unit disc lifted to the hemisphere).
inline Vec3 cosine_direction(const Vec3& N, double xi1, double xi2) {
    const Vec3 a = std::abs(N.x) > 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    const Vec3 t = normalize(cross(a, N));
    const Vec3 s = cross(N, t);
    const double radius = std::sqrt(xi1), phi = 2 * std::numbers::pi * xi2;
    const double z = std::sqrt(std::max(0.0, 1 - xi1));
    return normalize(t * (radius * std::cos(phi)) + s * (radius * std::sin(phi)) + N * z);
}

// The power heuristic's weight of a strategy of density p against one of density q, divided by
// p: w/p = p/(p² + q²) (Veach 1997, §9.2.4; Cycles' power_heuristic).
inline double power_weight_over_pdf(double p, double q) {
    return p / (p * p + q * q);
}

}  // namespace cc
