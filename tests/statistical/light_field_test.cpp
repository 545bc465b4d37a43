// The statistical comparison (harness/compare/statistical.h) of the light-field scene
// lightfield-panel against its committed Cycles reference (one area lamp per emitting position
// cell, docs/blender-mapping.md) neither flakes nor hides bias: the true scene passes for 10
// disjoint sets of kEngineSeeds engine seeds (seed 1 + kEngineSeeds·k, k = 0..9, each set as
// `crosscheck check` draws it), and a 1 % change of the table's scale (every entry × 1.01 or ×
// 0.99), or of one cell's radiance by 5 %, fails. Needs the committed reference only (label
// blender), not Blender.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "tests/statistical/committed_reference.h"

namespace cc::light_field_statistics {
namespace {

using json = nlohmann::json;

const std::filesystem::path kScene =
    std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / "lightfield-panel.json";

const CommittedStatisticalReference& fixture() {
    static const CommittedStatisticalReference f = committed_blender_reference("lightfield-panel");
    return f;
}

// The scene with `edit` applied to its JSON, the engine's 8-seed estimate from light seed `seed`
// on, z-tested against the committed reference.
ZTestResult test_scene(const std::function<void(json&)>& edit, unsigned seed) {
    const std::string label = "light field seed " + std::to_string(seed);
    return z_test_edited(
        kScene, fixture(),
        [&](json& j) {
            j["lights"][0]["seed"] = seed;
            if (edit) edit(j);
        },
        label.c_str());
}

// Every entry of the table times f.
void scale_table(json& j, double f) {
    for (json& entry : j["lights"][0]["table"]["radiance"]) {
        for (json& c : entry) c = c.get<double>() * f;
    }
}

TEST(LightFieldStatistics, TrueScenePassesFor10SeedSets) {
    for (unsigned k = 0; k < 10; ++k) {
        const unsigned seed = seed_set_start(k);
        const ZTestResult r = test_scene({}, seed);
        EXPECT_TRUE(r.pass()) << "seed " << seed << ": " << r.summary();
    }
}

TEST(LightFieldStatistics, TableScaleOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene([f](json& j) { scale_table(j, f); }, 1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

// Cell 3 (u first, v second row) is the brightest: 5 % of it is about 1 % of the light.
TEST(LightFieldStatistics, OneCellFivePercentOffFails) {
    for (double f : {1.05, 0.95}) {
        const ZTestResult r = test_scene(
            [f](json& j) {
                for (json& c : j["lights"][0]["table"]["radiance"][3]) c = c.get<double>() * f;
            },
            1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

}  // namespace
}  // namespace cc::light_field_statistics
