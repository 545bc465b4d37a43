// The environment light (engine/lights/environment.h) against closed forms: the lookup's
// orientation (docs/cycles-facts.md §5.1), the importance map's density and sampling, the exact
// constant-map case, and a piecewise-constant map integrated texel by texel.
#include "engine/lights/environment.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "engine/direct_lighting.h"
#include "engine/integrator.h"
#include "engine/lights/light.h"
#include "image/image_io.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

Environment environment_of(Image map, double rotation = 0,
                           EnvironmentSampling sampling = EnvironmentSampling::kImportance,
                           int samples = 1) {
    Environment e;
    e.map = std::move(map);
    e.rotation_degrees = rotation;
    e.sampling = sampling;
    e.samples = samples;
    return e;
}

// W×H, texel (c, r) = c + r·W + 1 in every channel: each texel names itself.
Image index_map(int w, int h) {
    Image m(w, h);
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
            const double v = c + r * w + 1;
            m.set(c, r, {v, v, v});
        }
    }
    return m;
}

Image constant_map(int w, int h, const Rgb& value) {
    Image m(w, h);
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) m.set(c, r, value);
    }
    return m;
}

// Cycles' orientation (docs/cycles-facts.md §5.1): +x the centre column, −x the seam, +z (towards a
// camera on +z) u = 0.75, −z u = 0.25, +y the top row.
TEST(EnvironmentLight, LooksUpTheTexelCyclesLooksUp) {
    const Environment e = environment_of(index_map(8, 4));
    const EnvironmentLight light(e);
    EXPECT_EQ(light.radiance({1, 0, 0}).r, 4 + 1 * 8 + 1);             // column 4 (u = ½), row 1
    EXPECT_EQ(light.radiance({0, 0, -1}).r, 2 + 1 * 8 + 1);            // u = ¼
    EXPECT_EQ(light.radiance({0, 0, 1}).r, 6 + 1 * 8 + 1);             // u = ¾
    EXPECT_EQ(light.radiance({-1, 0, 0}).r, 0 + 1 * 8 + 1);            // u = 0, the seam
    EXPECT_LE(light.radiance(normalize(Vec3{0.01, 1, 0})).r, 8);       // the top row
    EXPECT_GT(light.radiance(normalize(Vec3{0.01, -1, 0})).r, 3 * 8);  // the bottom row
}

// What lay at d is seen at R_y(γ)·d: with γ = 90°, +z's texel is seen at +x.
TEST(EnvironmentLight, RotationTurnsTheMapAboutUp) {
    const Environment plain = environment_of(index_map(8, 4));
    const Environment turned = environment_of(index_map(8, 4), 90);
    EXPECT_EQ(EnvironmentLight(turned).radiance({1, 0, 0}).r,
              EnvironmentLight(plain).radiance({0, 0, 1}).r);
    EXPECT_EQ(EnvironmentLight(turned).radiance({0, 0, -1}).r,
              EnvironmentLight(plain).radiance({1, 0, 0}).r);
}

// A map with a bright patch and black texels, as a sampling test's worst case.
Image patch_map() {
    Image m = constant_map(16, 8, {0.05, 0.06, 0.08});
    m.set(11, 2, {40, 30, 20});
    m.set(12, 2, {40, 30, 20});
    m.set(11, 3, {40, 30, 20});
    for (int c = 0; c < 16; ++c) m.set(c, 7, {0, 0, 0});  // a black bottom row
    return m;
}

TEST(EnvironmentLight, DensityIntegratesToOne) {
    const Environment e = environment_of(patch_map(), 30);
    const EnvironmentLight light(e);
    const int n_theta = 1024, n_phi = 2048;
    double sum = 0;
    for (int i = 0; i < n_theta; ++i) {
        const double theta = std::numbers::pi * (i + 0.5) / n_theta;
        for (int j = 0; j < n_phi; ++j) {
            const double phi = 2 * std::numbers::pi * (j + 0.5) / n_phi;
            const Vec3 d{std::sin(theta) * std::cos(phi), std::cos(theta),
                         std::sin(theta) * std::sin(phi)};
            sum += light.pdf(d) * std::sin(theta) * (std::numbers::pi / n_theta) *
                   (2 * std::numbers::pi / n_phi);
        }
    }
    EXPECT_NEAR(sum, 1, 2e-3);
}

