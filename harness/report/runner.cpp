#include "harness/report/runner.h"

#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "harness/attribution/attribution.h"
#include "harness/common/progress.h"
#include "harness/compare/edges.h"
#include "harness/compare/scene_check.h"
#include "harness/compare/statistical.h"
#include "harness/process/subprocess.h"
#include "harness/references/blender_renderer.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "harness/references/reference_renderer.h"
#include "harness/references/suite.h"
#include "harness/report/data_uri.h"
#include "harness/store/reference_store.h"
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

// Attribution with the row's own reference renderer: every variant scene in one call.
void attribute_entry(ReportEntry& e, const Scene& scene, const ReportOptions& o, double noise,
                     TestedVariants& tested) {
    ReferenceRendererSettings settings;
    settings.povray = o.povray.executable;
    settings.timeout = o.povray.timeout;
    const auto renderer = reference_renderer_kind(e.renderer).make(settings);
    const auto render_all = [&](const std::vector<const Scene*>& variants) {
        std::vector<Image> images;
        for (auto& outcome : renderer->render(variants, {})) {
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
    try {
        const Attribution a = o.under_test ? attribute(scene, render_tested, render_all, noise)
                                           : attribute(scene, o.engine, render_all, noise);
        e.attribution = a.summary();
        auto shares = [](const std::vector<Share>& v) {
            nlohmann::json out = nlohmann::json::array();
            for (const auto& s : v) {
                out.push_back({{"part", s.part}, {"share", s.share}, {"max_error", s.max_error}});
            }
            return out;
        };
        e.attribution_detail = {{"by_term", shares(a.by_term)}, {"by_light", shares(a.by_light)}};
        if (o.under_test) {
            const std::size_t runs = attribution_runs(scene);
            e.attribution += "; from " + std::to_string(runs) +
                             " extra runs of the renderer under test (variant scenes)";
            e.attribution_detail["under_test_runs"] = runs;
            e.attribution_detail["under_test_runs_reused"] = reused;
        }
    } catch (const std::exception& ex) {
        e.attribution = std::string("attribution failed: ") + ex.what();
    }
}

// A sampled reference is judged by the statistical test (harness/compare/statistical.h), as
// `crosscheck check` does: the engine's seeded estimate against the reference and its variance.
void statistical_entry(ReportEntry& e, const Scene& scene, const Reference& ref,
                       const ReportOptions& o) {
    const Image variance =
        read_variance(reference_paths(o.references, e.renderer, e.scene), ref.provenance);
    const MeanVariance m = seeded_engine_estimate(scene, o.engine);
    const ZTestResult z = z_test(m.mean, m.variance, ref.image, variance);
    e.status = z.pass() ? "pass" : "fail";
    e.message = z.summary();
    e.tolerance_reason = "statistical z-test with Sidak correction (harness/compare/statistical.h)";
    e.images.reference = png_data_uri(ref.image);
}

// A row's scene, renderer and what is under test: the part every row has.
ReportEntry row(const Scene& scene, const std::string& renderer, const ReportOptions& o) {
    ReportEntry e;
    e.scene = scene_name(scene.source);
    e.scene_file = scene.source.string();
    e.description = scene.meta.description;
    e.renderer = renderer;
    if (o.under_test) e.under_test = "renderer under test";
    return e;
}

ReportEntry compare_entry(const Scene& scene, const Image& engine, double engine_seconds,
                          const std::string& renderer, const ReportOptions& o,
                          TestedVariants& tested) {
    ReportEntry e = row(scene, renderer, o);
    e.engine_seconds = engine_seconds;
    e.image_width = engine.width;
    e.images.engine = png_data_uri(engine);
    try {
        const auto ref = read_reference(reference_paths(o.references, renderer, e.scene));
        if (!ref) {
            e.status = "missing";
            e.message = "no " + renderer + " reference; run: crosscheck refs --renderer " +
                        renderer + " " + e.scene_file;
            return e;
        }
        e.renderer_version = ref->provenance.value("renderer_version", "");
        if (ref->provenance.value("statistical", false)) {
            if (o.under_test) {
                // The z-test needs the renderer's own variance (seeded runs): never a pass.
                e.status = "error";
                e.message =
                    "the reference is statistical (sampled lights); only the engine, "
                    "with its seeded runs, is checked against it";
                return e;
            }
            statistical_entry(e, scene, *ref, o);
            return e;
        }
        const SceneCheck c =
            check_against(scene, engine, *ref, known_bound(scene, renderer, o.engine));
        e.metrics = c.result;
        e.explained_pixels = c.explained.pixels;
        e.explained_max_error = c.explained.max_error;
        e.thresholds = c.thresholds;
        e.tolerance_reason = scene.meta.tolerance->reason;
        e.reference_max = c.reference_max;
        e.encoding_step = c.encoding_step;
        e.status = verdict_name(c.result.verdict);
        e.images.reference = png_data_uri(ref->image);
        // Full scale of the heat map: the row's largest difference, so a failing map shows its
        // magnitude; never below the fail threshold, so differences under it stay dark.
        e.diff_full_scale = std::isfinite(c.result.max_error)
                                ? std::max({c.result.max_error, c.thresholds.fail, 1e-12})
                                : std::max(c.thresholds.fail, 1e-12);
        e.images.diff = display_png_data_uri(difference_map(engine, ref->image, e.diff_full_scale));
        const EdgeSplit split = split_edges(engine, ref->image, c.thresholds.fail);
        e.edge_pixels = split.edge_pixels;
        e.shading_pixels = split.shading_pixels;
        e.images.edges = display_png_data_uri(split.mask);
        if (o.attribution && c.result.verdict != Verdict::kPass) {
            attribute_entry(e, scene, o, c.thresholds.warn, tested);
        }
    } catch (const std::exception& ex) {
        e.status = "error";
        e.message = ex.what();
    }
    return e;
}

}  // namespace

std::vector<ReportEntry> run_report(const ReportOptions& o) {
    std::vector<Scene> scenes;
    int index = 0;
    for (const auto& file : list_scenes(o.scenes_dir)) {
        if (::fnmatch(o.scene_glob.c_str(), scene_name(file).c_str(), 0) != 0) continue;
        if (index++ % o.shard_count != o.shard_index - 1) continue;
        scenes.push_back(load_suite_scene(file));
    }
    std::vector<ReportEntry> entries;
    Progress progress(static_cast<int>(scenes.size()));
    for (const Scene& scene : scenes) {
        progress.step(scene_name(scene.source));
        const auto t0 = std::chrono::steady_clock::now();
        Image image;
        std::string failure;   // of the renderer under test: every row of the scene fails
        std::string declined;  // its reason for not rendering the scene: not supported
        TestedVariants tested;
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
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const auto& r : compared_renderers(scene, o)) {
            if (failure.empty() && declined.empty()) {
                entries.push_back(compare_entry(scene, image, seconds, r, o, tested));
                continue;
            }
            ReportEntry e = row(scene, r, o);
            e.status = failure.empty() ? "not-supported" : "error";
            e.message =
                failure.empty() ? "not supported by the renderer under test: " + declined : failure;
            entries.push_back(e);
        }
    }
    return entries;
}

}  // namespace cc
