#include "harness/report/runner.h"

#include <fnmatch.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "harness/attribution/attribution.h"
#include "harness/attribution/statistical_attribution.h"
#include "harness/common/progress.h"
#include "harness/common/stage_clock.h"
#include "harness/compare/edges.h"
#include "harness/compare/image_algorithms.h"
#include "harness/compare/measured_twin.h"
#include "harness/compare/scene_check.h"
#include "harness/compare/statistical.h"
#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "harness/references/blender_renderer.h"
#include "harness/references/command_estimate.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "harness/references/reference_renderer.h"
#include "harness/references/suite.h"
#include "harness/report/data_uri.h"
#include "harness/report/outliers.h"
#include "harness/store/reference_store.h"
#include "scene/physical_profile.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

// The renderers a scene is compared with: those it declares, narrowed by --renderers.
std::vector<std::string> compared_renderers(const Scene& scene, const ReportOptions& o) {
    std::vector<std::string> out;
    for (const auto& r : scene.meta.references) {
        if (o.renderers.empty() ||
            std::find(o.renderers.begin(), o.renderers.end(), r) != o.renderers.end()) {
            out.push_back(r);
        }
    }
    return out;
}

// The renderer under test's images of one scene's attribution variants, or why it could not make
// them: run once, however many of the scene's rows fail.
struct TestedVariants {
    std::optional<std::vector<Image>> images;
    std::optional<std::string> failure;
};

// The attribution's shares as results.json keeps them (attribution_detail).
nlohmann::json shares_json(const std::vector<Share>& v, bool statistical) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : v) {
        nlohmann::json j = {{"part", s.part}, {"share", s.share}, {"max_error", s.max_error}};
        if (!statistical) {
            j["factor"] = s.factor;
            j["factor_explains"] = s.factor_explains;
        } else {
            j["z"] = s.z;
            j["failing_pixels"] = s.failing_pixels;
        }
        out.push_back(j);
    }
    return out;
}

nlohmann::json attribution_json(const Attribution& a) {
    nlohmann::json j = {{"by_term", shares_json(a.by_term, a.statistical)},
                        {"by_light", shares_json(a.by_light, a.statistical)}};
    if (!a.shadows.empty()) j["shadows"] = shares_json(a.shadows, false);
    if (a.statistical) j["statistical"] = true;
    return j;
}

// A shadow toggle is rendered when every renderer the scene is compared with reproduces it
// exactly, so that one set of the renderer under test's variant images serves all its rows.
Reproducible reproducible_by(const Scene& scene, const ReportOptions& o) {
    const std::vector<std::string> renderers = compared_renderers(scene, o);
    return [renderers](const Scene& variant) {
        for (const auto& r : renderers) {
            try {
                reference_renderer_kind(r).require_exact(variant);
            } catch (const std::exception&) {
                return false;
            }
        }
        return true;
    };
}

std::unique_ptr<ReferenceRenderer> row_renderer(const ReportEntry& e, const ReportOptions& o) {
    ReferenceRendererSettings settings;
    settings.povray = o.povray.executable;
    settings.timeout = o.povray.timeout;
    return reference_renderer_kind(e.renderer).make(settings);
}

// Attribution with the row's own reference renderer: every variant scene in one call.
void attribute_entry(ReportEntry& e, const Scene& scene, const ReportOptions& o, double noise,
                     TestedVariants& tested) {
    const StageClock clock("attribution");
    const auto renderer = row_renderer(e, o);
    const auto render_all = [&](const std::vector<const Scene*>& variants) {
        std::vector<Image> images;
        for (auto& outcome : renderer->render(variants, {}, {})) {
            if (!outcome.reference) throw std::runtime_error(outcome.failure);
            images.push_back(std::move(outcome.reference->reference.image));
        }
        return images;
    };
    const bool reused = tested.images.has_value();
    const auto render_tested = [&](const std::vector<const Scene*>& variants) {
        if (tested.failure) throw std::runtime_error(*tested.failure);
        if (!tested.images) {
            try {
                tested.images = render_scenes_with_command(*o.under_test, variants);
            } catch (const std::exception& ex) {
                tested.failure = ex.what();
                throw;
            }
        }
        return *tested.images;
    };
    const Reproducible reproducible = reproducible_by(scene, o);
    try {
        const Attribution a = o.under_test
                                  ? attribute(scene, render_tested, render_all, noise, reproducible)
                                  : attribute(scene, o.engine, render_all, noise, reproducible);
        e.attribution = a.summary();
        e.attribution_detail = attribution_json(a);
        if (o.under_test) {
            const std::size_t runs = attribution_runs(scene, reproducible);
            e.attribution += "; from " + std::to_string(runs) +
                             " extra runs of the renderer under test (variant scenes)";
            e.attribution_detail["under_test_runs"] = runs;
            e.attribution_detail["under_test_runs_reused"] = reused;
        }
    } catch (const std::exception& ex) {
        e.attribution = std::string("attribution failed: ") + ex.what();
    }
}