TEST(EnvironmentLight, SamplesHaveTheDensityTheyReportAndAvoidBlackTexels) {
    const Environment e = environment_of(patch_map(), 30);
    const EnvironmentLight light(e);
    int mismatches = 0;
    const int n = 20000;
    double bright = 0;
    for (int i = 0; i < n; ++i) {
        const auto s = light.sample(hash_uniform(2 * i), hash_uniform(2 * i + 1));
        ASSERT_TRUE(s);
        const Rgb L = light.radiance(s->direction);
        EXPECT_GT(L.r + L.g + L.b, 0) << "a black texel was sampled";
        mismatches += std::abs(light.pdf(s->direction) - s->pdf) > 1e-9 * s->pdf;
        bright += L.r > 1;
    }
    EXPECT_LE(mismatches, n / 1000) << "samples on a texel edge only";
    // The patch's share of the map's weight, mean(RGB)·sin θ summed: drawn as often as weighed.
    double patch = 0, total = 0;
    const Image m = patch_map();
    for (int r = 0; r < 8; ++r) {
        for (int c = 0; c < 16; ++c) {
            const Rgb t = m.at(c, r);
            const double w = (t.r + t.g + t.b) / 3 * std::sin(std::numbers::pi * (r + 0.5) / 8);
            total += w;
            if (t.r > 1) patch += w;
        }
    }
    const double p = patch / total;
    EXPECT_NEAR(bright / n, p, 5 * std::sqrt(p * (1 - p) / n));
}

// Drawn together, every count of lanes: each lane's sample is sample()'s, bit for bit.
TEST(EnvironmentLight, SamplesDrawnAsLanesAreTheSamplesOneAtATime) {
    const Environment e = environment_of(patch_map(), 30);
    const EnvironmentLight light(e);
    int i = 0;
    for (int count = 1; count <= 16; ++count) {
        for (int round = 0; round < 64; ++round) {
            std::array<double, 16> xi1, xi2;
            for (int k = 0; k < count; ++k, ++i) {
                xi1[k] = hash_uniform(2 * i);
                xi2[k] = hash_uniform(2 * i + 1);
            }
            std::array<std::optional<EnvironmentLight::Sample>, 16> lanes;
            light.sample_lanes(xi1.data(), xi2.data(), count, lanes.data());
            for (int k = 0; k < count; ++k) {
                const auto one = light.sample(xi1[k], xi2[k]);
                ASSERT_EQ(lanes[k].has_value(), one.has_value());
                if (!one) continue;
                ASSERT_EQ(lanes[k]->direction, one->direction) << count << " " << k;
                ASSERT_EQ(lanes[k]->pdf, one->pdf);
                ASSERT_EQ(lanes[k]->radiance, one->radiance);
            }
        }
    }
}

TEST(EnvironmentLight, ABlackMapHasNothingToSample) {
    const Environment e = environment_of(constant_map(8, 4, {0, 0, 0}));
    const EnvironmentLight light(e);
    EXPECT_FALSE(light.sample(0.3, 0.7));
    std::optional<EnvironmentLight::Sample> lane;
    light.sample_lanes(std::array{0.3}.data(), std::array{0.7}.data(), 1, &lane);
    EXPECT_FALSE(lane);
    EXPECT_EQ(light.pdf({0, 0, 1}), 0);
}

// A sphere alone: every point sees the whole hemisphere above it unshadowed.
Scene lone_sphere() {
    Scene s;
    Material m;
    m.name = "white";
    m.diffuse = Rgb{0.8, 0.5, 0.3};
    s.materials.push_back(m);
    s.objects.push_back(Object{"ball", 0, Sphere{{0, 0, 0}, 1}});
    return s;
}

// The estimate at the sphere's point with outward normal n, seen along −n.
Rgb estimate_at(const EnvironmentLight& light, const Scene& scene, const EmbreeScene& geometry,
                const Vec3& n) {
    SurfaceHit hit;
    hit.point = n;
    hit.normal = n;
    hit.object = 0;
    RayCounts counts;
    const SampleNumbers xi{pixel_sequence(light.environment().seed, {}), 0, 0};
    return DirectLighting(kAllTerms, {})
        .environment(light, geometry, scene.materials[0], hit, n, -n, xi, counts);
}

