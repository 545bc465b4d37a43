#include "harness/bench/sweep.h"

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "engine/integrator.h"
#include "engine/lights/light.h"
#include "harness/bench/cheapest.h"
#include "harness/bench/cycles.h"
#include "harness/bench/measure.h"
#include "harness/bench/tessellation.h"
#include "harness/bench/tolerance.h"
#include "harness/common/generated_scenes.h"
#include "harness/compare/compare.h"
#include "harness/compare/explained.h"
#include "harness/references/povray_renderer.h"
#include "harness/references/suite.h"

namespace cc {
namespace {

// Lights whose sample count is an accuracy knob (grid area, rect area, light field).
bool has_sampled_light_knob(const Scene& s) {
    return std::any_of(s.lights.begin(), s.lights.end(),
                       [](const Light& l) { return has_sample_count(l); });
}

// Area lights and the environment: lights whose sample count is an accuracy knob.
bool has_area_light(const Scene& s) {
    return s.environment || has_sampled_light_knob(s);
}

// n×n sub-lights (grid area lights), n×n stratified samples (rect_area lights; per position
// cell of light fields), n² directions per strategy (the environment).
Scene with_area_samples(Scene s, int n) {
    for (auto& l : s.lights) set_sample_count(l, n);
    if (s.environment) s.environment->samples = n * n;
    return s;
}

// with_area_samples(s, n)'s name: the lights' n×n and the environment's n² directions.
std::string area_samples_name(const Scene& s, int n) {
    std::string name;
    if (has_sampled_light_knob(s)) name += ", area " + std::to_string(n) + "x" + std::to_string(n);
    if (s.environment) name += ", " + std::to_string(n * n) + " directions";
    return name;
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
            const bool better = points[j].chart_error() <= points[i].chart_error();
            const bool strictly = points[j].median_seconds < points[i].median_seconds ||
                                  points[j].chart_error() < points[i].chart_error();
            if (j != i && faster && better && strictly) points[i].pareto = false;
        }
    }
}

// The last point is the stated setting's. When exactly one earlier engine point of the scene has
// the same rays per pixel, robust on, and the same RMS and max error to the bit (the same image:
// renders are deterministic), that point is the stated one and the last is dropped.
void mark_stated(std::vector<BenchPoint>& points, std::size_t from, const std::string& spp_name) {
    BenchPoint& last = points.back();
    last.stated = true;
    BenchPoint* same = nullptr;
    int matches = 0;
    for (std::size_t i = from; i + 1 < points.size(); ++i) {
        BenchPoint& b = points[i];
        if (b.method != "engine" || b.config.rfind(spp_name, 0) != 0) continue;
        if (b.rms_error == last.rms_error && b.max_error == last.max_error) {
            same = &b;
            ++matches;
        }
    }
    if (matches != 1) return;
    same->stated = true;
    points.pop_back();
}