// Attribution of a failing statistical row (harness/attribution/statistical_attribution.h): each
// distinct single-light and single-term variant z-tested, the renderer's estimate against the
// reference renderer's. A variant that is the scene itself takes the committed reference and its
// variance (and the row's own estimate); the others are rendered by the row's renderer in one
// call, with its seeded runs.
void attribute_statistical_entry(ReportEntry& e, const Scene& scene, const ReportOptions& o,
                                 const MeanVariance& row_reference,
                                 const MeanVariance& row_estimate, int reference_runs) {
    const StageClock clock("attribution");
    const auto renderer = row_renderer(e, o);
    int rendered = 0;
    std::vector<MeanVariance> references;  // the reference's, of the same list, asked for first
    const auto reference = [&](const std::vector<const Scene*>& variants) {
        std::vector<MeanVariance> out(variants.size());
        std::vector<const Scene*> others;
        for (std::size_t i = 0; i < variants.size(); ++i) {
            if (same_scene(*variants[i], scene)) {
                out[i] = row_reference;
            } else {
                others.push_back(variants[i]);
            }
        }
        if (others.empty()) return out;
        auto outcomes = renderer->render(others, {}, {});
        std::size_t k = 0;
        for (std::size_t i = 0; i < variants.size(); ++i) {
            if (same_scene(*variants[i], scene)) continue;
            auto& outcome = outcomes[k++];
            if (!outcome.reference) throw std::runtime_error(outcome.failure);
            Image& mean = outcome.reference->reference.image;
            Image variance = outcome.reference->variance
                                 ? *outcome.reference->variance
                                 : Image(mean.width, mean.height);  // deterministic: none
            out[i] = {std::move(mean), std::move(variance)};
            ++rendered;
        }
        references = out;
        return out;
    };
    const auto under_test = [&](const std::vector<const Scene*>& variants) {
        std::vector<MeanVariance> out(variants.size());
        std::vector<const Scene*> others;
        std::vector<SampledReference> others_refs;
        for (std::size_t i = 0; i < variants.size(); ++i) {
            if (same_scene(*variants[i], scene)) {
                out[i] = row_estimate;
            } else if (!o.under_test) {
                out[i] = seeded_engine_estimate(*variants[i], o.engine);
            } else {
                others.push_back(variants[i]);
                others_refs.push_back({references.at(i).variance, reference_runs});
            }
        }
        if (others.empty()) return out;
        const auto estimates = estimate_scenes_with_command(*o.under_test, others, others_refs);
        std::size_t k = 0;
        for (std::size_t i = 0; i < variants.size(); ++i) {
            if (!same_scene(*variants[i], scene)) out[i] = estimates[k++].estimate;
        }
        return out;
    };
    try {
        const Attribution a = attribute_statistically(scene, under_test, reference);
        const std::size_t variants = sampled_variants(attribution_variants(scene)).size();
        e.attribution = a.summary() + "; from " + std::to_string(variants) +
                        (variants == 1 ? " variant scene" : " variant scenes") + ", " +
                        (rendered == 0 ? std::string("each the scene itself (its reference serves)")
                                       : std::to_string(rendered) + " rendered by " + e.renderer);
        e.attribution_detail = attribution_json(a);
        e.attribution_detail["statistical_variants"] = variants;
    } catch (const std::exception& ex) {
        e.attribution = std::string("attribution failed: ") + ex.what();
    }
}

