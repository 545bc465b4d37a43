// The statistical comparison (harness/compare/statistical.h) of the sampled area-light scene
// against its committed Cycles reference neither flakes nor hides bias: the true scene passes with
// several independent sets of engine seeds, and a 1 % change of the light's power or size fails.
// Needs the committed reference only (label blender), not Blender.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/integrator.h"
#include "engine/lights/light.h"
#include "harness/compare/statistical.h"
#include "harness/references/blender_renderer.h"
#include "harness/store/reference_store.h"
#include "scene/scene_loader.h"
#include "tests/statistical/committed_reference.h"

namespace cc::area_light_statistics {
namespace {

const std::filesystem::path kSource = CROSSCHECK_SOURCE_DIR;

struct Fixture : CommittedStatisticalReference {
    Scene scene;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture x;
        static_cast<CommittedStatisticalReference&>(x) =
            committed_blender_reference("blender-area-light");
        x.scene = load_scene(kSource / "scenes" / "blender-area-light.json");
        return x;
    }();
    return f;
}

// The engine's mean over kEngineSeeds seeds, the scene's own offset by `offset` + 0, 1, …, as
// `crosscheck check` computes it (offset 0).
ZTestResult test_scene(const Scene& scene, unsigned offset) {
    std::vector<Image> renders;
    for (unsigned run = 0; run < kEngineSeeds; ++run) {
        Scene s = scene;
        for (Light& l : s.lights) offset_seed(l, offset + run);
        renders.push_back(render(s));
    }
    const MeanVariance m = mean_and_variance(renders);
    return z_test(m.mean, m.variance, fixture().reference.image, fixture().variance);
}

RectAreaLight& rect(Scene& s) {
    return std::get<RectAreaLight>(s.lights.at(0).kind);
}

TEST(AreaLightStatistics, TrueScenePassesForIndependentSeedSets) {
    for (unsigned offset : {0u, 100u, 1000u}) {
        const ZTestResult r = test_scene(fixture().scene, offset);
        EXPECT_TRUE(r.pass()) << r.summary();
    }
}

TEST(AreaLightStatistics, PowerOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        Scene s = fixture().scene;
        s.lights[0].intensity = s.lights[0].intensity * f;
        const ZTestResult r = test_scene(s, 0);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

TEST(AreaLightStatistics, SizeOnePercentOffFails) {
    for (double f : {1.01, 0.99}) {
        Scene s = fixture().scene;
        rect(s).axis1 = rect(s).axis1 * f;
        rect(s).axis2 = rect(s).axis2 * f;
        const ZTestResult r = test_scene(s, 0);
        EXPECT_FALSE(r.pass()) << f << ": " << r.summary();
    }
}

TEST(ZTest, IdenticalImagesPassAndAShiftedPixelFails) {
    Image a(8, 8), v(8, 8);
    for (float& x : a.pixels) x = 0.5f;
    for (float& x : v.pixels) x = 1e-6f;
    EXPECT_TRUE(z_test(a, v, a, v).pass());
    Image b = a;
    b.pixels[0] = 0.6f;  // z ≈ 0.1/√2e-6 ≈ 70
    const ZTestResult r = z_test(a, v, b, v);
    EXPECT_EQ(r.failing_pixels, 1);
    EXPECT_TRUE(r.pixels_pass == false || r.global_pass == false);
}

}  // namespace
}  // namespace cc::area_light_statistics
