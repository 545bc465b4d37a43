// The statistical comparison (harness/compare/statistical.h) of the scenes that pair global
// illumination, an environment and mirrors against their committed Cycles references:
//   gi-glossy    paths of 1 bounce with GGX and Beckmann lobes (Cycles' caustics_reflective on)
//   gi-ashikhmin paths of 1 bounce with Ashikhmin-Shirley lobes (caustics_reflective on)
//   env-gi       an environment with paths of 1 bounce
//   env-mirror   a mirror under an environment hidden from the camera
//   gi-point-sun-spot              paths of 1 bounce under a point, a directional and a spot light
//   gi-lightfield-box              paths under a light field
//   env-beckmann-ashikhmin-forest  Beckmann and Ashikhmin-Shirley lobes under an environment
// Each true scene passes for 20 disjoint sets of kEngineSeeds engine seeds (every seed of the
// scene 1 + kEngineSeeds·k, k = 0..19, each set as `crosscheck check` draws it), and a 1 % change
// fails. Needs the committed references only (label blender), not Blender.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene_loader.h"
#include "tests/statistical/committed_reference.h"

namespace cc::combination_statistics {
namespace {

using json = nlohmann::json;
using Edit = std::function<void(json&)>;

const std::filesystem::path kScenes = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";

// Every seed of the scene set to `seed`, then `edit`, z-tested against the scene's reference.
ZTestResult test_scene(const std::string& scene, const Edit& edit, unsigned seed) {
    static std::map<std::string, CommittedStatisticalReference> references;
    auto it = references.find(scene);
    if (it == references.end()) {
        it = references.emplace(scene, committed_blender_reference(scene)).first;
    }
    const std::string label = scene + ", seed " + std::to_string(seed);
    return z_test_edited(
        kScenes / (scene + ".json"), it->second,
        [&](json& j) {
            if (j.contains("global_illumination")) j["global_illumination"]["seed"] = seed;
            if (j.contains("environment")) j["environment"]["seed"] = seed;
            for (json& l : j["lights"]) {
                if (l.contains("seed")) l["seed"] = seed;
            }
            if (edit) edit(j);
        },
        label.c_str());
}

void expect_passes_for_20_seed_sets(const std::string& scene) {
    for (unsigned k = 0; k < 20; ++k) {
        const unsigned seed = seed_set_start(k);
        const ZTestResult r = test_scene(scene, {}, seed);
        EXPECT_TRUE(r.pass()) << scene << ", seed " << seed << ": " << r.summary();
    }
}

// `scale(j, f)` changes one quantity by the factor f; ×1.01 and ×0.99 must both fail.
void expect_one_percent_fails(const std::string& scene,
                              const std::function<void(json&, double)>& scale) {
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene(
            scene, [&](json& j) { scale(j, f); }, 1);
        EXPECT_FALSE(r.pass()) << scene << " x" << f << ": " << r.summary();
    }
}

// Without the bounce the light reaching the surfaces after a diffuse bounce is missing.
void expect_no_bounce_fails(const std::string& scene) {
    const ZTestResult r = test_scene(
        scene, [](json& j) { j["global_illumination"]["bounces"] = 0; }, 1);
    EXPECT_FALSE(r.pass()) << scene << ": " << r.summary();
}

json& object_named(json& j, const std::string& name) {
    for (json& o : j["objects"]) {
        if (o["name"] == name) return o;
    }
    throw std::runtime_error("no object " + name);
}

void scale_rgb(json& v, double f) {
    for (json& c : v) c = c.get<double>() * f;
}

TEST(GiGlossyStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("gi-glossy");
}

TEST(GiGlossyStatistics, GlossyWeightsOnePercentOffFail) {
    expect_one_percent_fails("gi-glossy", [](json& j, double f) {
        scale_rgb(j["materials"]["ggx"]["glossy"]["weight"], f);
        scale_rgb(j["materials"]["beckmann"]["glossy"]["weight"], f);
    });
}

TEST(GiGlossyStatistics, NoBounceFails) {
    expect_no_bounce_fails("gi-glossy");
}

TEST(GiAshikhminStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("gi-ashikhmin");
}

TEST(GiAshikhminStatistics, GlossyWeightsOnePercentOffFail) {
    expect_one_percent_fails("gi-ashikhmin", [](json& j, double f) {
        scale_rgb(j["materials"]["ashikhmin"]["glossy"]["weight"], f);
        scale_rgb(j["materials"]["ashikhmin_wall"]["glossy"]["weight"], f);
    });
}

// The wall's lobe alone fails the global test. The ball's alone (a third of the lobes' light)
// moves the global Z by ±2.8, within the reference's own noise (docs/blender-mapping.md §5), but
// its highlight fails at least 4 pixels (p < 1e-50), where the true scene's 20 seed sets fail at
// most 2.
TEST(GiAshikhminStatistics, EachGlossyWeightOnePercentOffShows) {
    expect_one_percent_fails("gi-ashikhmin", [](json& j, double f) {
        scale_rgb(j["materials"]["ashikhmin_wall"]["glossy"]["weight"], f);
    });
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene(
            "gi-ashikhmin",
            [&](json& j) { scale_rgb(j["materials"]["ashikhmin"]["glossy"]["weight"], f); }, 1);
        EXPECT_GE(r.failing_pixels, 4) << "ball x" << f << ": " << r.summary();
        EXPECT_LT(r.min_p, 1e-50) << "ball x" << f << ": " << r.summary();
    }
}