// A sampled reference is judged by the statistical test (harness/compare/statistical.h), as
// `crosscheck check` does: the engine's seeded estimate against the reference and its variance.
void statistical_entry(ReportEntry& e, const Scene& scene, const Image& engine,
                       const Reference& ref, const ReportOptions& o) {
    const Image variance =
        read_variance(reference_paths(o.references, e.renderer, e.scene), ref.provenance);
    // The row's render is the first seeded run: the scene's own seeds, the same options.
    const MeanVariance m = [&] {
        const StageClock clock("seeded runs");
        return seeded_engine_estimate(scene, o.engine, &engine);
    }();
    const ZTestResult z = [&] {
        const StageClock clock("z-test");
        return z_test(m.mean, m.variance, ref.image, variance);
    }();
    e.status = z.pass() ? "pass" : "fail";
    e.message = z.summary();
    e.tolerance_reason = "statistical z-test with Sidak correction (harness/compare/statistical.h)";
    e.images.reference = png_data_uri(ref.image);
    if (o.attribution && !z.pass()) {
        attribute_statistical_entry(e, scene, o, {ref.image, variance}, m,
                                    ref.provenance.value("runs", 1));
    }
}

// The same test for a renderer under test: its seeded runs, or its one image under the stated
// assumption (harness/references/command_estimate.h); `first` is its image with seed 1.
void statistical_under_test_entry(ReportEntry& e, const Scene& scene, const Reference& ref,
                                  const ReportOptions& o, const Image& first) {
    const SampledReference sampled{
        read_variance(reference_paths(o.references, e.renderer, e.scene), ref.provenance),
        ref.provenance.value("runs", 1)};
    const CommandEstimate m = estimate_with_command(*o.under_test, scene.source, scene.image.width,
                                                    scene.image.height, sampled, first);
    const ZTestResult z = z_test(m.estimate.mean, m.estimate.variance, ref.image, sampled.variance);
    e.status = z.pass() ? "pass" : "fail";
    e.message = z.summary();
    e.tolerance_reason = m.test;
    e.statistical = {{"runs", m.runs}, {"seeded", m.seeded}, {"test", m.test}};
    e.images.reference = png_data_uri(ref.image);
    if (o.attribution && !z.pass()) {
        attribute_statistical_entry(e, scene, o, {ref.image, sampled.variance}, m.estimate,
                                    sampled.runs);
    }
}

// A row judged under the scene's tolerance, a computed bound explaining what it can: metrics,
// thresholds, verdict and images.
void tolerance_entry(ReportEntry& e, const Scene& scene, const Image& engine, const Reference& ref,
                     const DifferenceBound& bound) {
    const StageClock clock("compare");
    const SceneCheck c = check_against(scene, engine, ref, bound);
    e.measured = true;
    e.metrics = c.result;
    // Of the pixels the metrics judge: those a bound explains are left out here too.
    if (c.explained.pixels > 0) {
        Explained again;
        e.outliers = find_outliers(
            engine, excuse_explained(engine, ref.image, bound(), c.thresholds.fail, again),
            c.thresholds.fail);
    } else {
        e.outliers = find_outliers(engine, ref.image, c.thresholds.fail);
    }
    e.explained_pixels = c.explained.pixels;
    e.explained_max_error = c.explained.max_error;
    e.explained_by = c.explained.by;
    e.thresholds = c.thresholds;
    e.tolerance_reason = scene.meta.tolerance->reason;
    e.reference_max = c.reference_max;
    e.encoding_step = c.encoding_step;
    e.status = verdict_name(c.result.verdict);
    e.images.reference = png_data_uri(ref.image);
    // Full scale of the heat map: the row's largest difference, so a failing map shows its
    // magnitude; never below the fail threshold, so differences under it stay dark.
    e.diff_full_scale = std::isfinite(c.result.max_error)
                            ? std::max({c.result.max_error, c.thresholds.fail, 1e-12})
                            : std::max(c.thresholds.fail, 1e-12);
    e.images.diff = display_png_data_uri(difference_map(engine, ref.image, e.diff_full_scale));
    const EdgeSplit split = split_edges(engine, ref.image, c.thresholds.fail);
    e.edge_pixels = split.edge_pixels;
    e.shading_pixels = split.shading_pixels;
    e.images.edges = display_png_data_uri(split.mask);
}

// Whether the engine renders as it does by default (threads aside: they do not change the image):
// no fault, every term and light, the scene's own supersampling.
bool default_options(const RenderOptions& o) {
    return o.fault.kind == FaultInjection::Kind::kNone && o.terms == kAllTerms &&
           o.lights.empty() && o.supersampling == 0 && !o.rows;
}

// A row's scene, renderer and what is under test: the part every row has.
ReportEntry row(const Scene& scene, const std::string& renderer, const ReportOptions& o) {
    ReportEntry e;
    e.scene = scene_name(scene.source);
    e.scene_file = scene.source.string();
    e.description = scene.meta.description;
    e.renderer = renderer;
    if (o.under_test) {
        e.under_test = "renderer under test";
        e.under_test_command = o.under_test->command;
    }
    return e;
}

