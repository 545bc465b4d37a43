// The light field (scene.h LightFieldLight, engine/lights/light_field.h light_field_arrivals)
// through its exact relations: a constant table is the rect_area light of the same radiance, a
// table varying only with position is the sum of the rect_area lights of its cells, both to the
// bit; against closed forms where the table's cells follow the strata; and its stability cases
// (grazing directions at the edges of the table, zero radiance in some directions).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

#include "engine/integrator.h"
#include "engine/lights/light.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

// A light field over the rectangle center ± A1/2 ± A2/2 emitting down (A1 × A2 = −y), of
// intensity I, with table entries from f(iu, iv, iθ, iφ).
template <typename F>
Light light_field(const Rgb& intensity, int nu, int nv, int ntheta, int nphi, int samples,
                  std::uint64_t seed, F f) {
    LightFieldLight field{{0.2, 2, -0.1}, {1.5, 0, 0}, {0, 0, 1.2}, samples, seed, {}};
    field.table = {nu, nv, ntheta, nphi, {}};
    for (int iv = 0; iv < nv; ++iv)
        for (int iu = 0; iu < nu; ++iu)
            for (int it = 0; it < ntheta; ++it)
                for (int ip = 0; ip < nphi; ++ip) field.table.radiance.push_back(f(iu, iv, it, ip));
    return {"field", intensity, true, field};
}

const LightFieldLight& field_of(const Light& l) {
    return std::get<LightFieldLight>(l.kind);
}

// The rect_area light of the same rectangle, samples and seed.
Light rect_of(const Light& l, const Rgb& intensity) {
    const LightFieldLight& f = field_of(l);
    return {"rect", intensity, l.shadows,
            RectAreaLight{f.center, f.axis1, f.axis2, f.samples, f.seed}};
}

const std::vector<Vec3> kPoints = {
    {0, 0, 0}, {0.9, 0.1, -0.7}, {-3, 0.5, 2}, {0.2, 1.999, -0.1}, {5, 1.9, 0}};

void expect_same_arrivals(const std::vector<LightArrival>& a, const std::vector<LightArrival>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].to_light, b[i].to_light) << i;
        EXPECT_EQ(a[i].distance, b[i].distance) << i;
        EXPECT_EQ(a[i].intensity, b[i].intensity) << i;
    }
}

// A Lambert ground and a sphere under the light, seen from above; `lights` as given.
Scene scene_with(const std::vector<Light>& lights) {
    Scene s;
    s.image = {24, 16, 1};
    s.camera = PerspectiveCamera{{0, 4, 5}, {0, 0, 0}, {0, 1, 0}, 50};
    s.lights = lights;
    Material m;
    m.name = "matte";
    m.diffuse = Rgb{0.8, 0.6, 0.4};
    s.materials = {m};
    s.objects = {{"ground", 0, Plane{{0, 1, 0}, 0}}, {"ball", 0, Sphere{{0.3, 0.6, 0.2}, 0.5}}};
    return s;
}

Image render_scene(const Scene& s) {
    RenderOptions options;
    options.threads = 2;
    return render(s, options);
}

// Bit for bit, and lit somewhere (a black image would prove nothing).
void expect_same_image(const Image& a, const Image& b) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_GT(*std::max_element(a.pixels.begin(), a.pixels.end()), 0.0f);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i];
    EXPECT_EQ(differ, 0u) << "values that differ";
}

// (a) T ≡ c, one position cell: L = (π·I/A)·c is the radiance of the rect_area light of
// intensity c ⊙ I, and the engine's arrivals are the same numbers, stratum by stratum.
TEST(LightField, ConstantTableIsTheRectAreaLightToTheBit) {
    const Rgb I{1.3, 0.7, 0.2}, c{0.37, 1, 2.5};
    const Light one = light_field(I, 1, 1, 3, 5, 4, 11, [](int, int, int, int) {
        return Rgb{1, 1, 1};
    });
    const Light scaled = light_field(I, 1, 1, 3, 5, 4, 11, [&](int, int, int, int) { return c; });
    for (const Vec3& p : kPoints) {
        const auto want =
            rect_area_arrivals(rect_of(one, I), std::get<RectAreaLight>(rect_of(one, I).kind), p);
        expect_same_arrivals(light_field_arrivals(one, field_of(one), 0, p), want);
        const Light r = rect_of(scaled, I * c);
        expect_same_arrivals(light_field_arrivals(scaled, field_of(scaled), 0, p),
                             rect_area_arrivals(r, std::get<RectAreaLight>(r.kind), p));
    }
    expect_same_image(render_scene(scene_with({scaled})),
                      render_scene(scene_with({rect_of(scaled, I * c)})));
}

