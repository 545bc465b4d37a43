// Light attenuation, the POV-Ray spot profile and the grid area light's sample positions and
// hierarchical weights (docs/povray-facts.md §4), against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "engine/lights/light.h"

namespace cc {
namespace {

constexpr double kLightEps = 1e-12;

double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

// The unit vector from a lit point to a spot light whose axis is `axis`, for a point seen from
// the light at `degrees` off the axis.
Vec3 to_light_at(const Vec3& axis, double degrees) {
    const Vec3 a = normalize(axis);
    const Vec3 side = normalize(cross(a, std::abs(a.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0}));
    const double t = radians(degrees);
    return -(a * std::cos(t) + side * std::sin(t));
}

// ---------------------------------------------------------------------------------------------
// falloff_factor

TEST(FalloffTest, NoneIsOneAtAnyDistance) {
    for (const double d : {1e-6, 0.5, 1.0, 7.0, 1e6})
        EXPECT_EQ(falloff_factor(NoFalloff{}, d), 1.0);
}

TEST(FalloffTest, InverseSquare) {
    EXPECT_DOUBLE_EQ(falloff_factor(InverseSquareFalloff{}, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(falloff_factor(InverseSquareFalloff{}, 2.0), 0.25);
    EXPECT_DOUBLE_EQ(falloff_factor(InverseSquareFalloff{}, 0.5), 4.0);
    EXPECT_DOUBLE_EQ(falloff_factor(InverseSquareFalloff{}, 10.0), 0.01);
}

TEST(FalloffTest, PovrayFadeIsOneAtFadeDistanceAndTwoAtZero) {
    const PovrayFade fade{3.0, 2.0};
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 3.0), 1.0);
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 0.0), 2.0);
    // 2 / (1 + (6/3)²) = 0.4;  2 / (1 + (1.5/3)²) = 1.6.
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 6.0), 0.4);
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 1.5), 1.6);
}

TEST(FalloffTest, PovrayFadeLinearPower) {
    const PovrayFade fade{5.0, 1.0};
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 5.0), 1.0);
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 0.0), 2.0);
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 10.0), 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(falloff_factor(fade, 15.0), 0.5);
}

TEST(FalloffTest, PovrayFadeFractionalPower) {
    // 2 / (1 + (8/2)^0.5) = 2/3.
    EXPECT_DOUBLE_EQ(falloff_factor(PovrayFade{2.0, 0.5}, 8.0), 2.0 / 3.0);
}

// ---------------------------------------------------------------------------------------------
// spot_factor: c = −L·a; c ≤ 0 → 0; c^tightness; smoothstep in cosine space between
// cos(falloff) and cos(radius).

const Vec3 kAxis = normalize(Vec3{0.3, -1, 0.2});

TEST(SpotTest, OnAxisAndInsideRadiusIsOne) {
    const PovraySpotProfile p{10, 25, 0};
    EXPECT_NEAR(spot_factor(p, kAxis, -kAxis), 1.0, kLightEps);
    EXPECT_NEAR(spot_factor(p, kAxis, to_light_at(kAxis, 5)), 1.0, kLightEps);
    EXPECT_NEAR(spot_factor(p, kAxis, to_light_at(kAxis, 9.9)), 1.0, kLightEps);
}

TEST(SpotTest, SmoothstepBandInCosineSpace) {
    // t = (cos 15° − cos 25°)/(cos 10° − cos 25°) = 0.759464…, (3 − 2t)t² = 0.854262923755…
    const PovraySpotProfile p{10, 25, 0};
    EXPECT_NEAR(spot_factor(p, kAxis, to_light_at(kAxis, 15)), 0.8542629237554528, 1e-12);
    // At 20°: t = 0.4613…, (3 − 2t)t² = 0.388761214153…
    EXPECT_NEAR(spot_factor(p, kAxis, to_light_at(kAxis, 20)), 0.38876121415315373, 1e-12);
    // Monotonic through the band, 1 at the radius and 0 at the falloff edge.
    double previous = 1.0;
    for (double deg = 10.05; deg < 25; deg += 0.5) {
        const double f = spot_factor(p, kAxis, to_light_at(kAxis, deg));
        EXPECT_LE(f, previous) << deg;
        EXPECT_GT(f, 0) << deg;
        previous = f;
    }
}