// The scene's committed reference of the row's renderer, its version noted in the row; nullopt
// with the row marked missing, and the command that makes it, when there is none.
std::optional<Reference> row_reference(ReportEntry& e, const Scene& scene, const ReportOptions& o) {
    const StageClock clock("read references");
    auto ref = read_reference(reference_paths(o.references, e.renderer, scene_name(scene.source)));
    if (!ref) {
        e.status = "missing";
        e.message = "no " + e.renderer + " reference; run: crosscheck refs --renderer " +
                    e.renderer + " " + e.scene_file;
        return std::nullopt;
    }
    e.renderer_version = ref->provenance.value("renderer_version", "");
    return ref;
}

ReportEntry compare_entry(const Scene& scene, const Image& engine, const std::string& engine_png,
                          double engine_seconds, const std::string& renderer,
                          const ReportOptions& o, TestedVariants& tested) {
    ReportEntry e = row(scene, renderer, o);
    e.engine_seconds = engine_seconds;
    e.image_width = engine.width;
    e.images.engine = engine_png;
    try {
        const auto ref = row_reference(e, scene, o);
        if (!ref) return e;
        if (ref->provenance.value("statistical", false)) {
            if (o.under_test) {
                statistical_under_test_entry(e, scene, *ref, o, engine);
            } else {
                statistical_entry(e, scene, engine, *ref, o);
            }
            return e;
        }
        if (o.under_test) {
            // What it is held to, said in the row: the scene's tolerance or a looser one.
            tolerance_entry(e, held_to(scene, o.held), engine, *ref,
                            known_bound(scene, renderer, o.engine));
            if (o.held.loosened()) {
                e.tolerance_held = {{"scale", o.held.scale}, {"reason", o.held.reason}};
            }
        } else {
            tolerance_entry(e, scene, engine, *ref, known_bound(scene, renderer, o.engine));
        }
        if (o.attribution && e.status != "pass") {
            attribute_entry(e, scene, o, e.thresholds.warn, tested);
        }
    } catch (const std::exception& ex) {
        e.status = "error";
        e.message = ex.what();
    }
    return e;
}

// The measured twin's row for one of the scene's references (meta.measured_twin): the engine's
// image of the twin against the analytic scene's reference, transitively
// (harness/compare/measured_twin.h). The tables are made anew, in memory (35 MB each: not
// committed), the twin's scene file in a scratch folder; the bound is the one recorded with the
// references when its inputs are the scene's, else computed.
ReportEntry measured_twin_entry(const Scene& scene, const std::string& renderer,
                                const ReportOptions& o) {
    ReportEntry e = row(scene, renderer, o);
    const std::string name = scene_name(scene.source);
    const std::string lookup = measured_lookup_name(*scene.meta.measured_twin);
    e.scene = name + " measured twin";
    e.description = "the measured twin of " + name +
                    ": each glossy lobe read from a MERL table the engine tabulates from it (" +
                    lookup + " lookup), against " + name +
                    "'s reference: a transitive check, the tabulation bound explaining what it "
                    "can (|twin - reference| <= bound + tolerance)";
    try {
        const auto ref = row_reference(e, scene, o);
        if (!ref) return e;
        if (ref->provenance.value("statistical", false)) {
            e.status = "error";
            e.message =
                "the reference is statistical; a measured twin is compared with "
                "deterministic references only";
            return e;
        }
        const WorkDir dir("measured-twin");
        std::optional<StageClock> clock(std::in_place, "twin tables");
        MeasuredTwin twin =
            make_measured_twin(scene.source, measured_twin_json(scene.source, lookup), dir.path());
        clock.emplace("twin bound");
        // The bound recorded with the references is the one of the engine's default options
        // (a fault that acts on none of the scene's lights leaves them so: engine/integrator.h
        // fault_in).
        std::optional<Image> recorded;
        RenderOptions as_run = o.engine;
        as_run.fault = fault_in(twin.measured, o.engine.fault);
        if (default_options(as_run)) {
            recorded = read_twin_bound(o.references, scene.source, *scene.meta.measured_twin,
                                       twin.subdivisions);
        }
        if (recorded) twin.set_bound(std::move(*recorded));
        clock.emplace("twin render");
        const auto t0 = std::chrono::steady_clock::now();
        const Image engine = render(twin.measured, o.engine);
        clock.reset();
        e.engine_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        e.image_width = engine.width;
        e.images.engine = png_data_uri(engine);
        clock.emplace("twin bound");
        const DifferenceBound bound = measured_twin_bound(twin, o.engine);
        clock.reset();
        tolerance_entry(e, scene, engine, *ref, bound);
        e.tolerance_reason += "; the tabulation bound explains the twin's difference from " + name +
                              (recorded ? " (the bound recorded in " +
                                              twin_bound_path(o.references, name).string() + ")"
                                        : " (computed in this run)");
    } catch (const std::exception& ex) {
        e.status = "error";
        e.message = ex.what();
    }
    return e;
}