// (b) T depends on the position cell only: the light field is the sum of its cells' rect_area
// lights (scene.h light_field_cell, intensity I_c ⊙ T_c), arrival for arrival, and pixel for
// pixel in a scene lit by it alone (the engine adds a light field's cells in the order of the
// lights of the sum, from 0). A cell of zero radiance sends nothing and casts no shadow ray.
TEST(LightField, PositionTableIsTheSumOfItsCellsRectAreaLights) {
    const Rgb I{2, 1, 0.5};
    const auto T = [](int iu, int iv) {
        return iu == 1 && iv == 0 ? Rgb{0, 0, 0} : Rgb{0.5 + iu, 1.0 + 0.25 * iv, 2.0 - 0.5 * iu};
    };
    const Light l =
        light_field(I, 3, 2, 2, 3, 3, 5, [&](int iu, int iv, int, int) { return T(iu, iv); });
    const LightFieldLight& f = field_of(l);
    std::vector<Light> cells;
    for (int c = 0; c < 6; ++c) {
        const Light cell{"cell" + std::to_string(c),
                         light_field_cell_intensity(l.intensity, f) * T(c % 3, c / 3), true,
                         light_field_cell(f, c)};
        for (const Vec3& p : kPoints) {
            const auto got = light_field_arrivals(l, f, c, p);
            if (c == 1) {
                EXPECT_TRUE(got.empty());
                continue;
            }
            expect_same_arrivals(got,
                                 rect_area_arrivals(cell, std::get<RectAreaLight>(cell.kind), p));
        }
        cells.push_back(cell);
    }
    // Cell (a, b) is the sub-rectangle [a/nu, (a+1)/nu) × [b/nv, (b+1)/nv) of the light.
    const RectAreaLight last = light_field_cell(f, 5);
    EXPECT_NEAR(last.center.x, f.center.x + f.axis1.x / 3, 1e-15);
    EXPECT_NEAR(last.center.z, f.center.z + f.axis2.z / 4, 1e-15);
    EXPECT_EQ(last.axis1, f.axis1 / 3);
    EXPECT_EQ(last.seed, f.seed + (std::uint64_t{5} << 32));
    expect_same_image(render_scene(scene_with({l})), render_scene(scene_with(cells)));
}

// Against a closed form, with the table's cells on the strata: the on-axis irradiance from a
// square of radiance L (half side s, height h) is E = 4L·q·atan(q), q = X/√(1+X²), X = s/h
// (lights_test.cpp); the engine's Lambert value for ρd = 1 is E/π.
//   Position: a 2×2 table on the square's four corner rectangles, each a quarter of E: the
//   light gives E/π·ΣT/4.
//   Direction: nφ = 2, T = 1 for φ ∈ [0, π) (ω·Â2 ≥ 0, the half of the square on −A2 seen from
//   the axis) and 0 for φ ∈ [π, 2π): half of E/π, the boundary between strata for even n.
TEST(LightField, AgainstTheSquareFormFactor) {
    const double s = 0.5, h = 0.8, X = s / h, q = X / std::sqrt(1 + X * X);
    const double A = 4 * s * s,
                 E = 4 * (std::numbers::pi / A) * q * std::atan(q);  // per unit intensity
    auto irradiance = [&](const Light& l, const Vec3& p) {
        const LightFieldLight& f = field_of(l);
        double sum = 0;
        for (int c = 0; c < f.table.u_cells * f.table.v_cells; ++c) {
            for (const auto& a : light_field_arrivals(l, f, c, p))
                sum += a.intensity.r * a.to_light.y;
        }
        return sum;
    };
    const auto make = [&](int nu, int nv, int nphi, int n, auto t) {
        Light l = light_field({1, 1, 1}, nu, nv, 1, nphi, n, 3, t);
        auto& f = std::get<LightFieldLight>(l.kind);
        f.center = {0, h, 0};
        f.axis1 = {2 * s, 0, 0};
        f.axis2 = {0, 0, 2 * s};
        return l;
    };
    const double t[4] = {0.25, 1, 3, 0};
    // 128² strata per cell: the estimate's error, measured over seeds 3, 4, 5, is below 2e-5.
    const Light position = make(2, 2, 1, 128, [&](int iu, int iv, int, int) {
        const double v = t[iv * 2 + iu];
        return Rgb{v, v, v};
    });
    EXPECT_NEAR(irradiance(position, {0, 0, 0}) / (E / std::numbers::pi * (0.25 + 1 + 3 + 0) / 4),
                1.0, 1e-4);
    const Light half = make(1, 1, 2, 64, [](int, int, int, int ip) {
        return ip == 0 ? Rgb{1, 1, 1} : Rgb{0, 0, 0};
    });
    EXPECT_NEAR(irradiance(half, {0, 0, 0}) / (E / std::numbers::pi / 2), 1.0, 1e-4);
    // ω·Â2 ≥ 0 at the strata on −A2 only: the half of the square at z < 0 when seen from p.
    for (const auto& a : light_field_arrivals(half, field_of(half), 0, {0, 0, 0})) {
        EXPECT_LT(a.to_light.z, 0);
    }
}

