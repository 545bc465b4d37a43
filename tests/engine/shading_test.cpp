// The local lighting model of shading.h against hand-computed values. The geometry is in the
// xz-plane with N = +z: L is 45° towards +x, the viewer V is 30° towards −x, so the Phong mirror
// direction R = 2(N·L)N − L is 45° towards −x, 15° from V, and the Blinn half-vector
// H = normalize(L + V) is 7.5° towards +x, 7.5° from N.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/shading.h"

namespace cc {
namespace {

constexpr double kShadingEps = 1e-12;

double shading_radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

// A unit vector in the xz-plane, `degrees` from +z towards +x.
Vec3 at(double degrees) {
    return {std::sin(shading_radians(degrees)), 0, std::cos(shading_radians(degrees))};
}

const Vec3 kN{0, 0, 1};
const Vec3 kL = at(45);
const Vec3 kV = at(-30);
const Vec3 kD = -kV;  // the ray travels towards the surface

constexpr double kNdotL = 0.7071067811865476;    // cos 45°
constexpr double kPhong10 = 0.7070299011541948;  // cos(15°)^10
constexpr double kBlinn10 = 0.917668156588543;   // cos(7.5°)^10

void expect_rgb_near(const Rgb& got, const Rgb& want, double eps = kShadingEps) {
    EXPECT_NEAR(got.r, want.r, eps);
    EXPECT_NEAR(got.g, want.g, eps);
    EXPECT_NEAR(got.b, want.b, eps);
}

Material lambert(const Rgb& rho_d) {
    Material m;
    m.name = "lambert";
    m.diffuse = rho_d;
    return m;
}

Material glossy(HighlightModel model, double exponent, bool times_n_dot_l,
                const Rgb& weight = {0.4, 0.5, 0.6}) {
    Material m;
    m.name = "glossy";
    m.highlight = Highlight{model, weight, exponent, times_n_dot_l};
    return m;
}

TEST(ShadingTest, LambertIsRhoDTimesNDotLTimesI) {
    const Material m = lambert({0.5, 0.25, 1.0});
    const Rgb I{2, 4, 0.5};
    expect_rgb_near(direct_light(m, kN, kD, kL, I),
                    {0.5 * kNdotL * 2, 0.25 * kNdotL * 4, 1.0 * kNdotL * 0.5});
    // Light along the normal: N·L = 1.
    expect_rgb_near(direct_light(m, kN, kD, kN, I), {1.0, 1.0, 0.5});
    // The view direction does not matter for Lambert.
    expect_rgb_near(direct_light(m, kN, -at(70), kL, I), direct_light(m, kN, kD, kL, I));
}

TEST(ShadingTest, PhongIsRDotVToTheN) {
    const Highlight h{HighlightModel::kPhong, {1, 1, 1}, 10, false};
    EXPECT_NEAR(highlight_factor(h, kN, kD, kL), kPhong10, kShadingEps);
    const Material m = glossy(HighlightModel::kPhong, 10, false);
    const Rgb I{1, 2, 3};
    // ρs·(R·V)ⁿ·I, not multiplied by ρd or N·L.
    expect_rgb_near(direct_light(m, kN, kD, kL, I),
                    {0.4 * kPhong10, 0.5 * kPhong10 * 2, 0.6 * kPhong10 * 3});
    // Viewer exactly along R: factor 1.
    EXPECT_NEAR(highlight_factor(h, kN, -at(-45), kL), 1.0, kShadingEps);
    // Exponent 1: the plain cosine, cos 15°.
    const Highlight h1{HighlightModel::kPhong, {1, 1, 1}, 1, false};
    EXPECT_NEAR(highlight_factor(h1, kN, kD, kL), std::cos(shading_radians(15)), kShadingEps);
}

TEST(ShadingTest, WholeExponentsAreWithinNUlpsOfPow) {
    for (double n : {0.0, 1.0, 2.0, 3.0, 7.0, 10.0, 40.0, 60.0, 127.0, 1000.0, 1024.0}) {
        for (double x : {1e-3, 0.1, 0.5, 0.7071067811865476, 0.9, 0.999, 1.0}) {
            const double want = std::pow(x, n);
            EXPECT_NEAR(power(x, n), want, std::max(1.0, n) * 0x1p-52 * want) << x << "^" << n;
        }
    }
    // Past 1024, fractional or negative: std::pow itself.
    for (double n : {1025.0, 2.5, 40.000001, -2.0}) EXPECT_EQ(power(0.9, n), std::pow(0.9, n)) << n;
    EXPECT_EQ(power(0.0, 0.0), 1.0);
}

// The shading compiled for plain materials (no call, whole exponents) gives direct_light's bits
// for every plain material: both highlight models, with and without ⟨N·L⟩, with and without a
// diffuse term, lights in front and behind, views that see the highlight and that do not.
TEST(ShadingTest, PlainMaterialsShadeAsAnyMaterial) {
    std::vector<Material> materials;
    for (auto model : {HighlightModel::kPhong, HighlightModel::kBlinnPhong}) {
        for (bool times : {false, true}) {
            for (double n : {0.0, 1.0, 40.0, 60.0, 1024.0}) {
                Material m;
                m.diffuse = Rgb{0.3, 0.5, 0.7};
                m.highlight = Highlight{model, {0.4, 0.2, 0.9}, n, times};
                materials.push_back(m);
                m.diffuse.reset();
                materials.push_back(m);
            }
        }
    }
    materials.push_back(Material{"lambert", {}, Rgb{0.6, 0.6, 0.6}, {}, {}});
    for (const Material& m : materials) {
        ASSERT_TRUE(is_plain_material(m));
        for (double view : {-80.0, -45.0, -10.0, 0.0, 30.0, 89.0}) {
            for (double light : {-120.0, -60.0, -45.0, 0.0, 20.0, 70.0, 95.0}) {
                const Vec3 D = -at(view), L = at(light);
                for (unsigned terms :
                     {unsigned{kAllTerms}, unsigned{kTermDiffuse}, unsigned{kTermGlossy}}) {
                    EXPECT_EQ(direct_light<MaterialSet::kPlain>(m, kN, D, L, {1, 2, 3}, terms),
                              direct_light(m, kN, D, L, {1, 2, 3}, terms))
                        << "view " << view << ", light " << light;
                }
            }
        }
    }
    Material g = materials.front();
    g.glossy = Glossy{};
    EXPECT_FALSE(is_plain_material(g));
    Material fractional = materials.front();
    fractional.highlight->exponent = 40.5;
    EXPECT_FALSE(is_plain_material(fractional));
}

TEST(ShadingTest, PhongIsZeroWhenRPointsAwayFromTheViewer) {
    // R is 45° towards −x; a viewer 60° towards +x is 105° from R.
    const Highlight h{HighlightModel::kPhong, {1, 1, 1}, 10, false};
    EXPECT_EQ(highlight_factor(h, kN, -at(60), kL), 0.0);
    // Exponent 0 with R·V < 0 must still give 0, not 0⁰ = 1.
    const Highlight h0{HighlightModel::kPhong, {1, 1, 1}, 0, false};
    EXPECT_EQ(highlight_factor(h0, kN, -at(60), kL), 0.0);
}

TEST(ShadingTest, BlinnPhongIsNDotHToTheN) {
    const Highlight h{HighlightModel::kBlinnPhong, {1, 1, 1}, 10, false};
    EXPECT_NEAR(highlight_factor(h, kN, kD, kL), kBlinn10, kShadingEps);
    const Material m = glossy(HighlightModel::kBlinnPhong, 10, false);
    expect_rgb_near(direct_light(m, kN, kD, kL, {2, 2, 2}),
                    {0.4 * kBlinn10 * 2, 0.5 * kBlinn10 * 2, 0.6 * kBlinn10 * 2});
    // H = N when V is the mirror of L: factor 1.
    EXPECT_NEAR(highlight_factor(h, kN, -at(-45), kL), 1.0, kShadingEps);
    // POV-Ray's `specular`, exponent 1/roughness = 20: cos(7.5°)^20.
    const Highlight h20{HighlightModel::kBlinnPhong, {1, 1, 1}, 20, false};
    EXPECT_NEAR(highlight_factor(h20, kN, kD, kL), kBlinn10 * kBlinn10, kShadingEps);
}

TEST(ShadingTest, TimesNDotLTrueMultipliesTheHighlight) {
    for (const auto model : {HighlightModel::kPhong, HighlightModel::kBlinnPhong}) {
        const double plain = model == HighlightModel::kPhong ? kPhong10 : kBlinn10;
        const Highlight off{model, {1, 1, 1}, 10, false};
        const Highlight on{model, {1, 1, 1}, 10, true};
        EXPECT_NEAR(highlight_factor(off, kN, kD, kL), plain, kShadingEps);
        EXPECT_NEAR(highlight_factor(on, kN, kD, kL), plain * kNdotL, kShadingEps);
        const Material m = glossy(model, 10, true, {1, 1, 1});
        expect_rgb_near(direct_light(m, kN, kD, kL, {1, 1, 1}),
                        {plain * kNdotL, plain * kNdotL, plain * kNdotL});
    }
}

TEST(ShadingTest, FullModelSumsDiffuseAndHighlight) {
    Material m = glossy(HighlightModel::kPhong, 10, false, {0.5, 0.5, 0.5});
    m.diffuse = Rgb{0.2, 0.4, 0.8};
    const Rgb I{1, 0.5, 2};
    const Rgb want{(0.2 * kNdotL + 0.5 * kPhong10) * 1, (0.4 * kNdotL + 0.5 * kPhong10) * 0.5,
                   (0.8 * kNdotL + 0.5 * kPhong10) * 2};
    expect_rgb_near(direct_light(m, kN, kD, kL, I), want);
    // Term selection.
    expect_rgb_near(direct_light(m, kN, kD, kL, I, kTermDiffuse),
                    {0.2 * kNdotL, 0.4 * kNdotL * 0.5, 0.8 * kNdotL * 2});
    expect_rgb_near(direct_light(m, kN, kD, kL, I, kTermGlossy),
                    {0.5 * kPhong10, 0.5 * kPhong10 * 0.5, 0.5 * kPhong10 * 2});
    expect_rgb_near(direct_light(m, kN, kD, kL, I, kTermAmbient | kTermMirror), {0, 0, 0});
}

TEST(ShadingTest, LightBehindTheSurfaceGivesZero) {
    Material m = glossy(HighlightModel::kPhong, 10, false, {1, 1, 1});
    m.diffuse = Rgb{1, 1, 1};
    const Rgb I{1, 1, 1};
    expect_rgb_near(direct_light(m, kN, kD, -kN, I), {0, 0, 0});
    expect_rgb_near(direct_light(m, kN, kD, at(120), I), {0, 0, 0});
    // Just below the horizon, R = 2(N·L)N − L still points up-ish towards a grazing viewer,
    // so the Phong factor alone is positive; the light must still contribute nothing.
    const Vec3 below = normalize(Vec3{1, 0, -0.2});
    const Vec3 grazing_view = normalize(Vec3{-1, 0, 0.05});
    const Highlight h{HighlightModel::kPhong, {1, 1, 1}, 1, false};
    EXPECT_GT(highlight_factor(h, kN, -grazing_view, below), 0.0);
    expect_rgb_near(direct_light(m, kN, -grazing_view, below, I), {0, 0, 0});
    Material blinn = glossy(HighlightModel::kBlinnPhong, 1, false, {1, 1, 1});
    expect_rgb_near(direct_light(blinn, kN, -grazing_view, below, I), {0, 0, 0});
    // Exactly at the horizon (N·L = 0 < 1e-10).
    expect_rgb_near(direct_light(m, kN, kD, {1, 0, 0}, I), {0, 0, 0});
}

TEST(ShadingTest, FrontSideThresholdIsOneE10) {
    const Material m = lambert({1, 1, 1});
    // N·L = 2e-10 ≥ 1e-10 contributes; N·L = 5e-11 does not.
    const Vec3 just_above = normalize(Vec3{1, 0, 2e-10});
    const Vec3 too_low = normalize(Vec3{1, 0, 5e-11});
    EXPECT_GT(direct_light(m, kN, kD, just_above, {1, 1, 1}).r, 0.0);
    EXPECT_EQ(direct_light(m, kN, kD, too_low, {1, 1, 1}).r, 0.0);
}

TEST(ShadingTest, BlinnWithLightOppositeTheViewerIsFinite) {
    // L = −V: L + V = 0 and H is undefined.
    const Highlight h{HighlightModel::kBlinnPhong, {1, 1, 1}, 10, false};
    for (const Vec3& V : {kV, kN, at(80)}) {
        const Vec3 D = -V, L = -V;
        const double f = highlight_factor(h, kN, D, L);
        EXPECT_TRUE(std::isfinite(f)) << f;
        EXPECT_EQ(f, 0.0);
        Material m = glossy(HighlightModel::kBlinnPhong, 10, true, {1, 1, 1});
        m.diffuse = Rgb{0.5, 0.5, 0.5};
        const Rgb c = direct_light(m, kN, D, L, {1, 1, 1});
        EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    }
}

TEST(ShadingTest, MaterialWithoutTermsGivesBlack) {
    Material m;
    m.name = "empty";
    m.mirror = Rgb{1, 1, 1};
    expect_rgb_near(direct_light(m, kN, kD, kL, {1, 1, 1}), {0, 0, 0});
}

}  // namespace
}  // namespace cc
