// Cycles 3.4's Ashikhmin–Shirley sampler as a model (docs/cycles-facts.md §1.4), and the bound
// it puts on `gi-ashikhmin` (docs/blender-mapping.md §5).
//
// The sampler draws a half vector h about N with φ = 2π·u1 and cos θ = u2^(1/(n+1)), whose
// density over ω_i is pdf = (n+1)/(8π)·(N·h)ⁿ/|h·I|, the pdf its eval returns. Where h·I < 0 it
// negates h but keeps the dot product taken before the negation, so the direction it hands on is
// ω = −I − 2(h·I)·h: not I mirrored about h (that would lie below the surface and count nothing),
// a direction of length √(1 + 8(h·I)²) above it, which eval weighs as if h were its half vector.
// Those samples add to the estimate what the integral does not hold. Under a uniform white world
// sampled by the BSDF alone (a furnace) the estimate's expectation is then E = ∫ eval/pdf over
// (u1, u2), against the albedo A = ∫ eval dω; this file computes both by quadrature.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "engine/camera.h"
#include "engine/embree_scene.h"
#include "engine/integrator.h"
#include "engine/microfacet.h"
#include "engine/ray.h"
#include "scene/scene_loader.h"

namespace cc::cycles_ashikhmin_sampler {
namespace {

constexpr double kPi = std::numbers::pi;
const TangentFrame kFrame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

double exponent(double roughness) {
    const double alpha = roughness * roughness;
    return 2 / (alpha * alpha) - 2;
}

// The density the sampler reports for the direction whose half vector with I is H (Cycles'
// eval: its own guards on H·N and |H·I|).
double reported_pdf(double n, const Vec3& I, const Vec3& H) {
    return (n + 1) / (8 * kPi) * std::pow(std::max(H.z, 1e-6), n) /
           std::max(std::abs(dot(H, I)), 1e-6);
}

// E over (u1, u2) of eval/pdf for the view I, by the midpoint rule on a k × k grid. `cycles`
// hands on Cycles' direction where h·I < 0; otherwise I mirrored about h (below the surface
// there, so it counts 0): the estimator whose expectation is the albedo.
double furnace_expectation(double roughness, const Vec3& I, bool cycles, int k = 2000) {
    const double n = exponent(roughness);
    const double alpha = roughness * roughness;
    double sum = 0;
    for (int a = 0; a < k; ++a) {
        const double cos_t = std::pow((a + 0.5) / k, 1 / (n + 1));
        const double sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
        for (int b = 0; b < k; ++b) {
            const double phi = 2 * kPi * (b + 0.5) / k;
            const Vec3 h{sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
            const double h_i = dot(h, I);
            const Vec3 w = (h_i < 0 && cycles) ? I * -1 - h * (2 * h_i) : I * -1 + h * (2 * h_i);
            const double value = ashikhmin_shirley_eval(alpha, alpha, kFrame, I, w);
            if (value > 0) sum += value / reported_pdf(n, I, normalize(I + w));
        }
    }
    return sum / (static_cast<double>(k) * k);
}

// A = ∫ eval dω over the hemisphere, directly: the midpoint rule in (cos θ, φ).
double albedo(double roughness, const Vec3& I, int k = 2000) {
    const double alpha = roughness * roughness;
    double sum = 0;
    for (int a = 0; a < k; ++a) {
        const double cos_t = (a + 0.5) / k, sin_t = std::sqrt(1 - cos_t * cos_t);
        for (int b = 0; b < k; ++b) {
            const double phi = 2 * kPi * (b + 0.5) / k;
            sum += ashikhmin_shirley_eval(alpha, alpha, kFrame, I,
                                          {sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t});
        }
    }
    return sum * 2 * kPi / (static_cast<double>(k) * k);
}

Vec3 view(double cos_o) {
    return {std::sqrt(1 - cos_o * cos_o), 0, cos_o};
}

// Mirrored about h, the sampler is unbiased: its expectation is the direct quadrature's albedo.
TEST(CyclesAshikhminSampler, WithoutTheFlipItIsTheAlbedo) {
    for (double r : {0.35, 0.5}) {
        for (double c : {0.05, 0.2, 1.0}) {
            const double a = albedo(r, view(c));
            EXPECT_NEAR(furnace_expectation(r, view(c), false), a, 2e-3 * a)
                << "roughness " << r << ", cos_o " << c;
        }
    }
}

// Cycles' expectation E/A − 1 at grazing views, what its render shows: measured in
// docs/cycles-facts.md §1.4 (1.0957, 1.0269, 1.0060 over the pixels of cos_o in [0.06, 0.08),
// [0.10, 0.12), [0.12, 0.15), where this model gives 1.0967, 1.0274, 1.0063).
TEST(CyclesAshikhminSampler, FlippedHalfVectorsBrightenGrazingViews) {
    struct Row {
        double roughness, cos_o, excess_at_least, excess_at_most;
    };
    for (const Row& row : {Row{0.35, 0.05, 0.27, 0.29}, Row{0.35, 0.09, 0.055, 0.062},
                           Row{0.35, 0.15, 0.0018, 0.0024}, Row{0.5, 0.05, 0.58, 0.61},
                           Row{0.5, 0.19, 0.045, 0.049}}) {
        const Vec3 I = view(row.cos_o);
        const double excess =
            furnace_expectation(row.roughness, I, true) / albedo(row.roughness, I) - 1;
        std::printf("roughness %.2f, cos_o %.2f: Cycles' furnace excess %.5f\n", row.roughness,
                    row.cos_o, excess);
        EXPECT_GE(excess, row.excess_at_least);
        EXPECT_LE(excess, row.excess_at_most);
    }
}

// The scene's camera sees each Ashikhmin–Shirley surface, at every pixel centre and at the
// farthest a filtered Cycles sample lies from it (0.01 px, docs/cycles-facts.md §2.4), at a view
// where Cycles' furnace excess is below kCameraExcess of the lobe's light: Cycles is unbiased at
// the camera's vertex to within that (docs/blender-mapping.md §5). Framed with the ball of
// `gi-glossy` (centre (0.3, 0.45, −0.2), radius 0.45) this test fails: the ball's smallest
// cos_o is 0.005 (a filter sample of a pixel whose centre passes 0.0008 px outside the
// silhouette), where the excess is 94 %; (29, 31)'s centre sees it at 0.038.
constexpr double kCameraExcess = 1e-3;

// The smallest cos θo at which the camera sees an Ashikhmin–Shirley surface of `scene` in pixel
// (x, y): its centre and the farthest filtered Cycles samples, 0.01 px away; 1 where it sees none.
struct GrazingView {
    double cos_o = 1;
    std::size_t material = 0;
};

GrazingView smallest_view(const Scene& scene, const EmbreeScene& geometry,
                          const CameraModel& camera, int x, int y) {
    GrazingView v;
    for (double d : {-0.01, 0.0, 0.01}) {
        for (double e : {-0.01, 0.0, 0.01}) {
            const Ray ray = camera.primary(x + 0.5 + d, y + 0.5 + e);
            const auto hit = geometry.intersect(ray, kMinHitDistance, kMaxDistance);
            if (!hit) continue;
            const auto m = static_cast<std::size_t>(scene.objects[hit->object].material);
            const auto& g = scene.materials[m].glossy;
            if (!g || g->model != GlossyModel::kAshikhminShirley || !g->roughness) continue;
            const double c = std::abs(dot(hit->normal, ray.direction));
            if (c < v.cos_o) v = {c, m};
        }
    }
    return v;
}

Scene canonical(const char* name) {
    return load_scene(std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" /
                      (std::string(name) + ".json"));
}

double cycles_excess(double roughness, double cos_o) {
    const Vec3 I = view(cos_o);
    return furnace_expectation(roughness, I, true) / albedo(roughness, I) - 1;
}

TEST(CyclesAshikhminSampler, GiAshikhminShowsNoBiasedView) {
    const Scene scene = canonical("gi-ashikhmin");
    const EmbreeScene geometry(scene);
    const CameraModel camera(scene.camera, scene.image.width, scene.image.height);
    std::vector<double> smallest(scene.materials.size(), 1);
    for (int y = 0; y < scene.image.height; ++y) {
        for (int x = 0; x < scene.image.width; ++x) {
            const GrazingView v = smallest_view(scene, geometry, camera, x, y);
            smallest[v.material] = std::min(smallest[v.material], v.cos_o);
        }
    }
    int lobes = 0;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        const auto& g = scene.materials[m].glossy;
        if (!g || g->model != GlossyModel::kAshikhminShirley || !g->roughness) continue;
        ++lobes;
        const double excess = cycles_excess(*g->roughness, smallest[m]);
        std::printf(
            "gi-ashikhmin, material %zu (roughness %.2f): smallest cos_o %.4f, Cycles' "
            "furnace excess there %.2e\n",
            m, *g->roughness, smallest[m], excess);
        EXPECT_LE(excess, kCameraExcess) << "material " << m;
    }
    EXPECT_EQ(lobes, 2);
}

// `env-beckmann-ashikhmin-forest`'s pixels that fail most often over its 20 seed sets
// (docs/blender-mapping.md §5) are grazing views of its Ashikhmin–Shirley sphere, where
// Cycles' sampler is biased upwards: the excess of its BSDF-sampled estimate there is at least
// 3 % (63 % at (49, 7)). This records where the scene's failing pixels come from; the scene's
// per-pixel test bounds how many may fail, not by how much.
TEST(CyclesAshikhminSampler, EnvBeckmannAshikhminForestsFailingPixelsAreBiasedViews) {
    const Scene scene = canonical("env-beckmann-ashikhmin-forest");
    const EmbreeScene geometry(scene);
    const CameraModel camera(scene.camera, scene.image.width, scene.image.height);
    struct Pixel {
        int x, y;
        double excess_at_least;
    };
    for (const Pixel& p : {Pixel{49, 7, 0.6}, Pixel{46, 8, 0.07}, Pixel{44, 9, 0.03}}) {
        const GrazingView v = smallest_view(scene, geometry, camera, p.x, p.y);
        ASSERT_LT(v.cos_o, 1) << "pixel (" << p.x << ", " << p.y << ") sees no lobe";
        const double excess =
            cycles_excess(*scene.materials[v.material].glossy->roughness, v.cos_o);
        std::printf("env-beckmann-ashikhmin-forest (%d, %d): cos_o %.4f, Cycles' excess %.4f\n",
                    p.x, p.y, v.cos_o, excess);
        EXPECT_GE(excess, p.excess_at_least) << "pixel (" << p.x << ", " << p.y << ")";
    }
}

// The engine's side, as its path tracer uses the lobe (engine/path_tracer.cpp: cosine-weighted
// continuations weighted by the lobe's eval): an Ashikhmin–Shirley sphere under a uniform world
// (the background, 0 bounces) shows its albedo A(cos θo) at each pixel, to the noise of 4096
// paths. Pixels of cos θo ≥ 0.5, where the cosine draws' weights stay below ~10.
TEST(EngineAshikhminFurnace, EachPixelIsTheAlbedoOfItsView) {
    const double roughness = 0.5;
    const nlohmann::json j = {
        {"crosscheck_scene", 3},
        {"image", {{"width", 16}, {"height", 16}}},
        {"camera",
         {{"type", "perspective"},
          {"position", {0, 0, 6}},
          {"look_at", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"fov_degrees", 22}}},
        {"background", {1, 1, 1}},
        {"global_illumination", {{"bounces", 0}, {"samples", 4096}, {"seed", 1}}},
        {"lights", nlohmann::json::array()},
        {"materials",
         {{"lobe",
           {{"diffuse", {0, 0, 0}},
            {"glossy",
             {{"model", "ashikhmin_shirley"}, {"weight", {1, 1, 1}}, {"roughness", roughness}}}}}}},
        {"objects",
         {{{"name", "ball"},
           {"type", "sphere"},
           {"center", {0, 0, 0}},
           {"radius", 1},
           {"material", "lobe"}}}}};
    const Scene scene = parse_scene(j.dump(), "/nonexistent/furnace.json");
    const Image image = render(scene);
    const EmbreeScene geometry(scene);
    const CameraModel camera(scene.camera, scene.image.width, scene.image.height);
    double sum = 0;
    int pixels = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const Ray ray = camera.primary(x + 0.5, y + 0.5);
            const auto hit = geometry.intersect(ray, kMinHitDistance, kMaxDistance);
            if (!hit) continue;
            const double c = std::abs(dot(hit->normal, ray.direction));
            if (c < 0.5) continue;
            const double ratio = image.at(x, y).g / albedo(roughness, view(c), 600);
            EXPECT_NEAR(ratio, 1, 0.03) << "pixel (" << x << ", " << y << "), cos_o " << c;
            sum += ratio;
            ++pixels;
        }
    }
    ASSERT_GT(pixels, 50);
    std::printf("engine furnace: %d pixels, mean value over the albedo %.5f\n", pixels,
                sum / pixels);
    EXPECT_NEAR(sum / pixels, 1, 3e-3);
}

}  // namespace
}  // namespace cc::cycles_ashikhmin_sampler