// θ from the normal: with nθ = 2 the cells meet at 45°. Below the centre of a square of half
// side s at height h ≥ s·√2 every point of it is within 45° of the normal, so T = (1, 0) is the
// rect_area light there (to the bit) and T = (0, 1) sends nothing; from a point 3h to the side
// every point is beyond 45°, and the two swap.
TEST(LightField, ThetaCellsMeetAtTheirAngle) {
    const double s = 0.5, h = 0.8;
    ASSERT_GE(h, s * std::sqrt(2.0));
    const auto make = [&](const Rgb& near, const Rgb& far) {
        Light l = light_field({1, 2, 3}, 1, 1, 2, 1, 8, 4,
                              [&](int, int, int it, int) { return it == 0 ? near : far; });
        auto& f = std::get<LightFieldLight>(l.kind);
        f.center = {0, h, 0};
        f.axis1 = {2 * s, 0, 0};
        f.axis2 = {0, 0, 2 * s};
        return l;
    };
    const Light inner = make({1, 1, 1}, {0, 0, 0}), outer = make({0, 0, 0}, {1, 1, 1});
    const Light rect = rect_of(inner, inner.intensity);
    const RectAreaLight& r = std::get<RectAreaLight>(rect.kind);
    const Vec3 below{0, 0, 0}, aside{3 * h, 0, 0};
    expect_same_arrivals(light_field_arrivals(inner, field_of(inner), 0, below),
                         rect_area_arrivals(rect, r, below));
    EXPECT_TRUE(light_field_arrivals(outer, field_of(outer), 0, below).empty());
    EXPECT_TRUE(light_field_arrivals(inner, field_of(inner), 0, aside).empty());
    expect_same_arrivals(light_field_arrivals(outer, field_of(outer), 0, aside),
                         rect_area_arrivals(rect, r, aside));
}

// The cell rule: θ from the normal in nθ equal steps of π/(2nθ), φ from A1 towards A2 in nφ
// equal steps of 2π/nφ.
TEST(LightField, CellOfADirection) {
    const Light l = light_field({1, 1, 1}, 1, 1, 3, 4, 1, 0, [](int, int, int it, int ip) {
        return Rgb{static_cast<double>(it), static_cast<double>(ip), 0};
    });
    const LightFieldLight& f = field_of(l);
    const Vec3 n{0, -1, 0}, e1{1, 0, 0}, e2{0, 0, 1};
    auto dir = [&](double theta_deg, double phi_deg) {
        const double t = theta_deg * std::numbers::pi / 180, p = phi_deg * std::numbers::pi / 180;
        return n * std::cos(t) + (e1 * std::cos(p) + e2 * std::sin(p)) * std::sin(t);
    };
    EXPECT_EQ(light_field_radiance(f, 0, n), (Rgb{0, 0, 0}));
    EXPECT_EQ(light_field_radiance(f, 0, dir(29, 10)), (Rgb{0, 0, 0}));
    EXPECT_EQ(light_field_radiance(f, 0, dir(31, 100)), (Rgb{1, 1, 0}));
    EXPECT_EQ(light_field_radiance(f, 0, dir(61, 190)), (Rgb{2, 2, 0}));
    EXPECT_EQ(light_field_radiance(f, 0, dir(45, 280)), (Rgb{1, 3, 0}));
}