// Cosine-weighted directions under a constant map: every sample is ρ·L exactly
// (docs/cycles-facts.md §5.2).
TEST(EnvironmentDirect, ConstantMapWithBsdfSamplingIsRhoTimesLExactly) {
    const Scene scene = lone_sphere();
    const EmbreeScene geometry(scene);
    const Rgb L{0.2, 0.5, 1.0};
    const Environment e = environment_of(constant_map(8, 4, L), 0, EnvironmentSampling::kBsdf, 16);
    const EnvironmentLight light(e);
    for (const Vec3& n : {Vec3{0, 1, 0}, normalize(Vec3{1, -2, 0.5}), Vec3{0, 0, 1}}) {
        const Rgb c = estimate_at(light, scene, geometry, n);
        // The map holds floats: L is 0.2f, not 0.2.
        EXPECT_NEAR(c.r, 0.8 * static_cast<double>(0.2f), 1e-15);
        EXPECT_NEAR(c.g, 0.5 * static_cast<double>(0.5f), 1e-15);
        EXPECT_NEAR(c.b, 0.3 * static_cast<double>(1.0f), 1e-15);
    }
}

// ρ/π·Σ_texels L_t·∫_texel max(0, n·ω) dω, each texel cut into q×q cells.
Rgb quadrature(const Image& map, double rotation, const Rgb& rho, const Vec3& n, int q) {
    const int W = map.width, H = map.height;
    const double g = rotation * std::numbers::pi / 180;
    Rgb sum;
    for (int r = 0; r < H; ++r) {
        for (int c = 0; c < W; ++c) {
            const Rgb t = map.at(c, r);
            double e = 0;
            for (int i = 0; i < q; ++i) {
                const double theta = std::numbers::pi * (r + (i + 0.5) / q) / H;
                for (int j = 0; j < q; ++j) {
                    const double phi =
                        std::numbers::pi - 2 * std::numbers::pi * (c + (j + 0.5) / q) / W;
                    // Blender's frame back to the scene's, then turned by γ.
                    const Vec3 b{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                 std::cos(theta)};
                    const Vec3 d0{b.x, b.z, -b.y};
                    const Vec3 d{d0.x * std::cos(g) + d0.z * std::sin(g), d0.y,
                                 -d0.x * std::sin(g) + d0.z * std::cos(g)};
                    e += std::max(0.0, dot(n, d)) * std::sin(theta) * (std::numbers::pi / H / q) *
                         (2 * std::numbers::pi / W / q);
                }
            }
            sum += t * e;
        }
    }
    return rho * sum * (1 / std::numbers::pi);
}

// The importance-sampled estimate over 64 seeds against the quadrature: within 5 standard errors
// of the mean, for both strategies. Each estimate takes 64 directions: with thousands, a
// stratified set's error comes from the few strata a texel edge cuts, and 8 seeds rarely see
// them (their spread can be 0 while the error is not).
TEST(EnvironmentDirect, PiecewiseConstantMapAgreesWithTheTexelByTexelIntegral) {
    const Scene scene = lone_sphere();
    const EmbreeScene geometry(scene);
    const Image map = patch_map();
    for (const auto sampling : {EnvironmentSampling::kImportance, EnvironmentSampling::kBsdf}) {
        for (const Vec3& n : {normalize(Vec3{0.3, 0.8, -0.5}), Vec3{0, 0, 1}, Vec3{0, -1, 0}}) {
            const Rgb model = quadrature(map, 30, {0.8, 0.5, 0.3}, n, 24);
            double s = 0, s2 = 0;
            const int seeds = 64;
            for (int k = 0; k < seeds; ++k) {
                Environment e = environment_of(map, 30, sampling, 64);
                e.seed = static_cast<std::uint64_t>(k);
                const double v = estimate_at(EnvironmentLight(e), scene, geometry, n).r;
                s += v;
                s2 += v * v;
            }
            const double mean = s / seeds;
            const double se = std::sqrt(std::max(0.0, s2 / seeds - mean * mean) / (seeds - 1));
            EXPECT_NEAR(mean, model.r, 5 * se + 1e-9 * model.r)
                << "normal " << n.x << " " << n.y << " " << n.z;
            EXPECT_GT(se, 0);
        }
    }
}