// A z-tested scene's RMS condition (harness/bench/tolerance.h): an engine point that passed the
// z-test is within when its RMS error against the committed reference is at most the stated
// point's. Returns that RMS, the chart's line (0 without a stated point: none is within).
double apply_stated_rms(std::vector<BenchPoint>& points, std::size_t from) {
    const auto stated = std::find_if(points.begin() + std::ptrdiff_t(from), points.end(),
                                     [](const BenchPoint& b) { return b.stated; });
    const double line = stated == points.end() ? 0 : stated->scene_rms;
    for (std::size_t i = from; i < points.size(); ++i) {
        BenchPoint& b = points[i];
        if (b.method.rfind("engine", 0) != 0) continue;
        b.within_tolerance = within_z_tolerance({b.within_tolerance, b.scene_rms, ""}, line);
    }
    return std::max(line, 0.0);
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
// Path-traced scenes: fewer bounces than stated, the rest as stated (a different model: the
// converged reference has the stated bounces, so these meet the tolerance only where the light
// of the last bounces is below it).
constexpr int kBounceCounts[] = {1, 2, 4, 8};
std::vector<int> fewer_bounces(const Scene& s) {
    std::vector<int> b;
    if (!s.global_illumination) return b;
    for (const int n : kBounceCounts) {
        if (n < s.global_illumination->bounces) b.push_back(n);
    }
    return b;
}
Scene with_bounces(Scene s, int n) {
    s.global_illumination->bounces = n;
    return s;
}
// The stated setting's name: the scene's own rays per pixel and, where it has them, its
// directions, paths and bounces (its lights' own sample counts as the file states them).
std::string stated_config(const Scene& s) {
    const int spp = s.image.supersampling;
    std::string c = "as stated: spp " + std::to_string(spp) + "x" + std::to_string(spp);
    if (s.environment) c += ", " + std::to_string(s.environment->samples) + " directions";
    if (s.global_illumination) {
        c += ", " + std::to_string(s.global_illumination->samples) + " paths, " +
             std::to_string(s.global_illumination->bounces) + " bounces";
    }
    if (has_sampled_light_knob(s)) c += ", lights' samples as stated";
    return c;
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
    std::size_t n = 2 + variants * supersampling_of(scene).size() * robust_of(scene).size() +
                    fewer_bounces(scene).size();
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
    // The scene's own tolerance, against the committed reference its own test compares with
    // (harness/bench/tolerance.h).
    const BenchTolerance tolerance = bench_tolerance(
        scene, o.references_dir, plan.reference == BenchReference::kCycles ? "blender" : "povray");
    const bool z_tested = tolerance.criterion == BenchCriterion::kZTest;
    const std::size_t first = result.points.size();
    // A point's error against the converged image, and against the committed reference with the
    // scene's test: per pixel for every method (an engine point's with the reference renderer's
    // known bound); the z-test for the engine's points only, from their seeded runs (`seeded`),
    // its RMS condition applied once the stated point is known (below).
    auto judge = [&](BenchPoint& b, const Image& image, const std::vector<Image>& seeded,
                     const DifferenceBound& bound) {
        ToleranceTest test;
        if (tolerance.criterion == BenchCriterion::kPerPixel) {
            test = per_pixel_test(tolerance, scene, image, bound);
        } else if (z_tested && seeded.size() >= 2) {
            test = z_test_of_runs(tolerance, seeded);
        } else if (z_tested) {
            test.rms = rms_error(image, tolerance.reference.image, nullptr);
            test.note = "not z-tested: one image, no seeded runs";
        }
        b.scene_rms = test.rms;
        b.within_tolerance = test.pass;
        if (!test.note.empty()) b.note = b.note.empty() ? test.note : b.note + "; " + test.note;
    };
    auto add = [&](const std::string& method, const std::string& config, int runs, const Timing& t,
                   const Image& image, const std::vector<Image>& seeded = {},
                   const DifferenceBound& bound = {}) {
        BenchPoint b = measured_point(name, method, config, ref_label, runs, t, image, reference);
        judge(b, image, seeded, bound);
        result.points.push_back(std::move(b));
    };
    // An engine point: timed over the runs; on a z-tested scene, those are kEngineSeeds seeded
    // runs at least (with_seed_offset 0, 1, …, as the report's estimate), and the z-test takes
    // the first kEngineSeeds. Its image is the first run's: the scene's own seeds.
    auto engine_point = [&](const Scene& s, int spp, bool robust, const std::string& config) {
        p.step(name + ": engine " + config);
        RenderOptions ro;
        ro.supersampling = spp;
        ro.threads = o.threads;
        ro.embree.robust = robust;
        const int runs = z_tested ? std::max(o.runs, kEngineSeeds) : o.runs;
        Image image;
        std::vector<Image> seeded;
        std::vector<double> seconds;
        for (int r = 0; r < runs; ++r) {
            const Scene run = z_tested ? with_seed_offset(s, unsigned(r % kEngineSeeds)) : s;
            Image im;
            seconds.push_back(time_once([&] { im = render(run, ro); }));
            if (r == 0) image = im;
            if (z_tested && r < kEngineSeeds) seeded.push_back(std::move(im));
        }
        add("engine", config, runs, summarize_seconds(seconds), image, seeded,
            known_bound(s, tolerance.renderer, ro));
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
            variant_names.push_back(area_samples_name(scene, n));
        }
    }
    for (std::size_t v = 0; v < variants.size(); ++v) {
        for (const int spp : supersampling_of(scene)) {
            for (const bool robust : robust_of(scene)) {
                engine_point(variants[v], spp, robust,
                             "spp " + std::to_string(spp) + "x" + std::to_string(spp) +
                                 ", robust " + (robust ? "on" : "off") + variant_names[v]);
            }
        }
    }
    const int stated_spp = scene.image.supersampling;
    const std::string spp_name =
        "spp " + std::to_string(stated_spp) + "x" + std::to_string(stated_spp) + ", robust on";
    for (const int b : fewer_bounces(scene)) {
        engine_point(with_bounces(scene, b), stated_spp, true,
                     spp_name + ", " + std::to_string(scene.global_illumination->samples) +
                         " paths, " + std::to_string(b) + " bounces");
    }
    // The stated setting. Renders are deterministic, so a sweep point with its spp, robust on,
    // and the same error to the bit is the same setting: it is marked instead of a second point.
    engine_point(scene, stated_spp, true, stated_config(scene));
    mark_stated(result.points, first, spp_name);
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
        const auto points =
            cycles_points(scene, name, reference, ref_label, o.cycles, p,
                          [&](BenchPoint& b, const Image& image) { judge(b, image, {}, {}); });
        result.points.insert(result.points.end(), points.begin(), points.end());
    }
    mark_pareto(result.points, first);
    double line_rms = tolerance.line_rms;
    if (z_tested) line_rms = apply_stated_rms(result.points, first);
    result.choices.push_back(
        choose_cheapest(name, result.points, criterion_name(tolerance.criterion),
                        tolerance.description, line_rms, scene.meta.setting_reason,
                        tolerance.criterion == BenchCriterion::kNone
                            ? ""
                            : "the committed " + tolerance.renderer + " reference"));
}

}  // namespace cc