// The scene's entry of the local-and-global section (ReportOptions::local_global), from the
// row's render and the PNGs its rows hold: the engine's, and the Blender row's reference (read
// here when that row has none: it is missing or failed before its comparison).
std::optional<LocalGlobal> local_global_entry(const Scene& scene, const Image& image,
                                              const std::string& engine_png,
                                              const std::vector<ReportEntry>& entries,
                                              const ReportOptions& o) {
    if (!scene.global_illumination) return std::nullopt;
    const StageClock clock("local and global");
    std::string cycles;
    for (const ReportEntry& e : entries) {
        if (e.renderer == "blender" && e.scene == scene_name(scene.source)) {
            cycles = e.images.reference;
        }
    }
    if (cycles.empty()) cycles = cycles_reference_png(o.references, scene_name(scene.source));
    return local_global_of(scene, image, engine_png, std::move(cycles));
}

// One scene's rows: its render (or the renderer under test's), each reference's comparison, and
// its measured twins' rows. `made` receives its local-and-global entry when the report keeps them
// (ReportOptions::local_global); it stays unset otherwise.
std::vector<ReportEntry> scene_rows(const Scene& scene, const ReportOptions& o,
                                    std::optional<std::optional<LocalGlobal>>& made) {
    std::vector<ReportEntry> entries;
    const auto t0 = std::chrono::steady_clock::now();
    Image image;
    std::string failure;   // of the renderer under test: every row of the scene fails
    std::string declined;  // its reason for not rendering the scene: not supported
    TestedVariants tested;
    {
        const StageClock clock("render");
        if (o.under_test) {
            try {
                image = render_with_command(*o.under_test, scene.source, scene.image.width,
                                            scene.image.height);
            } catch (const RendererFailure& e) {
                failure = e.what();
            } catch (const RendererNotSupported& e) {
                declined = e.what();
            }
        } else {
            image = render(scene, o.engine);
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Encoded once, for every row of the scene (and its local-and-global entry).
    const std::string engine_png =
        failure.empty() && declined.empty() ? png_data_uri(image) : std::string();
    for (const auto& r : compared_renderers(scene, o)) {
        if (failure.empty() && declined.empty()) {
            entries.push_back(compare_entry(scene, image, engine_png, seconds, r, o, tested));
            continue;
        }
        ReportEntry e = row(scene, r, o);
        e.engine_seconds = seconds;
        e.status = failure.empty() ? "not-supported" : "error";
        e.message =
            failure.empty() ? "not supported by the renderer under test: " + declined : failure;
        entries.push_back(e);
    }
    if (scene.meta.measured_twin && !o.under_test) {
        for (const auto& r : compared_renderers(scene, o)) {
            entries.push_back(measured_twin_entry(scene, r, o));
        }
    }
    if (o.local_global && !o.under_test && default_options(o.engine)) {
        made = local_global_entry(scene, image, engine_png, entries, o);
    }
    return entries;
}

// A render's cost in camera rays times the work of each: its pixels and rays per pixel, times
// the paths of each camera ray and their hits, the environment's directions and the sampled
// lights' strata. Only the order the report takes its scenes in: the rows are the same.
double render_cost(const Scene& scene) {
    double rays = static_cast<double>(scene.image.width) * scene.image.height *
                  scene.image.supersampling * scene.image.supersampling;
    if (scene.global_illumination) {
        rays *= scene.global_illumination->samples * (scene.global_illumination->bounces + 1.0);
    }
    if (scene.environment) rays *= 2.0 * scene.environment->samples;
    double strata = 1;
    for (const Light& l : scene.lights) {
        if (const auto* r = std::get_if<RectAreaLight>(&l.kind)) {
            strata += static_cast<double>(r->samples) * r->samples;
        } else if (const auto* f = std::get_if<LightFieldLight>(&l.kind)) {
            strata += static_cast<double>(f->samples) * f->samples;
        }
    }
    return rays * strata;
}

// The scenes' indices, the costliest render first, ties in the suite's order.
std::vector<std::size_t> costliest_first(const std::vector<Scene>& scenes) {
    std::vector<double> cost(scenes.size());
    for (std::size_t i = 0; i < scenes.size(); ++i) cost[i] = render_cost(scenes[i]);
    std::vector<std::size_t> order(scenes.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
    return order;
}

// The number of scenes worked on at once: --jobs, else the threads TBB may use here (the cores
// this process may run on); the engine's renders inside share the same threads.
int report_jobs(const ReportOptions& o) {
    return o.jobs > 0 ? o.jobs : tbb::this_task_arena::max_concurrency();
}

}  // namespace

std::vector<ReportEntry> run_report(const ReportOptions& o) {
    std::vector<Scene> scenes;
    int index = 0;
    for (const auto& file : list_scenes(o.scenes_dir)) {
        if (::fnmatch(o.scene_glob.c_str(), scene_name(file).c_str(), 0) != 0) continue;
        std::optional<Scene> profiled;  // a profile reads the model: the scene is loaded first
        if (o.profile == SceneProfile::kPhysical) {
            profiled = load_suite_scene(file);
            if (!in_physical_profile(*profiled)) continue;
        }
        if (index++ % o.shard_count != o.shard_index - 1) continue;
        scenes.push_back(profiled ? std::move(*profiled) : load_suite_scene(file));
    }
    // OpenImageIO's algorithms load in about 0.3 s (harness/compare/image_algorithms.h): on a
    // thread of their own while the first scenes render, rather than in the first comparisons,
    // which would wait for them. A failure to load is left to the first comparison to report.
    const std::jthread preload([] {
        try {
            image_algorithms();
        } catch (const std::exception&) {
        }
    });
    // Each scene is one task; a bounded pool of `jobs` takes them in order. Each scene's rows go
    // to its own slot, so the rows come out in the scenes' order whatever finishes first, and a
    // scene's work is the same as in a serial run (the engine's image does not depend on the
    // threads: engine/integrator.cpp).
    const std::size_t n = scenes.size();
    std::vector<std::vector<ReportEntry>> rows(n);
    std::vector<std::optional<std::optional<LocalGlobal>>> made(n);
    std::vector<StageTimes> times(n);
    Progress progress(static_cast<int>(n));
    const auto one = [&](std::size_t i) {
        const std::string name = scene_name(scenes[i].source);
        progress.step(name);
        times[i].item = name;
        const RecordStages record(times[i]);
        const StageClock clock("other");  // what no inner stage names
        rows[i] = scene_rows(scenes[i], o, made[i]);
    };
    const int jobs = report_jobs(o);
    if (jobs <= 1) {
        for (std::size_t i = 0; i < n; ++i) one(i);
    } else {
        // The pool takes the costliest scenes first (longest processing time first): a long
        // render started last leaves the other workers idle at the end, and the first scenes'
        // comparisons then come after OpenImageIO has loaded rather than waiting for it.
        const std::vector<std::size_t> order = costliest_first(scenes);
        // Up to `jobs` scenes at once, each render's own parallel loop (engine/integrator.cpp)
        // running in TBB's same pool of threads: the cores stay busy through a scene's serial
        // parts (comparison, PNG encoding) and through the last scene's renders alike.
        std::atomic<std::size_t> next{0};
        std::vector<std::exception_ptr> errors(n);
        tbb::task_arena arena(jobs);
        arena.execute([&] {
            tbb::task_group workers;
            for (int w = 0; w < jobs; ++w) {
                workers.run([&] {
                    for (std::size_t k; (k = next++) < n;) {
                        const std::size_t i = order[k];
                        try {
                            one(i);
                        } catch (...) {
                            errors[i] = std::current_exception();
                        }
                    }
                });
            }
            workers.wait();
        });
        for (const auto& e : errors) {
            if (e) std::rethrow_exception(e);  // the first scene's, as a serial run throws it
        }
    }
    std::vector<ReportEntry> entries;
    for (std::size_t i = 0; i < n; ++i) {
        for (auto& e : rows[i]) entries.push_back(std::move(e));
        if (made[i]) (*o.local_global)[scene_name(scenes[i].source)] = std::move(*made[i]);
    }
    if (o.stage_times) {
        o.stage_times->insert(o.stage_times->end(), times.begin(), times.end());
    }
    return entries;
}

}  // namespace cc