// A scene file with a map written beside it.
struct MapScene {
    std::filesystem::path dir;
    explicit MapScene(const Image& map) {
        dir = std::filesystem::temp_directory_path() /
              ("crosscheck-env-test-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        write_image(map, dir / "sky.exr");
    }
    ~MapScene() { std::filesystem::remove_all(dir); }
    Scene load(const std::string& sampling, bool visible) const {
        nlohmann::json j = {{"crosscheck_scene", 3},
                            {"image", {{"width", 32}, {"height", 24}}},
                            {"camera",
                             {{"type", "perspective"},
                              {"position", {0, 0, 4}},
                              {"look_at", {0, 0, 0}},
                              {"up", {0, 1, 0}},
                              {"fov_degrees", 45}}},
                            {"environment",
                             {{"file", "sky.exr"},
                              {"strength", 2},
                              {"rotation_degrees", 0},
                              {"interpolation", "closest"},
                              {"visible_to_camera", visible},
                              {"sampling", sampling},
                              {"samples", 4},
                              {"seed", 1}}},
                            {"lights", nlohmann::json::array()},
                            {"materials", {{"white", {{"diffuse", {0.8, 0.5, 0.3}}}}}},
                            {"objects",
                             {{{"name", "ball"},
                               {"type", "sphere"},
                               {"center", {0, 0, 0}},
                               {"radius", 1},
                               {"material", "white"}}}}};
        return parse_scene(j.dump(), dir / "scene.json");
    }
};

TEST(EnvironmentRender, CameraRaysThatMissSeeTheMapAndTheSphereIsRhoTimesL) {
    const Rgb L{0.2, 0.5, 1.0};
    const MapScene files(constant_map(8, 4, L));
    const Scene scene = files.load("bsdf", true);
    const Image image = render(scene);
    const Rgb corner = image.at(0, 0), centre = image.at(16, 12);
    EXPECT_FLOAT_EQ(static_cast<float>(corner.r), 2 * 0.2f);  // strength 2
    EXPECT_FLOAT_EQ(static_cast<float>(corner.b), 2 * 1.0f);
    EXPECT_NEAR(centre.r, 2 * 0.8 * 0.2, 1e-6);
    EXPECT_NEAR(centre.g, 2 * 0.5 * 0.5, 1e-6);
    EXPECT_NEAR(centre.b, 2 * 0.3 * 1.0, 1e-6);
    // Hidden from the camera: the background (black here) where rays miss.
    EXPECT_EQ(render(files.load("bsdf", false)).at(0, 0).r, 0.f);
}

// The environment is a light named "environment" for the injected fault (engine/direct_lighting.h):
// doubling its diffuse term doubles every pixel of the diffuse sphere exactly (each direction's
// term times 2, a power of two) and leaves the pixels that see the map; a fault on another name
// changes nothing.
TEST(EnvironmentRender, HonoursAFaultOnItsName) {
    const MapScene files(patch_map());
    const Scene scene = files.load("importance", true);
    const Image plain = render(scene);
    RenderOptions doubled;
    doubled.fault = {FaultInjection::Kind::kScaleTerm, kTermDiffuse,
                     std::string(Environment::kLightName), 2};
    RenderOptions other = doubled;
    other.fault.light = "key";
    const Image twice = render(scene, doubled), same = render(scene, other);
    int changed = 0;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
        EXPECT_EQ(same.pixels[i], plain.pixels[i]);
        if (twice.pixels[i] != plain.pixels[i]) {
            EXPECT_EQ(twice.pixels[i], 2 * plain.pixels[i]) << i;
            ++changed;
        }
    }
    EXPECT_GT(changed, 100);
}

TEST(EnvironmentRender, IsTheSameImageOnOneThreadAsOnAll) {
    const MapScene files(patch_map());
    const Scene scene = files.load("importance", true);
    RenderOptions one;
    one.threads = 1;
    const Image a = render(scene, one), b = render(scene);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
    for (float v : a.pixels) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace cc