TEST(GiAshikhminStatistics, NoBounceFails) {
    expect_no_bounce_fails("gi-ashikhmin");
}

TEST(EnvGiStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("env-gi");
}

TEST(EnvGiStatistics, StrengthOnePercentOffFails) {
    expect_one_percent_fails("env-gi", [](json& j, double f) { j["environment"]["strength"] = f; });
}

TEST(EnvGiStatistics, FloorAlbedoOnePercentOffFails) {
    expect_one_percent_fails(
        "env-gi", [](json& j, double f) { scale_rgb(j["materials"]["floor"]["diffuse"], f); });
}

TEST(EnvGiStatistics, NoBounceFails) {
    expect_no_bounce_fails("env-gi");
}

TEST(EnvMirrorStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("env-mirror");
}

TEST(EnvMirrorStatistics, MirrorOnePercentOffFails) {
    expect_one_percent_fails(
        "env-mirror", [](json& j, double f) { scale_rgb(j["materials"]["chrome"]["mirror"], f); });
}

TEST(EnvMirrorStatistics, StrengthOnePercentOffFails) {
    expect_one_percent_fails("env-mirror",
                             [](json& j, double f) { j["environment"]["strength"] = f; });
}

TEST(EnvMirrorStatistics, MirrorSphereMovedByOnePercentFails) {
    expect_one_percent_fails("env-mirror", [](json& j, double f) {
        json& c = object_named(j, "chrome")["center"];
        c[0] = c[0].get<double>() * f;
    });
}

json& light_named(json& j, const std::string& name) {
    for (json& l : j["lights"]) {
        if (l["name"] == name) return l;
    }
    throw std::runtime_error("no light " + name);
}

TEST(GiPointSunSpotStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("gi-point-sun-spot");
}

TEST(GiPointSunSpotStatistics, EachLightOnePercentOffFails) {
    for (const char* light : {"bulb", "sun", "spot"}) {
        expect_one_percent_fails("gi-point-sun-spot", [&](json& j, double f) {
            scale_rgb(light_named(j, light)["intensity"], f);
        });
    }
}

