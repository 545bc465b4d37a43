// The bench's pure logic: which reference and which renderers a scene gets (refusals recorded,
// not silent), the tessellation sweep's convergence, the bare-Embree figure's rays, and the
// timing summary. No timings are asserted.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/integrator.h"
#include "harness/bench/bare_embree.h"
#include "harness/bench/measure.h"
#include "harness/bench/plan.h"
#include "harness/bench/tessellation.h"
#include "harness/common/generated_scenes.h"
#include "harness/common/progress.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

Scene canonical(const std::string& name) {
    return load_scene(std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / (name + ".json"));
}

const BenchSkip* skip_for(const BenchPlan& plan, const std::string& method) {
    for (const auto& s : plan.skips) {
        if (s.method == method) return &s;
    }
    return nullptr;
}

TEST(BenchPlan, BlenderRefusalIsRecordedWithTheExportersReason) {
    const BenchPlan plan =
        plan_bench_scene(canonical("lambert-directional"), "lambert-directional", true, true);
    EXPECT_EQ(plan.reference, BenchReference::kPovray);
    EXPECT_TRUE(plan.povray_points);
    EXPECT_FALSE(plan.cycles_points);
    const BenchSkip* s = skip_for(plan, "cycles");
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->scene, "lambert-directional");
    EXPECT_NE(s->reason.find("Blender exporter refuses"), std::string::npos) << s->reason;
    EXPECT_NE(s->reason.find("infinite plane"), std::string::npos) << s->reason;
    EXPECT_EQ(skip_for(plan, "povray"), nullptr);
}

TEST(BenchPlan, SupersampledAndOrthographicScenesAreRefusedByBlender) {
    for (const char* name : {"supersampled-edges", "orthographic-nonsquare"}) {
        const BenchPlan plan = plan_bench_scene(canonical(name), name, true, true);
        EXPECT_FALSE(plan.cycles_points) << name;
        ASSERT_NE(skip_for(plan, "cycles"), nullptr) << name;
        EXPECT_FALSE(skip_for(plan, "cycles")->reason.empty()) << name;
    }
}

TEST(BenchPlan, CyclesIsTheReferenceWherePovrayRefuses) {
    const BenchPlan plan =
        plan_bench_scene(canonical("blender-ggx-ramp"), "blender-ggx-ramp", true, true);
    EXPECT_EQ(plan.reference, BenchReference::kCycles);
    EXPECT_TRUE(plan.cycles_points);
    EXPECT_FALSE(plan.povray_points);
    ASSERT_NE(skip_for(plan, "povray"), nullptr);
    EXPECT_NE(skip_for(plan, "povray")->reason.find("glossy"), std::string::npos);
    EXPECT_EQ(reference_label(plan.reference), "Cycles 8x8");
}

TEST(BenchPlan, BothRenderersOnAndOff) {
    const Scene s = canonical("blender-lambert-point");
    const BenchPlan both = plan_bench_scene(s, "blender-lambert-point", true, true);
    EXPECT_EQ(both.reference, BenchReference::kPovray);
    EXPECT_TRUE(both.povray_points);
    EXPECT_TRUE(both.cycles_points);
    EXPECT_TRUE(both.skips.empty());
    const BenchPlan no_povray = plan_bench_scene(s, "blender-lambert-point", false, true);
    EXPECT_EQ(no_povray.reference, BenchReference::kCycles);
    ASSERT_NE(skip_for(no_povray, "povray"), nullptr);
    EXPECT_NE(skip_for(no_povray, "povray")->reason.find("--no-povray"), std::string::npos);
    const BenchPlan neither = plan_bench_scene(s, "blender-lambert-point", false, false);
    EXPECT_EQ(neither.reference, BenchReference::kEngine);
    EXPECT_FALSE(neither.povray_points);
    EXPECT_FALSE(neither.cycles_points);
    EXPECT_EQ(neither.skips.size(), 2u);
    EXPECT_NE(skip_for(neither, "cycles")->reason.find("--no-blender"), std::string::npos);
}

TEST(BenchTessellation, ErrorDecreasesWithTheLevel) {
    constexpr int kW = 48, kH = 36;
    RenderOptions ro;
    ro.supersampling = 8;
    const Image reference = render(make_tessellation_scene(0, kW, kH), ro);
    TessellationSweep sweep;
    sweep.segments = {8, 16, 32, 64, 128};
    sweep.spp = {8};
    sweep.runs = 1;
    Progress progress(static_cast<int>(sweep.segments.size()));
    const auto points = tessellation_points(kW, kH, reference, "engine 8x8", sweep, progress);
    ASSERT_EQ(points.size(), sweep.segments.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ(points[i].method, "engine-tessellation");
        EXPECT_EQ(points[i].scene, kTessellationSceneName);
        EXPECT_EQ(points[i].runs, 1);
        EXPECT_GT(points[i].rms_error, 0);
        if (i > 0) {
            EXPECT_LT(points[i].rms_error, points[i - 1].rms_error) << points[i].config;
        }
    }
    // The finest mesh has under 5 % of the coarsest one's error: the sweep converges.
    EXPECT_LT(points.back().rms_error, 0.05 * points.front().rms_error);
}

