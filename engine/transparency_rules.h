// POV-Ray 3.7's rules for transparent surfaces as pure functions, in double precision: the
// transmitted factor, the interior list a transmitted ray carries, refraction, Fresnel
// reflectance and fade. Sources: docs/povray-facts.md §7–§12 (cited as "facts") and POV-Ray's
// backend/render/trace.cpp, functions named at each rule.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/vec3.h"
#include "scene/inside.h"
#include "scene/scene.h"

namespace cc {

// POV-Ray's luminance weights (base/types.h RED/GREEN/BLUE_INTENSITY), grey() of facts §7.
inline double povray_grey(const Rgb& c) {
    return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
}

// filCol = P·f + t per channel (facts §7, ComputeLightedTexture; base/types.h rgbTransm()).
inline Rgb filter_colour(const Transmission& t) {
    return t.color * t.filter + Rgb{t.transmit, t.transmit, t.transmit};
}

// The transmitted ray's factor: filCol, times min(1, 1 − refl) per channel under conserve_energy
// (facts §9), with refl the surface's reflectance if it has one.
inline Rgb transmitted_filter(const Transmission& t, const std::optional<Rgb>& refl) {
    const Rgb fil = filter_colour(t);
    if (!t.conserve_energy || !refl) return fil;
    return fil *
           Rgb{std::min(1.0, 1 - refl->r), std::min(1.0, 1 - refl->g), std::min(1.0, 1 - refl->b)};
}

// The transmitted ray is spawned only if min(1, |grey(filCol)|) > adc_bailout = 0 (facts §7).
inline bool spawns_transmitted(const Rgb& fil) {
    return std::min(1.0, std::abs(povray_grey(fil))) > 0;
}

// att = 1 − f − t: the factor of the surface's own ambient and diffuse terms (facts §7,
// ComputeLightedTexture, 3.7 scenes). Not clamped.
inline double opacity(const Transmission& t) {
    return 1 - t.filter - t.transmit;
}

// The interiors a ray is inside, as object indices in the order they were entered: POV-Ray's
// per-ray interior list (facts §8.1). Every object has an interior (POV-Ray's Post_Process).
using InteriorList = std::vector<int>;

inline bool contains(const InteriorList& list, int object) {
    return std::find(list.begin(), list.end(), object) != list.end();
}

// The relative index of refraction of a transmitted ray and the list it carries on (facts §8.1,
// ComputeRefraction), with I the interior of the object hit and n(x) its index:
//   list empty        → append I,            eta = 1/n(I)
//   I last in list    → remove I,            eta = n(I)/n(new last), or n(I)/1 if now empty
//   I elsewhere       → remove I,            eta = 1 (leaving an overlap)
//   I not in list     → eta = n(last)/n(I),  append I
struct Passage {
    double eta = 1;
    InteriorList after;
};

// The rule with the list written into `after` (its storage reused, no allocation once it has
// grown): returns eta. `after` must not be `list`.
template <typename IorOf>
double pass_surface_into(const InteriorList& list, int object, const IorOf& ior_of,
                         InteriorList& after) {
    after = list;
    const double n = ior_of(object);
    if (list.empty()) {
        after.push_back(object);
        return 1 / n;
    }
    if (list.back() == object) {
        after.pop_back();
        return n / (after.empty() ? 1.0 : ior_of(after.back()));
    }
    if (contains(list, object)) {
        after.erase(std::find(after.begin(), after.end(), object));
        return 1;
    }
    after.push_back(object);
    return ior_of(list.back()) / n;
}

template <typename IorOf>
Passage pass_surface(const InteriorList& list, int object, const IorOf& ior_of) {
    Passage p;
    p.eta = pass_surface_into(list, object, ior_of, p.after);
    return p;
}

// eta within 1e-10 of 1: the ray continues straight on without using a trace level (facts §8.2,
// ComputeRefraction).
inline bool is_continuation(double eta) {
    return std::abs(eta - 1) < 1e-10;
}

// Heckbert's refraction (facts §8.3, TraceRefractionRay), c = −D·N with N facing the incoming
// ray: k = 1 + eta²(c² − 1); k < 0 is total internal reflection (nullopt); else
// T = eta·D + (eta·c − √k)·N. T has unit length up to rounding; it is normalised because the
// engine's intersections take unit directions (a change of order 1e-16).
inline std::optional<Vec3> refract(const Vec3& D, const Vec3& N, double eta) {
    const double c = -dot(D, N);
    const double k = 1 + eta * eta * (c * c - 1);
    if (k < 0) return std::nullopt;
    return normalize(D * eta + N * (eta * c - std::sqrt(k)));
}

// The relative index n of Fresnel reflection (facts §9, ComputeRelativeIOR):
//   list empty → n(I);  I in list → 1/n(I) if the list has one entry, else n(last)/n(I);
//   I not in list → n(I)/n(last).  (Leaving a nested object gives n = 1: POV-Ray's own rule.)
template <typename IorOf>
double fresnel_relative_ior(const InteriorList& list, int object, const IorOf& ior_of) {
    const double n = ior_of(object);
    if (list.empty()) return n;
    if (contains(list, object)) return list.size() == 1 ? 1 / n : ior_of(list.back()) / n;
    return n / ior_of(list.back());
}

// Fresnel reflectance (facts §9, ComputeReflectivity case 1), c = −D·N, sqx = n² + c² − 1:
//   sqx > 0: g = √sqx, F = ½(g−c)²/(g+c)²·(1 + (c(g+c)−1)²/(c(g−c)+1)²) clamped to [0, 1],
//            refl = F·max + (1−F)·min;   sqx ≤ 0: refl = max.
inline Rgb fresnel_reflectance(const FresnelMirror& f, double n, double c) {
    const double sqx = n * n + c * c - 1;
    if (!(sqx > 0)) return f.max;
    const double g = std::sqrt(sqx);
    const double a = (g - c) / (g + c);
    const double b = (c * (g + c) - 1) / (c * (g - c) + 1);
    const double F = std::clamp(0.5 * a * a * (1 + b * b), 0.0, 1.0);
    return f.max * F + f.min * (1 - F);
}

// Fade over a path of length d inside an interior (facts §11, ComputeLightedTexture "distance
// based attenuation"): power ≥ 1000: exp(−(1 − fc)·d/fd); else fc + (1 − fc)/(1 + (d/fd)^fp).
inline Rgb fade_factor(const InteriorFade& f, double d) {
    if (!(std::abs(f.distance) > 1e-10)) return {1, 1, 1};
    if (f.power >= 1000) {
        const double x = d / f.distance;
        return {std::exp(-(1 - f.color.r) * x), std::exp(-(1 - f.color.g) * x),
                std::exp(-(1 - f.color.b) * x)};
    }
    const double k = 1 / (1 + std::pow(d / f.distance, f.power));
    return f.color + Rgb{1 - f.color.r, 1 - f.color.g, 1 - f.color.b} * k;
}

}  // namespace cc