TEST(SpotTest, OutsideFalloffIsZero) {
    const PovraySpotProfile p{10, 25, 0};
    EXPECT_EQ(spot_factor(p, kAxis, to_light_at(kAxis, 25.1)), 0.0);
    EXPECT_EQ(spot_factor(p, kAxis, to_light_at(kAxis, 60)), 0.0);
    EXPECT_EQ(spot_factor(p, kAxis, to_light_at(kAxis, 89)), 0.0);
}

TEST(SpotTest, BehindTheLightIsZero) {
    // c ≤ 0: the point is behind the light's plane, whatever the profile.
    const PovraySpotProfile wide{100, 120, 0};
    EXPECT_EQ(spot_factor(wide, kAxis, to_light_at(kAxis, 90.5)), 0.0);
    EXPECT_EQ(spot_factor(wide, kAxis, to_light_at(kAxis, 135)), 0.0);
    EXPECT_EQ(spot_factor(wide, kAxis, kAxis), 0.0);
}

TEST(SpotTest, RadiusEqualToFalloffIsAStep) {
    const PovraySpotProfile p{20, 20, 0};
    EXPECT_NEAR(spot_factor(p, kAxis, to_light_at(kAxis, 19.9)), 1.0, kLightEps);
    EXPECT_EQ(spot_factor(p, kAxis, to_light_at(kAxis, 20.1)), 0.0);
    const double f = spot_factor(p, kAxis, to_light_at(kAxis, 20));
    EXPECT_TRUE(f == 0.0 || f == 1.0) << f;
    EXPECT_TRUE(std::isfinite(f));
}

TEST(SpotTest, TightnessIsAPowerOfTheCosine) {
    // Inside the radius: cos(5°)^5 = 0.981117743712…
    EXPECT_NEAR(spot_factor(PovraySpotProfile{10, 25, 5}, kAxis, to_light_at(kAxis, 5)),
                0.9811177437124655, 1e-12);
    // In the band, tightness and smoothstep multiply: cos(15°)^20 · 0.854262… = 0.427038587…
    EXPECT_NEAR(spot_factor(PovraySpotProfile{10, 25, 20}, kAxis, to_light_at(kAxis, 15)),
                0.4270385873746502, 1e-12);
    // Tightness 0 leaves the on-axis value at 1.
    EXPECT_NEAR(spot_factor(PovraySpotProfile{10, 25, 0}, kAxis, -kAxis), 1.0, kLightEps);
}

TEST(SpotTest, RadiusBeyondNinetyDegreesSkipsTheSpline) {
    // cos(radius) ≤ 0: POV-Ray applies no smoothstep, only c^tightness: cos(60°)² = 0.25.
    EXPECT_NEAR(spot_factor(PovraySpotProfile{100, 120, 2}, kAxis, to_light_at(kAxis, 60)), 0.25,
                1e-12);
    EXPECT_NEAR(spot_factor(PovraySpotProfile{100, 120, 0}, kAxis, to_light_at(kAxis, 85)), 1.0,
                kLightEps);
}

// ---------------------------------------------------------------------------------------------
// grid_area_samples

const Vec3 kCenter{1, 5, -2};
const Vec3 kAxis1{2, 0, 0};
const Vec3 kAxis2{0, 0, 3};

