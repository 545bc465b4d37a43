#include "harness/bench/sweep.h"

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "engine/integrator.h"
#include "engine/lights/light.h"
#include "harness/bench/cycles.h"
#include "harness/bench/measure.h"
#include "harness/bench/tessellation.h"
#include "harness/common/generated_scenes.h"
#include "harness/references/povray_renderer.h"
#include "harness/references/suite.h"

namespace cc {
namespace {

// Area lights and the environment: lights whose sample count is an accuracy knob.
bool has_area_light(const Scene& s) {
    return s.environment || std::any_of(s.lights.begin(), s.lights.end(),
                                        [](const Light& l) { return has_sample_count(l); });
}

// n×n sub-lights (grid area lights), n×n stratified samples (rect_area lights; per position
// cell of light fields), n² directions per strategy (the environment).
Scene with_area_samples(Scene s, int n) {
    for (auto& l : s.lights) set_sample_count(l, n);
    if (s.environment) s.environment->samples = n * n;
    return s;
}

// The converged reference (docs/povray-facts.md §6): POV-Ray at 8× the resolution, box-filtered
// 8×8, with 17×17 sub-lights; or Cycles the same way; or the engine's own 8×8 with 17×17 (a
// path-traced scene's own light samples: its 64 paths per sub-pixel already average them).
Image converged(const Scene& scene, BenchReference kind, const BenchOptions& o) {
    const Scene s =
        has_area_light(scene) && !scene.global_illumination ? with_area_samples(scene, 17) : scene;
    constexpr int kN = 8;
    switch (kind) {
        case BenchReference::kPovray:
            return box_filter(render_povray_image(s, s.image.width * kN, s.image.height * kN, {},
                                                  o.povray_options)
                                  .image,
                              kN);
        case BenchReference::kCycles:
            return cycles_converged(scene, o.cycles);
        case BenchReference::kEngine:
            break;
    }
    RenderOptions ro;
    ro.supersampling = kN;
    ro.threads = o.threads;
    return render(s, ro);
}

void mark_pareto(std::vector<BenchPoint>& points, std::size_t from) {
    for (std::size_t i = from; i < points.size(); ++i) {
        points[i].pareto = true;
        for (std::size_t j = from; j < points.size(); ++j) {
            const bool faster = points[j].median_seconds <= points[i].median_seconds;
            const bool better = points[j].rms_error <= points[i].rms_error;
            const bool strictly = points[j].median_seconds < points[i].median_seconds ||
                                  points[j].rms_error < points[i].rms_error;
            if (j != i && faster && better && strictly) points[i].pareto = false;
        }
    }
}

// The engine's sweep: sub-light grids of area lights, supersampling per axis, Embree's robust
// flag; and POV-Ray's anti-aliasing modes (a label and its arguments). Grids 2 and 4 give an
// environment 4 and 16 directions per strategy: powers of two, where each sub-pixel's block of
// the pixel's Sobol sequence is a net (engine/sobol.h).
constexpr int kAreaSampleGrids[] = {2, 3, 4, 5, 7, 9, 17};
constexpr int kSupersampling[] = {1, 2, 4, 8};
constexpr bool kRobust[] = {true, false};
// Path-traced scenes: their paths per camera ray are the knob, beside the rays per pixel (the
// converged reference averages each pixel's footprint, so one ray per pixel never reaches it).
constexpr int kPathCounts[] = {1, 4, 16, 24, 32, 64};

// Scenes whose Monte Carlo estimate is the engine's cost (an environment, paths): swept with
// robust on only, the flag's effect being on ray casting alone.
bool monte_carlo_scene(const Scene& s) {
    return s.environment || s.global_illumination;
}
std::vector<int> supersampling_of(const Scene&) {
    return std::vector<int>(std::begin(kSupersampling), std::end(kSupersampling));
}
std::vector<bool> robust_of(const Scene& s) {
    if (monte_carlo_scene(s)) return {true};
    return std::vector<bool>(std::begin(kRobust), std::end(kRobust));
}
Scene with_paths(Scene s, int n) {
    s.global_illumination->samples = n;
    return s;
}
const std::vector<std::pair<std::string, std::vector<std::string>>>& povray_modes() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> modes = {
        {"-A (1 ray)", {"-A", "-J"}},
        {"+AM1 +A0.0 +R2 (2x2+1)", {"+AM1", "+A0.0", "+R2", "-J"}},
        {"+AM1 +A0.0 +R3 (3x3+1)", {"+AM1", "+A0.0", "+R3", "-J"}},
        {"+AM2 +A0.0 +R3 (5x5 corners)", {"+AM2", "+A0.0", "+R3", "-J"}},
    };
    return modes;
}

}  // namespace

