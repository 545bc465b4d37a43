#include "engine/shading.h"

#include <cmath>
#include <numbers>

#include "engine/microfacet.h"

namespace cc {

double highlight_factor(const Highlight& h, const Vec3& N, const Vec3& D, const Vec3& L) {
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
    double f = std::pow(cosine, h.exponent);
    if (h.times_n_dot_l) f *= dot(N, L);
    return f;
}

Rgb direct_light(const Material& m, const Vec3& N, const Vec3& D, const Vec3& L, const Rgb& I,
                 unsigned terms) {
    const double n_dot_l = dot(N, L);
    if (!(n_dot_l >= kFrontSideThreshold)) return {};
    Rgb c;
    if (m.diffuse && (terms & kTermDiffuse)) c += *m.diffuse * n_dot_l;
    if (m.highlight && (terms & kTermHighlight)) {
        c += m.highlight->weight * highlight_factor(*m.highlight, N, D, L);
    }
    if (m.glossy && (terms & kTermHighlight)) {
        c += m.glossy->weight * (std::numbers::pi * glossy_eval(*m.glossy, N, -D, L));
    }
    return c * I;
}

}  // namespace cc
