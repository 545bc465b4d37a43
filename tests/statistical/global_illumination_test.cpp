// The statistical comparison (harness/compare/statistical.h) of the path-traced Cornell box
// cornell-box-1 (one bounce) against its committed Cycles reference: the true scene passes for 20
// disjoint sets of kEngineSeeds engine seeds (path and panel-light seed 1 + kEngineSeeds·k,
// k = 0..19), and one bounce more or less, or the white walls' albedo 1 % off, fails. Needs the
// committed reference only (label blender).
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "tests/statistical/committed_reference.h"

namespace cc::global_illumination_statistics {
namespace {

using json = nlohmann::json;

const std::filesystem::path kScene =
    std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / "cornell-box-1.json";

const CommittedStatisticalReference& fixture() {
    static const CommittedStatisticalReference f = committed_blender_reference("cornell-box-1");
    return f;
}

ZTestResult test_scene(const std::function<void(json&)>& edit, unsigned seed) {
    const std::string label = "path and light seed " + std::to_string(seed);
    return z_test_edited(
        kScene, fixture(),
        [&](json& j) {
            j["global_illumination"]["seed"] = seed;
            j["lights"][0]["seed"] = seed;
            if (edit) edit(j);
        },
        label.c_str());
}

TEST(GlobalIlluminationStatistics, TrueScenePassesFor20SeedSets) {
    for (unsigned k = 0; k < 20; ++k) {
        const unsigned seed = seed_set_start(k);
        const ZTestResult r = test_scene({}, seed);
        EXPECT_TRUE(r.pass()) << "seed " << seed << ": " << r.summary();
    }
}

TEST(GlobalIlluminationStatistics, OneBounceMoreOrLessFails) {
    for (int bounces : {0, 2}) {
        const ZTestResult r =
            test_scene([bounces](json& j) { j["global_illumination"]["bounces"] = bounces; }, 1);
        EXPECT_FALSE(r.pass()) << bounces << " bounces: " << r.summary();
    }
}

TEST(GlobalIlluminationStatistics, AlbedoOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene(
            [f](json& j) {
                const double rho = 0.73 * f;
                j["materials"]["white"]["diffuse"] = {rho, rho, rho};
            },
            1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

}  // namespace
}  // namespace cc::global_illumination_statistics
