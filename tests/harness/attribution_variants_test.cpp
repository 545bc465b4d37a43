// Attribution's parts beyond the terms and lights (harness/attribution/variants.h): a renderer
// that shadows a light stated without shadows is told by "shadows of light …", a transmission
// error by "transmission" alone, and a failing sampled comparison by the z-scores of the variants
// (harness/attribution/statistical_attribution.h). Both renderers are the engine, in process,
// one of them given the fault.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "harness/attribution/attribution.h"
#include "harness/attribution/statistical_attribution.h"
#include "harness/compare/statistical.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";

std::vector<Image> render_each(const std::vector<const Scene*>& variants,
                               void (*change)(Scene&) = nullptr, const RenderOptions& o = {}) {
    std::vector<Image> images;
    for (const Scene* v : variants) {
        Scene s = *v;
        if (change) change(s);
        images.push_back(render(s, o));
    }
    return images;
}

TEST(AttributionVariants, AShadowedLightStatedWithoutShadowsIsItsShadows) {
    const Scene scene = load_scene(kScenes / "lambert-directional.json");  // 'sun': no shadows
    ASSERT_FALSE(scene.lights.at(0).shadows);
    const auto every_light_shadows = [](const std::vector<const Scene*>& v) {
        return render_each(v, [](Scene& s) {
            for (Light& l : s.lights) l.shadows = true;
        });
    };
    const auto reference = [](const std::vector<const Scene*>& v) { return render_each(v); };
    const Attribution a = attribute(scene, every_light_shadows, reference, 1e-6);
    EXPECT_EQ(a.summary().rfind("shadows of light 'sun' (100% of the light's difference", 0), 0u)
        << a.summary();
}

TEST(AttributionVariants, ATermOffIsNotItsShadows) {
    for (const char* name : {"lambert-directional", "hard-shadows-point"}) {
        const Scene scene = load_scene(kScenes / (std::string(name) + ".json"));
        RenderOptions faulty;
        faulty.fault.kind = FaultInjection::Kind::kScaleTerm;
        faulty.fault.term = kTermDiffuse;
        faulty.fault.factor = 1.05;
        const auto reference = [](const std::vector<const Scene*>& v) { return render_each(v); };
        const Attribution a = attribute(scene, faulty, reference, 1e-6);
        EXPECT_EQ(a.summary().rfind("diffuse of light '" + scene.lights.at(0).name + "'", 0), 0u)
            << name << ": " << a.summary();
        ASSERT_EQ(a.shadows.size(), 1u) << name;
        EXPECT_LT(a.shadows[0].share, kShadowsCarry) << name;
    }
}

TEST(AttributionVariants, TransmissionBelongsToNoLight) {
    const Scene scene = load_scene(kScenes / "thin-sheet.json");
    const auto more_transmit = [](const std::vector<const Scene*>& v) {
        return render_each(v, [](Scene& s) {
            for (Material& m : s.materials) {
                if (m.transmission) m.transmission->transmit *= 1.1;
            }
        });
    };
    const auto reference = [](const std::vector<const Scene*>& v) { return render_each(v); };
    const Attribution a = attribute(scene, more_transmit, reference, 1e-6);
    EXPECT_EQ(a.summary().rfind("transmission (", 0), 0u) << a.summary();
    EXPECT_TRUE(belongs_to_no_light("transmission"));
}

// Two sampled lights at 32×24: a 5 % diffuse fault of one of them is named by the z-scores.
TEST(AttributionVariants, TheSampledVariantWithTheLargestZCarriesTheFailure) {
    Scene scene = load_scene(kScenes / "blender-area-light.json");
    scene.image.width = 32;
    scene.image.height = 24;
    Light fill = scene.lights.at(0);
    fill.name = "fill";
    fill.intensity = fill.intensity * 0.5;
    scene.lights.push_back(fill);
    const auto estimate = [](const RenderOptions& o) {
        return [o](const std::vector<const Scene*>& v) {
            std::vector<MeanVariance> out;
            for (const Scene* s : v) out.push_back(seeded_engine_estimate(*s, o));
            return out;
        };
    };
    RenderOptions faulty;
    faulty.fault.kind = FaultInjection::Kind::kScaleTerm;
    faulty.fault.term = kTermDiffuse;
    faulty.fault.light = "fill";
    faulty.fault.factor = 1.05;
    // Distinct seeds for the reference, so that the two estimates are independent.
    const auto reference = [](const std::vector<const Scene*>& v) {
        std::vector<MeanVariance> out;
        for (const Scene* s : v) out.push_back(seeded_engine_estimate(with_seed_offset(*s, 100)));
        return out;
    };
    const Attribution a = attribute_statistically(scene, estimate(faulty), reference);
    EXPECT_TRUE(a.statistical);
    EXPECT_EQ(a.summary().rfind("diffuse of light 'fill' (z = ", 0), 0u) << a.summary();
    ASSERT_EQ(a.by_light.size(), 2u);
    EXPECT_GT(std::abs(a.by_light[0].z), 3 * std::abs(a.by_light[1].z));
    // The lights' variants and the diffuse one: three distinct scenes, the diffuse one the scene.
    EXPECT_EQ(sampled_variants(attribution_variants(scene)).size(), 3u);
}

}  // namespace
}  // namespace cc
