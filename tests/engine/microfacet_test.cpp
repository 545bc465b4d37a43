// Micro-facet lobes (engine/microfacet.h) against closed-form values, Cycles' rules (α = r²,
// delta threshold, clamps), reciprocity of f_r, and the energy bound ∫ f_r cos θi dω ≤ 1; Ward's
// model (engine/ward.h) against its closed form, reciprocity and its energy bound.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "engine/microfacet.h"
#include "engine/ward.h"

namespace cc {
namespace {

const TangentFrame kFrame = tangent_frame({0, 0, 1}, {1, 0, 0});

Vec3 dir(double theta, double phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

using Eval = std::function<double(const Vec3& V, const Vec3& L)>;

// ∫ eval(V, L) dω_L over the hemisphere (eval contains cos θi), midpoint rule in (cos θ, φ).
double albedo(const Eval& eval, const Vec3& V, int n = 400) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double mu = (i + 0.5) / n;
        for (int j = 0; j < 2 * n; ++j) {
            const double phi = (j + 0.5) / (2 * n) * 2 * std::numbers::pi;
            sum += eval(V, dir(std::acos(mu), phi));
        }
    }
    return sum * (1.0 / n) * (2 * std::numbers::pi / (2 * n));
}

TEST(Microfacet, TangentFrameIsCyclesMakeOrthonormalsTangent) {
    const TangentFrame f = tangent_frame({0, 0, 1}, {1, 1, 0.5});
    EXPECT_NEAR(f.Y.x, -std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(f.Y.y, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(f.X.x, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(f.X.y, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(f.X.z, 0, 1e-12);
}

TEST(Microfacet, NormalIncidenceClosedForms) {
    const Vec3 N{0, 0, 1};
    for (double a : {0.04, 0.25, 0.7}) {
        // m = N: D = 1/(π α²) for GGX and Beckmann, G = 1, eval = D/4.
        EXPECT_NEAR(ggx_eval(a, a, kFrame, N, N), 1 / (4 * std::numbers::pi * a * a),
                    1e-9 / (a * a));
        EXPECT_NEAR(beckmann_eval(a, a, kFrame, N, N), 1 / (4 * std::numbers::pi * a * a),
                    1e-9 / (a * a));
        // Ashikhmin–Shirley: (n+1)/(8π) with n = 2/α² − 2.
        EXPECT_NEAR(ashikhmin_shirley_eval(a, a, kFrame, N, N),
                    (2 / (a * a) - 1) / (8 * std::numbers::pi), 1e-9 / (a * a));
    }
}

TEST(Microfacet, GgxOffSpecularHandValue) {
    // α = 0.25 (roughness 0.5), V at 30°, L at 50° in the same plane, opposite sides.
    const double a = 0.25;
    const Vec3 V = dir(std::numbers::pi / 6, 0),
               L = dir(5 * std::numbers::pi / 18, std::numbers::pi);
    const Vec3 m = normalize(V + L);
    const double c = m.z, t2 = (1 - c * c) / (c * c);
    const double D = a * a / (std::numbers::pi * c * c * c * c * (a * a + t2) * (a * a + t2));
    auto g1 = [&](const Vec3& v) {
        return 2 / (1 + std::sqrt(1 + a * a * (1 - v.z * v.z) / (v.z * v.z)));
    };
    EXPECT_NEAR(ggx_eval(a, a, kFrame, V, L), D * g1(V) * g1(L) / (4 * V.z), 1e-12);
}

TEST(Microfacet, DeltaThresholdAndBackside) {
    const Vec3 N{0, 0, 1};
    EXPECT_EQ(ggx_eval(3e-4, 3e-4, kFrame, N, N), 0);  // αx·αy ≤ 1e-7: Cycles' delta lobe
    EXPECT_EQ(beckmann_eval(3e-4, 3e-4, kFrame, N, N), 0);
    EXPECT_EQ(ggx_eval(0.3, 0.3, kFrame, N, dir(2, 0)), 0);
    EXPECT_EQ(ashikhmin_shirley_eval(0.3, 0.3, kFrame, dir(1.8, 0), N), 0);
}

TEST(Microfacet, AnisotropicPathsAgreeWithIsotropic) {
    // The anisotropic formulas at αx = αy slightly apart converge to the isotropic ones.
    const Vec3 V = dir(0.4, 0.3), L = dir(0.9, 2.5);
    const double a = 0.3;
    EXPECT_NEAR(ggx_eval(a, a * (1 + 1e-9), kFrame, V, L), ggx_eval(a, a, kFrame, V, L), 1e-6);
    EXPECT_NEAR(beckmann_eval(a, a * (1 + 1e-9), kFrame, V, L), beckmann_eval(a, a, kFrame, V, L),
                1e-6);
    EXPECT_NEAR(ashikhmin_shirley_eval(a, a * (1 + 1e-9), kFrame, V, L),
                ashikhmin_shirley_eval(a, a, kFrame, V, L), 1e-6);
}

TEST(Microfacet, AnisotropySwapsWithTheTangent) {
    // Turning the tangent by 90° about N swaps the roles of αx and αy.
    const TangentFrame turned = tangent_frame({0, 0, 1}, {0, 1, 0});
    const Vec3 V = dir(0.5, 0.2), L = dir(0.7, 2.9);
    EXPECT_NEAR(ggx_eval(0.1, 0.4, kFrame, V, L), ggx_eval(0.4, 0.1, turned, V, L), 1e-12);
    EXPECT_NEAR(beckmann_eval(0.1, 0.4, kFrame, V, L), beckmann_eval(0.4, 0.1, turned, V, L),
                1e-12);
    EXPECT_NEAR(ashikhmin_shirley_eval(0.1, 0.4, kFrame, V, L),
                ashikhmin_shirley_eval(0.4, 0.1, turned, V, L), 1e-12);
    EXPECT_NE(ggx_eval(0.1, 0.4, kFrame, V, L), ggx_eval(0.4, 0.1, kFrame, V, L));
}

TEST(Microfacet, ReciprocityOfTheBrdf) {
    // f_r = eval / cos θi is symmetric in (V, L) for GGX and Beckmann (separable Smith G).
    for (const auto& [V, L] :
         {std::pair{dir(0.3, 0.1), dir(1.1, 2.0)}, std::pair{dir(1.2, 0.5), dir(0.2, 4.0)}}) {
        EXPECT_NEAR(ggx_eval(0.2, 0.5, kFrame, V, L) / L.z, ggx_eval(0.2, 0.5, kFrame, L, V) / V.z,
                    1e-9);
        EXPECT_NEAR(beckmann_eval(0.2, 0.5, kFrame, V, L) / L.z,
                    beckmann_eval(0.2, 0.5, kFrame, L, V) / V.z, 1e-9);
        EXPECT_NEAR(ashikhmin_shirley_eval(0.3, 0.3, kFrame, V, L) / L.z,
                    ashikhmin_shirley_eval(0.3, 0.3, kFrame, L, V) / V.z, 1e-9);
    }
}

TEST(Microfacet, EnergyBound) {
    for (double a : {0.1, 0.3, 0.7}) {
        for (double theta : {0.0, 0.6, 1.2}) {
            const Vec3 V = dir(theta, 0.4);
            const double g =
                albedo([&](auto v, auto l) { return ggx_eval(a, a, kFrame, v, l); }, V);
            const double b =
                albedo([&](auto v, auto l) { return beckmann_eval(a, a, kFrame, v, l); }, V);
            EXPECT_LE(g, 1.0 + 1e-3) << a << " " << theta;
            EXPECT_LE(b, 1.0 + 1e-3) << a << " " << theta;
            EXPECT_GT(g, 0.5) << a << " " << theta;  // single scattering loses little here
        }
    }
}

TEST(Ward, ClosedFormAtNormalIncidenceAndOffSpecular) {
    const Vec3 N{0, 0, 1};
    EXPECT_NEAR(ward_brdf(0.2, 0.3, kFrame, N, N), 1 / (4 * std::numbers::pi * 0.2 * 0.3), 1e-12);
    // V and L in the XZ plane at ±θ: H tilted by θh towards X... here symmetric: H = N.
    const Vec3 V = dir(0.5, 0), L = dir(0.5, std::numbers::pi);
    EXPECT_NEAR(ward_brdf(0.2, 0.3, kFrame, V, L),
                1 / (4 * std::numbers::pi * 0.2 * 0.3 * std::cos(0.5)), 1e-12);
    // H = dir(θh, 0): exponent −tan²θh/αx².
    const Vec3 V2 = dir(0.2, std::numbers::pi), L2 = dir(0.6, 0);  // H in the XZ plane at θh = 0.2
    const double th = 0.2;
    EXPECT_NEAR(ward_brdf(0.2, 0.3, kFrame, V2, L2),
                std::exp(-std::tan(th) * std::tan(th) / 0.04) /
                    (4 * std::numbers::pi * 0.06 * std::sqrt(std::cos(0.2) * std::cos(0.6))),
                1e-12);
}

TEST(Ward, Reciprocity) {
    for (const auto& [V, L] :
         {std::pair{dir(0.3, 0.1), dir(1.1, 2.0)}, std::pair{dir(1.2, 0.5), dir(0.2, 4.0)}}) {
        EXPECT_DOUBLE_EQ(ward_brdf(0.1, 0.4, kFrame, V, L), ward_brdf(0.1, 0.4, kFrame, L, V));
    }
}

TEST(Ward, EnergyBound) {
    // The albedo ∫ f_r cos θi dω stays ≤ 1 over α ∈ [0.05, 0.6] (anisotropic) and view angles
    // up to 87°, measured by quadrature (Ward 1992 normalisation, 1/√(cos θi cos θo)).
    auto ward = [](double ax, double ay) {
        return [=](const Vec3& v, const Vec3& l) {
            return ward_brdf(ax, ay, kFrame, v, l) * std::max(l.z, 0.0);
        };
    };
    for (double a : {0.05, 0.15, 0.3, 0.6}) {
        for (double theta : {0.0, 0.5, 1.0, 1.4, 1.52}) {
            const double e = albedo(ward(a, a * 0.7), dir(theta, 0.3));
            EXPECT_LE(e, 1.0) << a << " " << theta;
            EXPECT_GT(e, 0.0) << a << " " << theta;
        }
    }
}

TEST(Glossy, EvalDispatchesWithTheScenesTangent) {
    Glossy g;
    g.model = GlossyModel::kGgx;
    g.alpha_x = 0.1;
    g.alpha_y = 0.4;
    g.tangent = Vec3{0, 1, 0};
    const Vec3 N{0, 0, 1}, V = dir(0.5, 0.2), L = dir(0.7, 2.9);
    EXPECT_DOUBLE_EQ(glossy_eval(g, N, V, L),
                     ggx_eval(0.1, 0.4, tangent_frame(N, {0, 1, 0}), V, L));
    g.model = GlossyModel::kWard;
    EXPECT_DOUBLE_EQ(glossy_eval(g, N, V, L),
                     ward_brdf(0.1, 0.4, tangent_frame(N, {0, 1, 0}), V, L) * L.z);
}

}  // namespace
}  // namespace cc