// Blackman–Harris mass of Cycles' pixel filter of width 0.01 beyond a line at distance `s` px
// from the pixel centre with unit normal (nx, ny): each axis draws from the window on
// [−0.01, 0.01] (Cycles doubles a Blackman–Harris width, docs/cycles-facts.md §2.4).
double blackman_harris_mass_beyond(double s, double nx, double ny) {
    constexpr int kSteps = 1000;
    constexpr double kHalfWidth = 0.01;
    std::vector<double> t(kSteps), w(kSteps);
    double total = 0;
    for (int i = 0; i < kSteps; ++i) {
        t[i] = -1 + 2 * (i + 0.5) / kSteps;
        const double v = 2 * M_PI * (t[i] / 2 + 0.5);
        w[i] =
            0.35875 - 0.48829 * std::cos(v) + 0.14128 * std::cos(2 * v) - 0.01168 * std::cos(3 * v);
        total += w[i];
    }
    double beyond = 0;
    for (int i = 0; i < kSteps; ++i) {
        for (int j = 0; j < kSteps; ++j) {
            if ((t[i] * nx + t[j] * ny) * kHalfWidth > s) beyond += w[i] * w[j];
        }
    }
    return beyond / (total * total);
}

// gi-point-sun-spot's pixel (46, 33), the smallest p of every seed set: its centre sees the floor
// in the ball's sun shadow 0.00569 px from the shadow's boundary (along the normal (−0.681,
// −0.732) in raster x, y), and Cycles' samples that cross it see the sun. The reference exceeds
// the engine by that mass of the filter (plus at most the 2/1023 of the samples its table quirk
// moves) times the sun's Lambert term there, ρ·E·cos θ (docs/blender-mapping.md §5).
TEST(GiPointSunSpotStatistics, Pixel46_33IsCyclesFilterAcrossTheSunShadow) {
    const double mass = blackman_harris_mass_beyond(0.00569, -0.681, -0.732);
    EXPECT_NEAR(mass, 0.0193, 0.0005);
    const CommittedStatisticalReference ref = committed_blender_reference("gi-point-sun-spot");
    const MeanVariance engine =
        seeded_engine_estimate(load_scene(kScenes / "gi-point-sun-spot.json"));
    const double cos_theta = 1 / std::sqrt(0.5 * 0.5 + 1 + 0.4 * 0.4);
    const double sun[3] = {0.6, 0.6, 0.55};
    const std::size_t i = engine.mean.index(46, 33);
    for (int c = 1; c < 3; ++c) {  // G and B: R carries the red wall's noisier bounce
        const double term = 0.73 * sun[c] * cos_theta;
        const double excess = ref.reference.image.pixels[i + c] - engine.mean.pixels[i + c];
        const double sigma = std::sqrt(engine.variance.pixels[i + c] + ref.variance.pixels[i + c]);
        EXPECT_GT(excess, mass * term - 4 * sigma) << "channel " << c;
        EXPECT_LT(excess, (mass + 2.0 / 1023) * term + 4 * sigma) << "channel " << c;
        std::printf("(46, 33) channel %d: excess %.5f, predicted %.5f to %.5f, sigma %.5f\n", c,
                    excess, mass * term, (mass + 2.0 / 1023) * term, sigma);
    }
}

TEST(GiLightfieldBoxStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("gi-lightfield-box");
}

TEST(GiLightfieldBoxStatistics, PanelOnePercentOffFails) {
    expect_one_percent_fails("gi-lightfield-box", [](json& j, double f) {
        scale_rgb(light_named(j, "panel")["intensity"], f);
    });
}

TEST(EnvBeckmannAshikhminStatistics, TrueScenePassesFor20SeedSets) {
    expect_passes_for_20_seed_sets("env-beckmann-ashikhmin-forest");
}

TEST(EnvBeckmannAshikhminStatistics, StrengthOnePercentOffFails) {
    expect_one_percent_fails("env-beckmann-ashikhmin-forest",
                             [](json& j, double f) { j["environment"]["strength"] = f; });
}

// Each lobe alone: the spheres fill the image and the engine takes 256 environment samples, so
// that a 1 % change of either weight moves the global Z past the threshold.
TEST(EnvBeckmannAshikhminStatistics, EachLobeWeightOnePercentOffFails) {
    for (const char* m : {"beckmann", "ashikhmin"}) {
        expect_one_percent_fails("env-beckmann-ashikhmin-forest", [&](json& j, double f) {
            scale_rgb(j["materials"][m]["glossy"]["weight"], f);
        });
    }
}

}  // namespace
}  // namespace cc::combination_statistics
