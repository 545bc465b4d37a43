// The statistical comparison (harness/compare/statistical.h) of the light-field scene
// lightfield-directional, whose table varies with θ and φ, against its committed Cycles reference
// (an emitting mesh whose nodes look the table up by position and direction,
// docs/blender-mapping.md) neither flakes nor hides bias: the true scene passes for 10 disjoint
// sets of 8 engine seeds (seed 1 + 8k, k = 0..9, each set as `crosscheck check` draws it), and a
// 1 % change of the table's scale (every entry × 1.01 or × 0.99) fails, as does a 10 % change of
// the grazing θ row alone. Needs the committed reference only (label blender), not Blender.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "tests/statistical/committed_reference.h"

namespace cc {
namespace {

using json = nlohmann::json;

const std::filesystem::path kScene =
    std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / "lightfield-directional.json";

const CommittedStatisticalReference& fixture() {
    static const CommittedStatisticalReference f =
        committed_blender_reference("lightfield-directional");
    return f;
}

// The scene with `edit` applied to its JSON, the engine's 8-seed estimate from light seed `seed`
// on, z-tested against the committed reference.
ZTestResult test_scene(const std::function<void(json&)>& edit, unsigned seed) {
    const std::string label = "directional light field seed " + std::to_string(seed);
    return z_test_edited(
        kScene, fixture(),
        [&](json& j) {
            j["lights"][0]["seed"] = seed;
            if (edit) edit(j);
        },
        label.c_str());
}

// Every entry of the table for which keep(index) holds, times f.
void scale_table(json& j, double f, const std::function<bool(std::size_t)>& keep = {}) {
    json& radiance = j["lights"][0]["table"]["radiance"];
    for (std::size_t i = 0; i < radiance.size(); ++i) {
        if (keep && !keep(i)) continue;
        for (json& c : radiance[i]) c = c.get<double>() * f;
    }
}

TEST(LightFieldDirectionalStatistics, TrueScenePassesFor10SeedSets) {
    for (unsigned k = 0; k < 10; ++k) {
        const ZTestResult r = test_scene({}, 1 + 8 * k);
        EXPECT_TRUE(r.pass()) << "seed " << 1 + 8 * k << ": " << r.summary();
    }
}

TEST(LightFieldDirectionalStatistics, TableScaleOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        const ZTestResult r = test_scene([f](json& j) { scale_table(j, f); }, 1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

// The grazing row iθ = 3 (θ ∈ [67.5°, 90°]) of both position cells: entries
// ((iu·4 + 3)·4 + iφ), i.e. index / 4 % 4 == 3. It lights the far floor only.
TEST(LightFieldDirectionalStatistics, GrazingRowTenPercentOffFails) {
    for (double f : {1.1, 0.9}) {
        const ZTestResult r = test_scene(
            [f](json& j) { scale_table(j, f, [](std::size_t i) { return i / 4 % 4 == 3; }); }, 1);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

}  // namespace
}  // namespace cc