// Weights indexed [v][u], recovered from the sample positions (the axes are orthogonal), and a
// check that every sample sits on a grid node.
std::vector<std::vector<double>> weight_grid(int n1, int n2) {
    const GridAreaLight light{kCenter, kAxis1, kAxis2, n1, n2, NoFalloff{}};
    std::vector<std::vector<double>> w(static_cast<std::size_t>(n2),
                                       std::vector<double>(static_cast<std::size_t>(n1), 0.0));
    for (const ShadowSample& s : grid_area_samples(light)) {
        const Vec3 off = s.position - kCenter;
        const double fu = dot(off, kAxis1) / dot(kAxis1, kAxis1) + 0.5;
        const double fv = dot(off, kAxis2) / dot(kAxis2, kAxis2) + 0.5;
        const double gu = n1 > 1 ? fu * (n1 - 1) : 0.0, gv = n2 > 1 ? fv * (n2 - 1) : 0.0;
        const long u = std::lround(gu), v = std::lround(gv);
        EXPECT_NEAR(gu, static_cast<double>(u), 1e-9);
        EXPECT_NEAR(gv, static_cast<double>(v), 1e-9);
        EXPECT_NEAR(off.y, 0.0, 1e-12);
        if (n1 == 1) {
            EXPECT_NEAR(fu, 0.5, 1e-12);  // an axis with one sample contributes 0
        }
        if (n2 == 1) {
            EXPECT_NEAR(fv, 0.5, 1e-12);
        }
        EXPECT_TRUE(u >= 0 && u < n1 && v >= 0 && v < n2) << u << "," << v;
        if (u < 0 || u >= n1 || v < 0 || v >= n2) continue;
        auto& cell = w[static_cast<std::size_t>(v)][static_cast<std::size_t>(u)];
        EXPECT_EQ(cell, 0.0) << "two samples at node " << u << "," << v;
        cell += s.weight;
    }
    return w;
}

void expect_1d_weights(int n, const std::vector<double>& want) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const auto along1 = weight_grid(n, 1);
    ASSERT_EQ(along1.size(), 1u);
    for (int u = 0; u < n; ++u) {
        EXPECT_NEAR(along1[0][static_cast<std::size_t>(u)], want[static_cast<std::size_t>(u)],
                    kLightEps)
            << "axis1 u=" << u;
    }
    const auto along2 = weight_grid(1, n);
    for (int v = 0; v < n; ++v) {
        EXPECT_NEAR(along2[static_cast<std::size_t>(v)][0], want[static_cast<std::size_t>(v)],
                    kLightEps)
            << "axis2 v=" << v;
    }
}

TEST(GridAreaTest, ThreeSamplesAreOneTwoOneOverFour) {
    expect_1d_weights(3, {0.25, 0.5, 0.25});
}

TEST(GridAreaTest, FiveSamplesAreOneTwoTwoTwoOneOverEight) {
    expect_1d_weights(5, {1.0 / 8, 2.0 / 8, 2.0 / 8, 2.0 / 8, 1.0 / 8});
}

TEST(GridAreaTest, FourAndEightSamplesAreUniform) {
    expect_1d_weights(4, {0.25, 0.25, 0.25, 0.25});
    expect_1d_weights(8, std::vector<double>(8, 1.0 / 8));
}

TEST(GridAreaTest, SixSamplesAreTwoHalvesOfOneTwoOne) {
    expect_1d_weights(6, {1.0 / 8, 2.0 / 8, 1.0 / 8, 1.0 / 8, 2.0 / 8, 1.0 / 8});
}

TEST(GridAreaTest, TwoSamplesAndOneSample) {
    expect_1d_weights(2, {0.5, 0.5});
    const auto single = weight_grid(1, 1);
    EXPECT_NEAR(single[0][0], 1.0, kLightEps);
    const auto samples = grid_area_samples({kCenter, kAxis1, kAxis2, 1, 1, NoFalloff{}});
    ASSERT_EQ(samples.size(), 1u);
    EXPECT_EQ(samples[0].position, kCenter);
}

TEST(GridAreaTest, FiveByThreeIsTheTensorProduct) {
    const std::vector<double> w5{1.0 / 8, 2.0 / 8, 2.0 / 8, 2.0 / 8, 1.0 / 8};
    const std::vector<double> w3{0.25, 0.5, 0.25};
    const auto w = weight_grid(5, 3);
    for (std::size_t v = 0; v < 3; ++v) {
        for (std::size_t u = 0; u < 5; ++u) {
            EXPECT_NEAR(w[v][u], w5[u] * w3[v], kLightEps) << "u=" << u << " v=" << v;
        }
    }
    const auto t = weight_grid(3, 5);  // and transposed
    for (std::size_t v = 0; v < 5; ++v) {
        for (std::size_t u = 0; u < 3; ++u) {
            EXPECT_NEAR(t[v][u], w3[u] * w5[v], kLightEps) << "u=" << u << " v=" << v;
        }
    }
}

