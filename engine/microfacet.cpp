#include "engine/microfacet.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/ward.h"

namespace cc {
namespace {

struct Local {
    double x, y, z;
};

Local to_local(const TangentFrame& f, const Vec3& v) {
    return {dot(v, f.X), dot(v, f.Y), dot(v, f.N)};
}

// Projected roughness α_v of direction v (Heitz 2014, eq. 80; Cycles uses cos φ = v·X,
// sin φ = v·Y without normalising, so only their ratio matters).
double projected_alpha2(double alpha_x, double alpha_y, const Local& v) {
    const double c2 = v.x * v.x, s2 = v.y * v.y;
    if (!(c2 + s2 > 0)) return alpha_x * alpha_y;  // v = N: tan θ = 0, α_v is irrelevant
    return (c2 * alpha_x * alpha_x + s2 * alpha_y * alpha_y) / (c2 + s2);
}

double ggx_g1(double alpha_x, double alpha_y, const Local& v) {
    const double tan2 = (1 - v.z * v.z) / (v.z * v.z);
    return 2 / (1 + std::sqrt(1 + projected_alpha2(alpha_x, alpha_y, v) * tan2));
}

double beckmann_g1(double alpha_x, double alpha_y, const Local& v) {
    const double cos2 = v.z * v.z;
    const double a = v.z / (std::sqrt(projected_alpha2(alpha_x, alpha_y, v)) *
                            std::sqrt(std::max(1 - cos2, 0.0)));
    if (a >= 1.6) return 1;
    return (3.535 * a + 2.181 * a * a) / (1 + 2.276 * a + 2.577 * a * a);
}

}  // namespace

TangentFrame tangent_frame(const Vec3& N, const Vec3& T) {
    const Vec3 Y = normalize(cross(N, T));
    return {cross(Y, N), Y, N};
}

TangentFrame isotropic_frame(const Vec3& N) {
    return tangent_frame(N, std::abs(N.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0});
}

double ggx_eval(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                const Vec3& L) {
    if (alpha_x * alpha_y <= 1e-7) return 0;
    const Local o = to_local(f, V), i = to_local(f, L);
    if (!(o.z > 0 && i.z > 0)) return 0;
    const Local m = to_local(f, normalize(V + L));
    const double cos2 = m.z * m.z, cos4 = cos2 * cos2;
    double D = 0;
    if (alpha_x == alpha_y) {
        const double a2 = alpha_x * alpha_y;
        const double tan2 = (1 - cos2) / cos2;
        D = a2 / (std::numbers::pi * cos4 * (a2 + tan2) * (a2 + tan2));
    } else {
        const double sx = m.x / (m.z * alpha_x), sy = m.y / (m.z * alpha_y);
        const double s = 1 + sx * sx + sy * sy;
        D = 1 / (std::numbers::pi * alpha_x * alpha_y * cos4 * s * s);
    }
    const double G = ggx_g1(alpha_x, alpha_y, o) * ggx_g1(alpha_x, alpha_y, i);
    return D * G / (4 * o.z);
}

double beckmann_eval(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                     const Vec3& L) {
    if (alpha_x * alpha_y <= 1e-7) return 0;
    const Local o = to_local(f, V), i = to_local(f, L);
    if (!(o.z > 0 && i.z > 0)) return 0;
    const Local m = to_local(f, normalize(V + L));
    const double cos2 = m.z * m.z, cos4 = cos2 * cos2;
    const double sx = m.x / (m.z * alpha_x), sy = m.y / (m.z * alpha_y);
    const double D = std::exp(-(sx * sx + sy * sy)) / (std::numbers::pi * alpha_x * alpha_y * cos4);
    const double G = beckmann_g1(alpha_x, alpha_y, o) * beckmann_g1(alpha_x, alpha_y, i);
    return D * G / (4 * o.z);
}

double ashikhmin_shirley_eval(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                              const Vec3& L) {
    const double ax = std::clamp(alpha_x, 1e-4, 1.0), ay = std::clamp(alpha_y, 1e-4, 1.0);
    if (std::max(ax, ay) <= 1e-4) return 0;
    double cos_o = dot(f.N, V), cos_i = dot(f.N, L);
    if (!(cos_o > 0 && cos_i > 0)) return 0;
    cos_o = std::max(cos_o, 1e-6);
    cos_i = std::max(cos_i, 1e-6);
    const Vec3 H = normalize(L + V);
    const double h_dot_v = std::max(std::abs(dot(H, V)), 1e-6);
    const double h_dot_n = std::max(dot(H, f.N), 1e-6);
    const double pump = 1 / std::max(1e-6, h_dot_v * std::max(cos_o, cos_i));
    const double nx = 2 / (ax * ax) - 2, ny = 2 / (ay * ay) - 2;
    if (nx == ny) {
        return cos_i * (nx + 1) / (8 * std::numbers::pi) * std::pow(h_dot_n, nx) * pump;
    }
    double lobe = 1;
    if (h_dot_n < 1) {
        const double hx = dot(H, f.X), hy = dot(H, f.Y);
        lobe = std::pow(h_dot_n, (nx * hx * hx + ny * hy * hy) / (1 - h_dot_n * h_dot_n));
    }
    return cos_i * std::sqrt((nx + 1) * (ny + 1)) / (8 * std::numbers::pi) * lobe * pump;
}

TangentFrame glossy_frame(const Glossy& g, const Vec3& N) {
    return g.tangent ? tangent_frame(N, *g.tangent) : isotropic_frame(N);
}

namespace {

// Whether the lobe's eval reads the frame's tangents X and Y: GGX, Beckmann and Ward take every
// vector's local coordinates; Ashikhmin–Shirley's isotropic branch (equal clamped α, so nx = ny)
// reads N alone.
bool reads_tangents(const Glossy& g) {
    return g.model != GlossyModel::kAshikhminShirley ||
           std::clamp(g.alpha_x, 1e-4, 1.0) != std::clamp(g.alpha_y, 1e-4, 1.0);
}

}  // namespace

double glossy_eval(const Glossy& g, const Vec3& N, const Vec3& V, const Vec3& L) {
    // A frame without tangents where the eval reads none: two cross products and a square root
    // less.
    return glossy_eval(g, reads_tangents(g) ? glossy_frame(g, N) : TangentFrame{{}, {}, N}, V, L);
}

double glossy_eval(const Glossy& g, const TangentFrame& f, const Vec3& V, const Vec3& L) {
    switch (g.model) {
        case GlossyModel::kGgx:
            return ggx_eval(g.alpha_x, g.alpha_y, f, V, L);
        case GlossyModel::kBeckmann:
            return beckmann_eval(g.alpha_x, g.alpha_y, f, V, L);
        case GlossyModel::kAshikhminShirley:
            return ashikhmin_shirley_eval(g.alpha_x, g.alpha_y, f, V, L);
        case GlossyModel::kWard:
            return ward_brdf(g.alpha_x, g.alpha_y, f, V, L) * std::max(dot(f.N, L), 0.0);
    }
    return 0;
}

}  // namespace cc
