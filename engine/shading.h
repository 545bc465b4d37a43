// The local lighting model, one light at a time (the lecture's "Phong complet"; POV-Ray's finish,
// docs/povray-facts.md §3). N is the shading normal already facing the viewer (N·D ≤ 0), D the
// unit ray direction (V = −D), L the unit vector to the light, I the light's attenuated intensity:
//
//   diffuse    ρd·⟨N·L⟩·I                                        (Lambert)
//   Phong      ρs·⟨R·V⟩ⁿ·I,  R = 2(N·L)N − L  (≡ POV-Ray's (R_view·L)^n, R_view = D − 2(D·N)N)
//   Blinn      ρs·⟨N·H⟩ⁿ·I,  H = normalize(L + V)               (POV-Ray `specular`, n =
//   1/roughness) highlights are multiplied by ⟨N·L⟩ only when the material says so (the lecture's
//   complete model does; POV-Ray never does).
//
//   glossy     weight·π·f_r(V, L)·⟨N·L⟩·I  (micro-facet or Ward lobe, engine/microfacet.h;
//              π·f_r in the lecture's units, docs/blender-mapping.md); part of kTermGlossy
//   measured   weight ⊙ π·f_r(V, L)·⟨N·L⟩·I, f_r per channel from a MERL table
//              (engine/measured.h); part of kTermGlossy
//
// A light contributes only when it is on the front side, N·L ≥ 1e-10 (POV-Ray's test), so a
// highlight never shows from a light behind the surface.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "engine/measured.h"
#include "engine/microfacet.h"
#include "scene/scene.h"

namespace cc {

// The terms of the model, for rendering one term at a time (error attribution).
enum Term : std::uint8_t {
    kTermAmbient = 1,
    kTermDiffuse = 2,
    // Every lobe but the diffuse one: Phong/Blinn highlights, micro-facet and Ward lobes,
    // measured BRDFs (Cycles calls them all glossy). Spelt `highlight` where users type or read
    // it: --without-term highlight[:LIGHT], --inject-fault scale:highlight:…, the report's term.
    kTermGlossy = 4,
    kTermMirror = 8,
    kTermBackground = 16,  // what rays that hit nothing see
    kAllTerms = 31,
};

inline constexpr double kFrontSideThreshold = 1e-10;

// xⁿ, for the highlight exponents. A whole n up to 1024 (every exponent of the canonical
// scenes) is raised by repeated squaring, about 2·log₂ n multiplications (std::pow was about
// 4 % of complete-colored's frame). Each multiplication rounds once and squaring doubles a
// relative error, so the result is within n·2⁻⁵² of xⁿ, relative (1e-14 at n = 40): nothing a
// 16-bit or float32 pixel shows, and every canonical render is unchanged bit for bit. Any
// other n: std::pow, as POV-Ray.
inline bool is_whole_exponent(double n) {
    return n >= 0 && n <= 1024 && static_cast<double>(static_cast<unsigned>(n)) == n;
}
inline double whole_power(double x, unsigned k) {
    double result = 1;
    while (true) {
        if (k & 1u) result *= x;
        k >>= 1;
        if (k == 0) return result;
        x *= x;
    }
}
inline double power(double x, double n) {
    if (!is_whole_exponent(n)) return std::pow(x, n);
    return whole_power(x, static_cast<unsigned>(n));
}

// The materials a shading call is compiled for. kPlain: no glossy lobe, and any highlight's
// exponent whole (is_plain_material), so that the code calls no function (std::pow,
// glossy_eval): the engine's running sums then stay in registers through its loop over the
// lights, where a call would keep them in memory, each light's addition waiting on the store of
// the one before. The formulas are the same.
enum class MaterialSet { kAny, kPlain };

inline bool is_plain_material(const Material& m) {
    return !m.glossy && !m.measured && (!m.highlight || is_whole_exponent(m.highlight->exponent));
}

// The highlight factor alone (without ρs and I): ⟨R·V⟩ⁿ or ⟨N·H⟩ⁿ, times ⟨N·L⟩ if asked.
template <MaterialSet kSet = MaterialSet::kAny>
inline double highlight_factor(const Highlight& h, const Vec3& N, const Vec3& D, const Vec3& L) {
    double cosine = 0;
    if (h.model == HighlightModel::kPhong) {
        // R_view = D − 2(D·N)N; R_view·L equals the lecture's R·V.
        const Vec3 r = D - N * (2 * dot(D, N));
        cosine = dot(r, L);
    } else {
        // H = (L + V)/|L + V|; undefined when L = −V, where no highlight is seen.
        const Vec3 sum = L - D;
        const double len = length(sum);
        if (!(len > 0)) return 0;
        cosine = dot(N, sum) / len;
    }
    if (!(cosine > 0)) return 0;
    double f = kSet == MaterialSet::kPlain ? whole_power(cosine, static_cast<unsigned>(h.exponent))
                                           : power(cosine, h.exponent);
    if (h.times_n_dot_l) f *= dot(N, L);
    return f;
}

// ρd·⟨N·L⟩·I + highlight, for one unshadowed light; zero when the light is behind the surface.
// Inline: the engine calls it once per light per sample.
template <MaterialSet kSet = MaterialSet::kAny>
inline Rgb direct_light(const Material& m, const Vec3& N, const Vec3& D, const Vec3& L,
                        const Rgb& I, unsigned terms = kAllTerms) {
    const double n_dot_l = dot(N, L);
    if (!(n_dot_l >= kFrontSideThreshold)) return {};
    Rgb c;
    if (m.diffuse && (terms & kTermDiffuse)) c += *m.diffuse * n_dot_l;
    if (m.highlight && (terms & kTermGlossy)) {
        c += m.highlight->weight * highlight_factor<kSet>(*m.highlight, N, D, L);
    }
    if constexpr (kSet == MaterialSet::kAny) {
        if (m.glossy && (terms & kTermGlossy)) {
            c += m.glossy->weight * (std::numbers::pi * glossy_eval(*m.glossy, N, -D, L));
        }
        if (m.measured && (terms & kTermGlossy)) {
            c += m.measured->weight * measured_eval(*m.measured, N, -D, L) * std::numbers::pi;
        }
    }
    return c * I;
}

}  // namespace cc
