// What each light delivers at a surface point, before shadows: direction, distance for the
// shadow ray and attenuated intensity. Formulas: povray-3.7-conventions.md §3 and the lecture's
// light-source table (lighting-models.md).
#pragma once

#include <optional>
#include <vector>

#include "engine/lanes.h"
#include "scene/scene.h"

namespace cc {

struct LightArrival {
    Vec3 to_light;        // unit L, from the point towards the light
    double distance = 0;  // length of the shadow ray; +inf for a directional light
    Rgb intensity;        // I_l times every attenuation factor
};

// Distance attenuation at distance d:
//   none: 1;  inverse-square (lecture): 1/d²;  POV-Ray fade: 2 / (1 + (d/fade_distance)^power).
double falloff_factor(const Falloff& falloff, double d);

// POV-Ray spotlight (conventions §3), c = −L·a with a = normalize(point_at − position):
//   c ≤ 0 → 0; f = c^tightness; if cos(radius) > 0 and c < cos(radius):
//   f *= smooth(cos(falloff), cos(radius), c), smooth = (3 − 2t)t², t = (c − lo)/(hi − lo).
// Blender spot (scene.h BlenderSpotProfile; Cycles 3.4 spot_light_attenuation): c = −L·a,
//   c ≤ c0 = cos(size/2) → 0; x = (c − c0)/((1 − c0)·blend), f = c·(3x² − 2x³) for x < 1, else c.
double spot_factor(const SpotProfile& profile, const Vec3& axis, const Vec3& to_light);

// nullopt when the light sends nothing to p (outside a spot cone, or at the light itself).
// Rectangular area lights and light fields have no single arrival (nullopt): use
// rect_area_arrivals and light_field_arrivals.
std::optional<LightArrival> light_arrival(const Light& light, const Vec3& p);

// A light's arrivals at the points of a packet, lane by lane (engine/lanes.h).
struct ArrivalLanes {
    Vec3Lanes to_light;
    alignas(64) std::array<double, kLanes> distance{};
    alignas(64) std::array<double, kLanes> r{}, g{}, b{};  // the intensity
    std::array<bool, kLanes> reaches{};  // false where light_arrival would be nullopt

