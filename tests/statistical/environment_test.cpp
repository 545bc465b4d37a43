// The statistical comparison (harness/compare/statistical.h) of the environment-lit scene
// env-lambert-forest against its committed Cycles reference neither flakes nor hides bias: the
// true scene passes for 20 disjoint sets of kEngineSeeds engine seeds (environment seed
// 1 + kEngineSeeds·k, k = 0..19, each set as `crosscheck check` draws it), and a 1 % change of
// the environment's strength or of the sphere's albedo fails. Needs the committed reference only
// (label blender), not Blender.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "tests/statistical/committed_reference.h"

namespace cc::environment_statistics {
namespace {

using json = nlohmann::json;

const std::filesystem::path kSource = CROSSCHECK_SOURCE_DIR;
const std::filesystem::path kScene = kSource / "scenes" / "env-lambert-forest.json";

const CommittedStatisticalReference& fixture() {
    static const CommittedStatisticalReference f =
        committed_blender_reference("env-lambert-forest");
    return f;
}

// The scene with `edit` applied to its JSON, the engine's 8-seed estimate from environment seed
// `seed` on, z-tested against the committed reference.
ZTestResult test_scene(const std::function<void(json&)>& edit, unsigned seed) {
    const std::string label = "environment seed " + std::to_string(seed);
    return z_test_edited(
        kScene, fixture(),
        [&](json& j) {
            j["environment"]["seed"] = seed;
            if (edit) edit(j);
        },
        label.c_str());
}

TEST(EnvironmentStatistics, TrueScenePassesFor20SeedSets) {
    for (unsigned k = 0; k < 20; ++k) {
        const unsigned seed = seed_set_start(k);
        const ZTestResult r = test_scene({}, seed);
        EXPECT_TRUE(r.pass()) << "seed " << seed << ": " << r.summary();
    }
}

TEST(EnvironmentStatistics, StrengthOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene([f](json& j) { j["environment"]["strength"] = f; }, 1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

TEST(EnvironmentStatistics, AlbedoOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene(
            [f](json& j) {
                const double rho = 0.8 * f;
                j["materials"]["white"]["diffuse"] = {rho, rho, rho};
            },
            1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

}  // namespace
}  // namespace cc::environment_statistics