// The progress items sweep_scene() steps through for a scene and its plan, so that "item i of
// n" ends at n.
int sweep_steps(const Scene& scene, const BenchPlan& plan, const BenchOptions& o) {
    const std::string name = scene_name(scene.source);
    const std::size_t variants = scene.global_illumination ? std::size(kPathCounts)
                                 : has_area_light(scene)   ? std::size(kAreaSampleGrids)
                                                           : 1;
    std::size_t n = 1 + variants * supersampling_of(scene).size() * robust_of(scene).size();
    if (name == kTessellationSceneName) {
        const TessellationSweep ts;
        n += ts.segments.size() * ts.spp.size();
    }
    if (plan.povray_points) n += povray_modes().size();
    if (plan.cycles_points) n += o.cycles.samples.size();
    return static_cast<int>(n);
}

void sweep_scene(const Scene& scene, const BenchPlan& plan, const BenchOptions& o,
                 BenchResult& result, Progress& p) {
    const std::string name = scene_name(scene.source);
    result.skips.insert(result.skips.end(), plan.skips.begin(), plan.skips.end());
    const std::string ref_label = reference_label(plan.reference);
    p.step(name + ": converged reference, " + ref_label);
    const Image reference = converged(scene, plan.reference, o);
    const std::size_t first = result.points.size();
    auto add = [&](const std::string& method, const std::string& config, int runs, const Timing& t,
                   const Image& image) {
        result.points.push_back(
            measured_point(name, method, config, ref_label, runs, t, image, reference));
    };
    std::vector<Scene> variants = {scene};
    std::vector<std::string> variant_names = {""};
    if (scene.global_illumination) {
        variants.clear();
        variant_names.clear();
        for (const int n : kPathCounts) {
            variants.push_back(with_paths(scene, n));
            variant_names.push_back(", " + std::to_string(n) + " paths");
        }
    } else if (has_area_light(scene)) {
        variants.clear();
        variant_names.clear();
        for (const int n : kAreaSampleGrids) {
            variants.push_back(with_area_samples(scene, n));
            variant_names.push_back(", area " + std::to_string(n) + "x" + std::to_string(n));
        }
    }
    for (std::size_t v = 0; v < variants.size(); ++v) {
        for (const int spp : supersampling_of(scene)) {
            for (const bool robust : robust_of(scene)) {
                p.step(name + ": engine spp " + std::to_string(spp));
                RenderOptions ro;
                ro.supersampling = spp;
                ro.threads = o.threads;
                ro.embree.robust = robust;
                Image image;
                const Timing t = time_runs(o.runs, [&] { image = render(variants[v], ro); });
                add("engine",
                    "spp " + std::to_string(spp) + "x" + std::to_string(spp) + ", robust " +
                        (robust ? "on" : "off") + variant_names[v],
                    o.runs, t, image);
            }
        }
    }
    if (name == kTessellationSceneName) {
        TessellationSweep ts;
        ts.runs = o.runs;
        ts.threads = o.threads;
        const auto points =
            tessellation_points(scene.image.width, scene.image.height, reference, ref_label, ts, p);
        result.points.insert(result.points.end(), points.begin(), points.end());
    }
    if (plan.povray_points) {
        PovrayOptions po = o.povray_options;
        po.threads = o.threads;
        const double k = render_povray_image(scene, 8, 8, {}, po).k;  // scale for the image
        for (const auto& [label, args] : povray_modes()) {
            p.step(name + ": povray " + label);
            std::vector<double> t;
            PovrayImage last;
            for (int r = 0; r < o.runs; ++r) {
                last = render_povray_image(scene, scene.image.width, scene.image.height, args, po,
                                           std::max(k, 1.0) * 2);
                t.push_back(last.seconds);
            }
            add("povray", label, o.runs, summarize_seconds(t), last.image);
        }
    }
    if (plan.cycles_points) {
        const auto points = cycles_points(scene, name, reference, ref_label, o.cycles, p);
        result.points.insert(result.points.end(), points.begin(), points.end());
    }
    mark_pareto(result.points, first);
}

}  // namespace cc
