// The statistical comparison (harness/compare/statistical.h) of the scenes that pair global
// illumination, an environment and mirrors against their committed Cycles references:
//   gi-glossy    paths of 1 bounce with GGX and Beckmann lobes (Cycles' caustics_reflective on)
//   env-gi       an environment with paths of 1 bounce
//   env-mirror   a mirror under an environment hidden from the camera
//   gi-point-sun-spot              paths of 1 bounce under a point, a directional and a spot light
//   gi-lightfield-box              paths under a light field
//   env-beckmann-ashikhmin-forest  Beckmann and Ashikhmin-Shirley lobes under an environment
// Each true scene passes for 20 disjoint sets of 8 engine seeds (every seed of the scene 1 + 8k,
// k = 0..19, each set as `crosscheck check` draws it), and a 1 % change fails. Needs the
// committed references only (label blender), not Blender.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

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
        const ZTestResult r = test_scene(scene, {}, 1 + 8 * k);
        EXPECT_TRUE(r.pass()) << scene << ", seed " << 1 + 8 * k << ": " << r.summary();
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
    // Without the bounce the light reaching the lobes after a diffuse bounce is missing.
    const ZTestResult r = test_scene(
        "gi-glossy", [](json& j) { j["global_illumination"]["bounces"] = 0; }, 1);
    EXPECT_FALSE(r.pass()) << r.summary();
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
    const ZTestResult r = test_scene(
        "env-gi", [](json& j) { j["global_illumination"]["bounces"] = 0; }, 1);
    EXPECT_FALSE(r.pass()) << r.summary();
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

}  // namespace
}  // namespace cc::combination_statistics