    std::optional<LightArrival> at(int k) const {
        if (!reaches[k]) return std::nullopt;
        return LightArrival{to_light.at(k), distance[k], {r[k], g[k], b[k]}};
    }
};

// light_arrival at every lane's point, bit for bit: out.at(k) equals light_arrival(light, p_k)
// where lane k has a point, and is nullopt where it has none. One dispatch on the light's kind
// per packet, and the arithmetic of point, spot and grid lights' directions, distances and
// falloffs runs on all lanes at once.
void light_arrivals(const Light& light, const PointLanes& points, ArrivalLanes& out);

struct ShadowSample {
    Vec3 position;
    double weight = 0;
};

// POV-Ray's grid area light samples: C + (u/(n1−1) − ½)·A1 + (v/(n2−1) − ½)·A2, with the
// weights of its hierarchical averaging at the default `adaptive 100` (always fully subdivided):
// rec(u1,v1,u2,v2) averages its 4 corners, or, while either side spans more than one cell, the 4
// sub-rectangles [u1,⌊m⌋], [⌈m⌉,u2] (same in v). The weights sum to 1.
std::vector<ShadowSample> grid_area_samples(const GridAreaLight& light);

// The samples² arrivals of a rectangular area light at p (scene.h RectAreaLight): stratum
// (i, j) at u = (i + ξ1)/n − ½, v = (j + ξ2)/n − ½, y = C + u·A1 + v·A2, ξ from a hash of
// (seed, p, i, j). Each is a point light at y of intensity I·⟨n_l·(p − y)/|p − y|⟩/(n²·d²)
// (Lambertian emitter of radiance π·I/A, one-sided towards n_l = normalize(A1 × A2)): the
// Monte Carlo estimate of ∫ L cos θ' /d² dA over the rectangle, in the lecture's units.
// Strata facing away from p are left out.
std::vector<LightArrival> rect_area_arrivals(const Light& light, const RectAreaLight& rect,
                                             const Vec3& p);

// A light field (scene.h LightFieldLight) is sampled cell by cell of its nu × nv positions, so
// that its strata are aligned to the table's cells: position cell c is the rect_area light
// scene.h light_field_cell(field, c) of intensity light_field_cell_intensity(I, field).

// The table entry T of position cell c for the unit direction ω emitted from the light (towards
// the shaded point), Closest interpolation, with n_l = normalize(A1 × A2), Â1, Â2 the unit axes:
//   θ = acos(clamp(ω·n_l, −1, 1)),         iθ = min(⌊θ·nθ/(π/2)⌋, nθ − 1)
//   φ = atan2(ω·Â2, ω·Â1), + 2π if < 0,    iφ = ⌊φ·nφ/(2π)⌋, and 0 where that is nφ
// (φ = 2π after rounding is φ = 0). A table with nθ = 1 (nφ = 1) takes no acos (atan2).
const Rgb& light_field_radiance(const LightFieldLight& field, int cell, const Vec3& omega);

// Position cell c's arrivals at p: those of rect_area_arrivals for light_field_cell(field, c)
// with intensity I_c, stratum by stratum with the same points, each intensity multiplied by
// T(c, ω), ω = −L its emitted direction:
//   I_c ⊙ T(c, ω) · ⟨n_l·ω⟩/(n²·d²)
// the Monte Carlo estimate of ∫ L(u, v, ω) cos θ' /d² dA over the cell, in the lecture's units
// (L = (π·I/A) ⊙ T). Strata where T is 0 in every channel are left out: they send nothing and
// need no shadow ray. With T ≡ 1 the arrivals are rect_area_arrivals' to the bit.
std::vector<LightArrival> light_field_arrivals(const Light& light, const LightFieldLight& field,
                                               int cell, const Vec3& p);

// The emitted(L, I) of for_each_rectangle_stratum for a rect_area light (I, always) and for
// position cell c of a light field (I_c ⊙ T(c, −L), nothing where T is 0).
struct RectAreaEmission {
    const Light& light;
    bool operator()(const Vec3&, Rgb& intensity) const {
        intensity = light.intensity;
        return true;
    }
};
struct LightFieldEmission {
    LightFieldEmission(const Light& light, const LightFieldLight& field, int cell);
    bool operator()(const Vec3& L, Rgb& intensity) const;
    const LightFieldLight& field;
    int cell;
    Rgb cell_intensity;
};

// Deterministic uniform numbers in [0, 1) from a 64-bit key (splitmix64 finaliser,
// Steele et al. 2014); used for the area-light jitter and the environment's directions.
double hash_uniform(std::uint64_t key);

// The key of a sampled light's numbers at point p: from the light's seed and p's bits, so that
// they depend on neither the thread nor the pixel order. mix_key derives one key per sample.
std::uint64_t mix_key(std::uint64_t key, std::uint64_t value);
std::uint64_t point_key(std::uint64_t seed, const Vec3& p);

// f(arrival) for each stratum of a rectangle's samples×samples grid (rect_area_arrivals), in its
// order, with the strata's ξ from a hash of `key` (there point_key(seed, p); the path tracer mixes
// in the path, so that each of the paths sharing a point jitters the strata anew), without
// building a list. emitted(L, I) sets the intensity I of the stratum seen along L, or returns
// false when it sends nothing.
template <class Emitted, class F>
void for_each_rectangle_stratum(const RectAreaLight& rect, const Vec3& p, std::uint64_t key,
                                const Emitted& emitted, F&& f) {
    const int n = rect.samples;
    const Vec3 normal = normalize(cross(rect.axis1, rect.axis2));
    const double inv = 1.0 / (static_cast<double>(n) * n);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const std::uint64_t k = mix_key(
                key, static_cast<std::uint64_t>(j) * 65536u + static_cast<std::uint64_t>(i));
            const double u = (i + hash_uniform(2 * k)) / n - 0.5;
            const double v = (j + hash_uniform(2 * k + 1)) / n - 0.5;
            const Vec3 to = rect.center + rect.axis1 * u + rect.axis2 * v - p;
            const double d = length(to);
            if (!(d > 0)) continue;
            const Vec3 L = to / d;
            const double cos_light = -dot(normal, L);
            if (!(cos_light > 0)) continue;
            Rgb intensity;
            if (!emitted(L, intensity)) continue;
            f(LightArrival{L, d, intensity * (cos_light * inv / (d * d))});
        }
    }
}

}  // namespace cc
