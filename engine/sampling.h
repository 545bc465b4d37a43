// Directions drawn for Monte Carlo estimates, and the keys of their random numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

// A point of [0, 1)².
struct Uniform2 {
    double x1, x2;
};

// i's 32 bits in reverse order.
inline std::uint32_t reverse_bits_32(std::uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x00ff00ffU) << 8) | ((i & 0xff00ff00U) >> 8);
    i = ((i & 0x0f0f0f0fU) << 4) | ((i & 0xf0f0f0f0U) >> 4);
    i = ((i & 0x33333333U) << 2) | ((i & 0xccccccccU) >> 2);
    return ((i & 0x55555555U) << 1) | ((i & 0xaaaaaaaaU) >> 1);
}

// The base-2 radical inverse Φ2(i): i's bits mirrored about the binary point.
inline double radical_inverse_2(std::uint32_t i) {
    return reverse_bits_32(i) * 0x1.0p-32;
}

// Point i of the n-point Hammersley set (i/n, Φ2(i)) shifted by `shift` modulo 1 (a
// Cranley–Patterson rotation; pbrt-v4 §8.6.2 and §8.7). With a uniform shift each point is
// uniform on [0, 1)², so an average over the n points is unbiased, and the n points stratify the
// square: every column of width 1/n holds one, and for n = 2^m every dyadic box of area 1/n.
inline Uniform2 rotated_hammersley(std::uint32_t i, std::uint32_t n, const Uniform2& shift) {
    const auto wrap = [](double x) { return x < 1 ? x : x - 1; };
    return {wrap(static_cast<double>(i) / n + shift.x1), wrap(radical_inverse_2(i) + shift.x2)};
}

// The power heuristic's weight of a strategy of density p against one of density q, divided by
// p: w/p = p/(p² + q²) (Veach 1997, §9.2.4; Cycles' power_heuristic).
inline double power_weight_over_pdf(double p, double q) {
    return p / (p * p + q * q);
}

// The splitmix64 finaliser (Steele et al. 2014): 64 well-mixed bits of a 64-bit key.
inline std::uint64_t splitmix64(std::uint64_t key) {
    std::uint64_t z = key + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Deterministic uniform numbers in [0, 1) from a 64-bit key; used for the area-light jitter and
// the environment's directions.
inline double hash_uniform(std::uint64_t key) {
    return static_cast<double>(splitmix64(key) >> 11) * 0x1.0p-53;
}

// The key of a sampled light's numbers at point p: from the light's seed and p's bits, so that
// they depend on neither the thread nor the pixel order. mix_key derives one key per sample.
inline std::uint64_t mix_key(std::uint64_t h, std::uint64_t v) {
    return (h ^ v) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL;
}
inline std::uint64_t point_key(std::uint64_t seed, const Vec3& p) {
    const auto bits = [](double v) {
        std::uint64_t u = 0;
        std::memcpy(&u, &v, sizeof u);
        return u;
    };
    return mix_key(mix_key(mix_key(seed, bits(p.x)), bits(p.y)), bits(p.z));
}

}  // namespace cc