TEST(GridAreaTest, WeightsSumToOne) {
    for (int n1 = 1; n1 <= 9; ++n1) {
        for (int n2 = 1; n2 <= 9; ++n2) {
            double sum = 0;
            for (const ShadowSample& s :
                 grid_area_samples({kCenter, kAxis1, kAxis2, n1, n2, NoFalloff{}})) {
                EXPECT_GT(s.weight, 0);
                sum += s.weight;
            }
            EXPECT_NEAR(sum, 1.0, 1e-12) << n1 << "x" << n2;
        }
    }
    double sum = 0;
    for (const ShadowSample& s : grid_area_samples({kCenter, kAxis1, kAxis2, 64, 17, {}})) {
        sum += s.weight;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(GridAreaTest, PositionsSpanTheAxesCornersIncluded) {
    // C + (u/(n1−1) − ½)·A1 + (v/(n2−1) − ½)·A2: the four corners are C ± A1/2 ± A2/2.
    const auto samples = grid_area_samples({kCenter, kAxis1, kAxis2, 5, 3, NoFalloff{}});
    ASSERT_EQ(samples.size(), 15u);
    auto has = [&](const Vec3& p) {
        for (const ShadowSample& s : samples) {
            if (length(s.position - p) < 1e-12) return true;
        }
        return false;
    };
    EXPECT_TRUE(has(kCenter - kAxis1 * 0.5 - kAxis2 * 0.5));
    EXPECT_TRUE(has(kCenter + kAxis1 * 0.5 - kAxis2 * 0.5));
    EXPECT_TRUE(has(kCenter - kAxis1 * 0.5 + kAxis2 * 0.5));
    EXPECT_TRUE(has(kCenter + kAxis1 * 0.5 + kAxis2 * 0.5));
    EXPECT_TRUE(has(kCenter));                                 // u = 2, v = 1
    EXPECT_TRUE(has(kCenter + kAxis1 * 0.25 - kAxis2 * 0.5));  // u = 3, v = 0
    for (int u = 0; u < 5; ++u) {
        for (int v = 0; v < 3; ++v) {
            EXPECT_TRUE(has(kCenter + kAxis1 * (u / 4.0 - 0.5) + kAxis2 * (v / 2.0 - 0.5)))
                << u << "," << v;
        }
    }
    // Every sample lies within the rectangle.
    for (const ShadowSample& s : samples) {
        const Vec3 off = s.position - kCenter;
        EXPECT_LE(std::abs(dot(off, kAxis1)) / dot(kAxis1, kAxis1), 0.5 + 1e-12);
        EXPECT_LE(std::abs(dot(off, kAxis2)) / dot(kAxis2, kAxis2), 0.5 + 1e-12);
    }
}

TEST(GridAreaTest, NonAxisAlignedAxes) {
    const Vec3 a1{1, 1, 0}, a2{0, 0, 0.5}, c{-1, 2, 3};
    const auto samples = grid_area_samples({c, a1, a2, 3, 3, NoFalloff{}});
    ASSERT_EQ(samples.size(), 9u);
    double sum = 0;
    Vec3 mean;
    for (const ShadowSample& s : samples) {
        sum += s.weight;
        mean += s.position * s.weight;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // The weights are symmetric, so their centroid is the centre.
    EXPECT_NEAR(length(mean - c), 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// light_arrival

TEST(LightArrivalTest, PointLightWithInverseSquare) {
    const Light light{"p", {2, 4, 8}, false, PointLight{{0, 3, 4}, InverseSquareFalloff{}}};
    const auto a = light_arrival(light, {0, 0, 0});
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->distance, 5.0, kLightEps);
    EXPECT_NEAR(a->to_light.y, 0.6, kLightEps);
    EXPECT_NEAR(a->to_light.z, 0.8, kLightEps);
    EXPECT_NEAR(a->intensity.r, 2.0 / 25, kLightEps);
    EXPECT_NEAR(a->intensity.g, 4.0 / 25, kLightEps);
    EXPECT_NEAR(a->intensity.b, 8.0 / 25, kLightEps);
}

TEST(LightArrivalTest, DirectionalLight) {
    const Light light{"d", {1, 1, 1}, false, DirectionalLight{normalize(Vec3{0, -1, -1})}};
    const auto a = light_arrival(light, {5, 6, 7});
    ASSERT_TRUE(a);
    EXPECT_EQ(a->distance, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(a->to_light.y, std::sqrt(0.5), kLightEps);
    EXPECT_NEAR(a->to_light.z, std::sqrt(0.5), kLightEps);
    EXPECT_EQ(a->intensity, (Rgb{1, 1, 1}));
}

TEST(LightArrivalTest, SpotLightOutsideConeSendsNothing) {
    const Light light{
        "s",
        {1, 1, 1},
        false,
        SpotLight{{0, 10, 0}, {0, 0, 0}, PovrayFade{10, 2}, PovraySpotProfile{10, 20, 0}}};
    const auto on_axis = light_arrival(light, {0, 0, 0});
    ASSERT_TRUE(on_axis);
    EXPECT_NEAR(on_axis->intensity.r, 1.0, kLightEps);  // fade 1 at d = fade_distance
    EXPECT_FALSE(light_arrival(light, {10, 0, 0}));     // 45° off axis
}

TEST(LightArrivalTest, AreaLightShadesFromItsCentre) {
    const Light light{"a",
                      {1, 1, 1},
                      true,
                      GridAreaLight{{0, 4, 0}, {2, 0, 0}, {0, 0, 2}, 3, 3, PovrayFade{2, 1}}};
    const auto a = light_arrival(light, {0, 0, 0});
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->distance, 4.0, kLightEps);
    EXPECT_NEAR(a->intensity.g, 2.0 / 3.0, kLightEps);  // 2 / (1 + 4/2)
}

// The packet path's lanes give, bit for bit, the single-point arrival at every lane's point,
// for every kind of light and falloff, and nothing at a lane without a point, whatever number
// that lane holds.
TEST(LightArrivalTest, LanesEqualOnePointAtATime) {
    const std::vector<Light> lights{
        {"none", {1, 2, 3}, true, PointLight{{0, 3, 4}, NoFalloff{}}},
        {"square", {1, 2, 3}, true, PointLight{{1, 3, -4}, InverseSquareFalloff{}}},
        {"fade", {1, 2, 3}, true, PointLight{{-2, 5, 1}, PovrayFade{3, 2}}},
        {"spot",
         {1, 1, 1},
         true,
         SpotLight{{0, 10, 0}, {0, 0, 0}, PovrayFade{10, 2}, PovraySpotProfile{10, 20, 2}}},
        {"sun", {1, 1, 1}, true, DirectionalLight{normalize(Vec3{0, -1, -1})}},
        {"grid",
         {1, 1, 1},
         true,
         GridAreaLight{{0, 4, 0}, {2, 0, 0}, {0, 0, 2}, 3, 3, NoFalloff{}}},
        {"rect", {1, 1, 1}, true, RectAreaLight{{0, 4, 0}, {1, 0, 0}, {0, 0, 1}, 2, 7}},
    };
    // Every lane differs, and lane 3 sits on the point light "none" (no arrival there).
    PointLanes points;
    for (int k = 0; k < kLanes; ++k) {
        points.p.set(k, {0.37 * k - 2, 0.11 * k * k, std::sin(k) * 3});
        points.present[k] = k % 5 != 4;
    }
    points.p.set(3, {0, 3, 4});
    for (const Light& light : lights) {
        ArrivalLanes out;
        light_arrivals(light, points, out);
        for (int k = 0; k < kLanes; ++k) {
            const auto lane = out.at(k);
            if (!points.present[k]) {
                EXPECT_FALSE(lane) << light.name << ": lane " << k << " has no point";
                continue;
            }
            const auto one = light_arrival(light, points.p.at(k));
            ASSERT_EQ(lane.has_value(), one.has_value()) << light.name << " lane " << k;
            if (!one) continue;
            EXPECT_EQ(lane->to_light, one->to_light) << light.name << " lane " << k;
            EXPECT_EQ(lane->distance, one->distance) << light.name << " lane " << k;
            EXPECT_EQ(lane->intensity, one->intensity) << light.name << " lane " << k;
        }
    }
    ArrivalLanes none;
    light_arrivals(lights[0], points, none);
    EXPECT_FALSE(none.at(3)) << "a light at the point itself sends nothing";
}

}  // namespace
}  // namespace cc

// ---------------------------------------------------------------------------------------------
// Blender spot profile and the physical rectangular area light.
namespace cc {
namespace {

TEST(BlenderSpot, CosineTimesSmoothstepInsideTheCone) {
    const Vec3 axis{0, -1, 0};
    const BlenderSpotProfile p{60, 0.5};  // c0 = cos 30°
    const double c0 = std::cos(radians(30));
    EXPECT_NEAR(spot_factor(p, axis, to_light_at(axis, 0)), 1.0, kLightEps);
    EXPECT_EQ(spot_factor(p, axis, to_light_at(axis, 31)), 0.0);
    const double c = std::cos(radians(25));
    const double x = (c - c0) / ((1 - c0) * 0.5);
    ASSERT_LT(x, 1);
    EXPECT_NEAR(spot_factor(p, axis, to_light_at(axis, 25)), c * (3 * x * x - 2 * x * x * x),
                1e-12);
    const double c10 = std::cos(radians(10));
    EXPECT_NEAR(spot_factor(p, axis, to_light_at(axis, 10)), c10, 1e-12);  // x ≥ 1: cos α only
    EXPECT_NEAR(spot_factor(BlenderSpotProfile{60, 0}, axis, to_light_at(axis, 29)),
                std::cos(radians(29)), 1e-12);  // blend 0: a hard edge
}

// On-axis irradiance from a square of radiance L (half side s, height h), sum over its four
// corner rectangles: E = 4L·X/√(1+X²)·atan(X/√(1+X²)), X = s/h; the engine's Lambert value for
// ρd = 1 is E/π with L = π·I/A.
TEST(RectAreaLight, ConvergesToTheSquareFormFactor) {
    const double s = 0.5, h = 0.8;
    Light light;
    light.intensity = {1, 1, 1};
    const RectAreaLight rect{{0, h, 0}, {2 * s, 0, 0}, {0, 0, -2 * s}, 64, 7};
    light.kind = rect;
    // axis1 × axis2 = (2s,0,0)×(0,0,−2s) = (0, 4s², 0): emits up, away from the point.
    EXPECT_TRUE(rect_area_arrivals(light, rect, {0, 0, 0}).empty());
    const RectAreaLight down{{0, h, 0}, {0, 0, -2 * s}, {2 * s, 0, 0}, 64, 7};
    light.kind = down;
    double sum = 0;
    for (const auto& a : rect_area_arrivals(light, down, {0, 0, 0})) {
        sum += a.intensity.r * a.to_light.y;
    }
    const double X = s / h, q = X / std::sqrt(1 + X * X);
    const double A = 4 * s * s;
    const double expected = 4 * (std::numbers::pi / A) * q * std::atan(q) / std::numbers::pi;
    EXPECT_NEAR(sum / expected, 1.0, 1e-4);
    // Far away it is a point light of intensity I times cos θ' (a Lambertian emitter).
    double far = 0;
    for (const auto& a : rect_area_arrivals(light, down, {0, h - 1000, 0})) far += a.intensity.r;
    EXPECT_NEAR(far * 1000 * 1000, 1.0, 1e-5);
}

TEST(RectAreaLight, DeterministicAndSeedDependent) {
    Light light;
    light.intensity = {1, 1, 1};
    const RectAreaLight a{{0, 1, 0}, {0, 0, -1}, {1, 0, 0}, 3, 1};
    RectAreaLight b = a;
    b.seed = 2;
    const auto x = rect_area_arrivals(light, a, {0.1, 0, 0.2});
    const auto y = rect_area_arrivals(light, a, {0.1, 0, 0.2});
    const auto z = rect_area_arrivals(light, b, {0.1, 0, 0.2});
    ASSERT_EQ(x.size(), 9u);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i].distance, y[i].distance);
    EXPECT_NE(x[0].distance, z[0].distance);
}

}  // namespace
}  // namespace cc
