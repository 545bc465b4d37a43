#include "engine/ward.h"

#include <cmath>
#include <numbers>

namespace cc {

double ward_brdf(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                 const Vec3& L) {
    const double cos_i = dot(f.N, L), cos_o = dot(f.N, V);
    if (!(cos_i > 0 && cos_o > 0)) return 0;
    const Vec3 H = normalize(V + L);
    const double hn = dot(H, f.N);
    const double hx = dot(H, f.X) / alpha_x, hy = dot(H, f.Y) / alpha_y;
    // Ward 1992 eq. 5a: exp(−tan²θh (cos²φh/αx² + sin²φh/αy²)) / (4π αx αy √(cosθi cosθo)).
    return std::exp(-(hx * hx + hy * hy) / (hn * hn)) /
           (4 * std::numbers::pi * alpha_x * alpha_y * std::sqrt(cos_i * cos_o));
}

}  // namespace cc