// Stability at the table's edges: θ → 90° (grazing) stays in the last θ cell, φ just below 0
// (atan2 → −0 or 2π after rounding) in the first or last φ cell, never outside the table; a
// direction exactly in the plane of the light is θ = 90°, the last cell.
TEST(LightField, GrazingDirectionsStayInTheTable) {
    const Light l = light_field({1, 1, 1}, 1, 1, 9, 8, 1, 0, [](int, int, int it, int ip) {
        return Rgb{static_cast<double>(it), static_cast<double>(ip), 1};
    });
    const LightFieldLight& f = field_of(l);
    for (const double eps : {1e-3, 1e-9, 1e-15, 1e-300, 0.0}) {
        for (const Vec3& side : {Vec3{1, 0, 0}, Vec3{1, 0, -1e-17}, Vec3{1, 0, -eps}, Vec3{0, 0, 1},
                                 Vec3{-1, 0, 0}, Vec3{0, 0, -1}}) {
            const Vec3 omega = normalize(side + Vec3{0, -eps, 0});
            const Rgb& T = light_field_radiance(f, 0, omega);
            EXPECT_EQ(T.b, 1) << "an entry of the table";
            EXPECT_EQ(T.r, 8) << "grazing: the last θ cell";
            EXPECT_GE(T.g, 0);
            EXPECT_LE(T.g, 7);
        }
    }
    // atan2(−1e-17, 1) + 2π rounds to 2π: the first cell, by the rule.
    EXPECT_EQ(light_field_radiance(f, 0, normalize(Vec3{1, 0, -1e-17})).g, 0);
    EXPECT_EQ(light_field_radiance(f, 0, normalize(Vec3{1, 0, -1e-3})).g, 7);
    EXPECT_EQ(light_field_radiance(f, 0, normalize(Vec3{1, 0, 1e-17})).g, 0);
    // A point in the plane of the light, beside it, receives nothing (cos θ' = 0), without NaN.
    EXPECT_TRUE(light_field_arrivals(l, f, 0, {5, 2, -0.1}).empty());
    for (const auto& a : light_field_arrivals(l, f, 0, {5, 1.999999, -0.1})) {
        EXPECT_TRUE(std::isfinite(a.intensity.r) && std::isfinite(a.intensity.g));
        EXPECT_GT(a.intensity.b, 0);
    }
}

// Zero radiance beyond 40° from the normal (T = 0 for iθ ≥ 4 of 9): a point that sees the whole
// rectangle beyond 40° gets exactly 0, with no shadow ray and no NaN; the image is finite, and
// its pixels are 0 exactly where every stratum's direction is beyond 40°.
TEST(LightField, ZeroRadianceInSomeDirectionsGivesExactZeros) {
    const Light l = light_field({1, 1, 1}, 1, 1, 9, 1, 4, 2, [](int, int, int it, int) {
        return it < 4 ? Rgb{1, 1, 1} : Rgb{};
    });
    const LightFieldLight& f = field_of(l);
    // From p = (6, 0, 0) every point of the rectangle is more than 40° off the normal.
    EXPECT_TRUE(light_field_arrivals(l, f, 0, {6, 0, 0}).empty());
    EXPECT_FALSE(light_field_arrivals(l, f, 0, {0.2, 0, -0.1}).empty());
    Scene s = scene_with({l});
    s.camera = PerspectiveCamera{{0, 6, 8}, {0, 0, 0}, {0, 1, 0}, 80};
    const Image image = render_scene(s);
    const double tan40 = std::tan(40 * std::numbers::pi / 180);
    int zeros = 0, lit = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::size_t i = image.index(x, y);
            for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(image.pixels[i + c]));
            lit += image.pixels[i] > 0;
            zeros += image.pixels[i] == 0;
        }
    }
    EXPECT_GT(lit, 0);
    EXPECT_GT(zeros, 0);
    // A ground point farther than h·tan 40° + the rectangle's half diagonal from the centre
    // (horizontally) sees it only beyond 40°: 0 exactly, whatever the samples.
    const double reach = 2 * tan40 + std::hypot(0.75, 0.6);
    for (const Vec3& p : {Vec3{reach + 0.2, 0, -0.1}, Vec3{0.2, 0, -0.1 - reach - 1e-3}}) {
        EXPECT_TRUE(light_field_arrivals(l, f, 0, p).empty());
    }
}

}  // namespace
}  // namespace cc
