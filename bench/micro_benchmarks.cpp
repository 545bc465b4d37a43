// Google Benchmark micro-benchmarks: primary rays, shadow rays, shading per model, image
// comparison, a seeded run's set-up. Run: build/bin/micro_benchmarks (not part of the tests: no
// timing is asserted).
#include <benchmark/benchmark.h>

#include <array>

#include "engine/camera.h"
#include "engine/embree_scene.h"
#include "engine/integrator.h"
#include "engine/lights/environment.h"
#include "engine/shading.h"
#include "harness/common/generated_scenes.h"
#include "harness/compare/compare.h"
#include "harness/compare/statistical.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

const Scene& bench_scene() {
    static const Scene s = make_bench_scene(100000, 4, 512, 512);
    return s;
}

// 16 coherent primary rays per packet, one 4×4 block after another.
void BM_PrimaryRaysPacket16(benchmark::State& state) {
    const Scene& s = bench_scene();
    const EmbreeScene g(s);
    const CameraModel camera(s.camera, s.image.width, s.image.height);
    std::array<Ray, 16> rays;
    std::array<std::optional<SurfaceHit>, 16> hits;
    int bx = 0, by = 0;
    for (auto _ : state) {
        for (int k = 0; k < 16; ++k) rays[k] = camera.primary(bx + k % 4 + 0.5, by + k / 4 + 0.5);
        g.intersect16(rays.data(), 16, kMinHitDistance, kMaxDistance, hits.data());
        benchmark::DoNotOptimize(hits);
        bx = (bx + 4) % s.image.width;
        if (bx == 0) by = (by + 4) % s.image.height;
    }
    state.SetItemsProcessed(state.iterations() * 16);
}
BENCHMARK(BM_PrimaryRaysPacket16);

void BM_PrimaryRaysSingle(benchmark::State& state) {
    const Scene& s = bench_scene();
    const EmbreeScene g(s);
    const CameraModel camera(s.camera, s.image.width, s.image.height);
    int i = 0;
    for (auto _ : state) {
        const Ray r =
            camera.primary(i % s.image.width + 0.5, (i / s.image.width) % s.image.height + 0.5);
        benchmark::DoNotOptimize(g.intersect(r, kMinHitDistance, kMaxDistance));
        ++i;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PrimaryRaysSingle);

void BM_ShadowRaysPacket16(benchmark::State& state) {
    const Scene& s = bench_scene();
    const EmbreeScene g(s);
    // As the engine traces them: the origins once per packet of hits, then a packet per light.
    ShadowOrigins origins;
    ShadowTargets targets;
    origins.count = 16;
    for (int k = 0; k < 16; ++k) {
        const Vec3 p{-1 + 0.125 * k, 0, 0.5};
        const Vec3 to = Vec3{4, 4, 0} - p;
        origins.present[k] = true;
        origins.point[k] = p;
        origins.t_min[k] = 1e-3;
        origins.from[k] = -1;
        targets.active[k] = true;
        targets.direction[k] = normalize(to);
        targets.t_max[k] = length(to) - 1e-3;
    }
    ShadowPacket packet;
    g.set_shadow_origins(origins, packet);
    std::array<bool, 16> blocked;
    for (auto _ : state) {
        g.occluded16(packet, targets, blocked.data());
        benchmark::DoNotOptimize(blocked);
    }
    state.SetItemsProcessed(state.iterations() * 16);
}
BENCHMARK(BM_ShadowRaysPacket16);

void BM_Shading(benchmark::State& state) {
    Material m;
    m.diffuse = Rgb{0.5, 0.5, 0.5};
    if (state.range(0) > 0) {
        m.highlight =
            Highlight{state.range(0) == 1 ? HighlightModel::kPhong : HighlightModel::kBlinnPhong,
                      {0.5, 0.5, 0.5},
                      40,
                      false};
    }
    const Vec3 N{0, 0, 1}, D = normalize(Vec3{0.1, 0.2, -1}), L = normalize(Vec3{0.3, 0.1, 1});
    for (auto _ : state) benchmark::DoNotOptimize(direct_light(m, N, D, L, {1, 1, 1}));
    state.SetLabel(state.range(0) == 0 ? "lambert"
                                       : (state.range(0) == 1 ? "phong" : "blinn-phong"));
}
BENCHMARK(BM_Shading)->Arg(0)->Arg(1)->Arg(2);

void BM_CompareImages512(benchmark::State& state) {
    Image a(512, 512), b(512, 512);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        a.pixels[i] = static_cast<float>(i % 97) / 97.f;
        b.pixels[i] = a.pixels[i] + (i % 1013 == 0 ? 1e-3f : 0.f);
    }
    CompareThresholds t;
    t.fail = 1e-4;
    for (auto _ : state) benchmark::DoNotOptimize(compare_images(a, b, t));
    state.SetItemsProcessed(state.iterations() * 512 * 512);
}
BENCHMARK(BM_CompareImages512);

// A whole frame at 1024², build + render on every core: the canonical complete-colored scene
// (three spheres, three shadowed point lights) and the 10⁶-triangle, 16-light bench scene.
void BM_RenderFrame(benchmark::State& state) {
    static const Scene canonical = [] {
        Scene s = load_scene(CROSSCHECK_SCENES_DIR "/complete-colored.json");
        s.image = {1024, 1024, 1};
        return s;
    }();
    static const Scene large = make_bench_scene(1000000, 16, 1024, 1024);
    const Scene& s = state.range(0) == 0 ? canonical : large;
    for (auto _ : state) benchmark::DoNotOptimize(render(s, {}));
    state.SetLabel(state.range(0) == 0 ? "complete-colored" : "1M triangles, 16 lights");
}
BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// What each seeded run of an environment scene repeats before its first ray (the report renders
// eight, harness/compare/statistical.h): the copy of the scene with its seeds offset, and the
// environment light's sampling tables (env-lambert-forest: a 2048×1024 map).
const Scene& environment_scene() {
    static const Scene s = load_scene(CROSSCHECK_SCENES_DIR "/env-lambert-forest.json");
    return s;
}
void BM_EnvironmentLightTables(benchmark::State& state) {
    const Environment& e = *environment_scene().environment;
    for (auto _ : state) {
        const EnvironmentLight light(e);
        benchmark::DoNotOptimize(light.pdf({0, 1, 0}));
    }
    state.SetLabel(std::to_string(e.map.width) + "x" + std::to_string(e.map.height));
}
BENCHMARK(BM_EnvironmentLightTables)->Unit(benchmark::kMillisecond);
void BM_SeedOffsetCopy(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(with_seed_offset(environment_scene(), 1));
}
BENCHMARK(BM_SeedOffsetCopy)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cc

BENCHMARK_MAIN();