TEST(BenchTessellation, AnalyticSceneIsTheSameSurface) {
    const Scene analytic = make_tessellation_scene(0, 16, 12);
    const Scene meshed = make_tessellation_scene(32, 16, 12);
    ASSERT_EQ(analytic.objects.size(), meshed.objects.size());
    EXPECT_TRUE(std::holds_alternative<Sphere>(analytic.objects[0].shape));
    const auto& mesh = std::get<TriangleMesh>(meshed.objects[0].shape);
    EXPECT_EQ(mesh.triangles.size(), 2u * 32 * (16 - 1));
    for (const Vec3& p : mesh.positions) {
        const Vec3 d = p - Vec3{0, 1, 0};
        EXPECT_NEAR(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), 1.0, 1e-12);
    }
}

// The bare-Embree figure replays exactly the rays the engine traced: as many, band by band, as
// RenderStats counts for the whole image (here 3 bands of 16 rows and a last one of 8, at 2×2
// supersampling), and it names what it leaves out.
TEST(BenchBareEmbree, ReplaysTheRaysRenderStatsCounts) {
    Scene s = canonical("complete-colored");
    s.image = {72, 56, 2};
    RenderStats stats;
    RenderOptions o;
    o.threads = 2;
    (void)render(s, o, &stats);
    const BareEmbree bare = bare_embree(s, 2, 3);
    EXPECT_EQ(bare.primary, stats.primary_rays);
    EXPECT_EQ(bare.shadow, stats.shadow_rays);
    EXPECT_GT(bare.seconds, 0);
    EXPECT_GT(bare.engine_seconds, 0);
    EXPECT_GT(bare.share.median, 0);
    EXPECT_LE(bare.share.min, bare.share.median);
    EXPECT_LE(bare.share.median, bare.share.max);
    EXPECT_TRUE(bare.left_out.empty());
    const BareEmbree mirror = bare_embree(canonical("mirror-recursion"), 1, 1);
    ASSERT_EQ(mirror.left_out.size(), 1u);
    EXPECT_NE(mirror.left_out[0].find("mirror reflections"), std::string::npos);
}

// The by-stage share: each stage is the scene with less in it, and its bare replay traces the
// stage's own rays: without the lights, or with lights and no shadows, the camera rays alone.
TEST(BenchBareEmbree, StagesTraceOnlyTheirOwnRays) {
    Scene s = canonical("complete-colored");
    s.image = {48, 32, 1};
    const std::vector<StageScene> stages = share_stage_scenes(s);
    ASSERT_EQ(stages.size(), 2u);
    EXPECT_TRUE(stages[0].scene.lights.empty());
    ASSERT_EQ(stages[1].scene.lights.size(), s.lights.size());
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        EXPECT_TRUE(s.lights[i].shadows);
        EXPECT_FALSE(stages[1].scene.lights[i].shadows);
        EXPECT_EQ(stages[1].scene.lights[i].intensity, s.lights[i].intensity);
    }
    RenderOptions o;
    o.threads = 2;
    RenderStats whole;
    (void)render(s, o, &whole);
    ASSERT_GT(whole.shadow_rays, 0u);
    for (const StageScene& stage : stages) {
        EXPECT_EQ(stage.scene.objects.size(), s.objects.size()) << stage.what;
        RenderStats stats;
        (void)render(stage.scene, o, &stats);
        EXPECT_EQ(stats.primary_rays, whole.primary_rays) << stage.what;
        EXPECT_EQ(stats.shadow_rays, 0u) << stage.what;
        const BareEmbree bare = bare_embree(stage.scene, 2, 1);
        EXPECT_EQ(bare.primary, whole.primary_rays) << stage.what;
        EXPECT_EQ(bare.shadow, 0u) << stage.what;
    }
}

TEST(BenchMeasure, MedianMinMax) {
    const Timing t = summarize_seconds({3, 1, 2, 5, 4});
    EXPECT_EQ(t.median, 3);
    EXPECT_EQ(t.min, 1);
    EXPECT_EQ(t.max, 5);
    EXPECT_THROW(summarize_seconds({}), std::logic_error);
}

}  // namespace
}  // namespace cc
