// Renders a scene with Blender 3.4 Cycles as a per-pixel reference
// (docs/cycles-facts.md): the scene is exported as data
// (exporters/blender/blender_exporter.h) and rendered by the one fixed script
// exporters/blender/render_scene.py. Each light is rendered alone (Cycles samples one light per
// sample) and the linear float EXRs are added in double precision; every render of a call —
// all lights, seeds and scenes — is one job of a single Blender process, which resets Blender
// to its factory state between jobs, so a job's image does not depend on the jobs before it.
//
// Delta lights: 1 sample per pixel at the pixel centre (BLACKMAN_HARRIS width 0.01), no noise.
// The encoding step is kBlenderDeltaStep × the image's maximum: Cycles computes in float32 and
// its sample sits δ ≈ 1e-5 px off the centre; against the engine it differs by ≤ 4.8e-6 of the
// maximum for a point light and ≤ 3.1e-5 on glossy lobes (docs/cycles-facts.md §1.2, §2.4), so
// 5e-5 of the maximum is the unit in which the scenes' tolerances are stated (2 steps = the
// acceptance bound 1e-4 of the maximum).
//
// Sampled lights (rect_area, an environment): `runs` renders per light with seeds 1..runs at
// `samples` spp; an environment's camera-seen background is one more render at 1 spp; the
// reference is their mean, and a per-pixel variance image (of the mean: the runs' sample
// variance / runs) is stored beside it for the statistical test (harness/compare/statistical.h).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "exporters/blender/blender_exporter.h"
#include "harness/store/reference_store.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

class ReferenceRenderer;
struct ReferenceRendererSettings;

inline constexpr double kBlenderDeltaStep = 5e-5;

struct BlenderOptions {
    std::string executable = "blender";
    std::filesystem::path script = CROSSCHECK_BLENDER_SCRIPT;
    std::chrono::seconds timeout{600};
    int sampled_spp = 512;  // per run, for scenes with sampled lights
    // Per run, for scenes with an environment: 8× the area light's, so that a 1 % change of the
    // environment's strength or of an albedo fails the z-test in both directions, and so that the
    // reference's own noise is a small part of the global test's variance, which then passes for
    // 20 engine seed sets (tests/statistical/environment_test.cpp, docs/blender-mapping.md §5).
    int environment_spp = 4096;
    int sampled_runs = 8;
    // For a drift check: a statistical reference renders its first seeded run only (Cycles is
    // deterministic per seed, so it must reproduce the committed first-run image).
    bool first_run_only = false;
};

// "3.4.1" from `blender --version`; throws RendererFailure when Blender cannot be run.
std::string blender_version(const BlenderOptions& options);

// The SHA-256 of the render script (part of the reference's inputs).
std::string blender_script_sha256(const BlenderOptions& options);

// The references of `scenes`, rendered in one Blender process (for the suite: scenes × lights
// × seeds). Returns, in order, each scene's reference or its failure; `on_job` is called with
// the label of each job as Blender starts it (progress). The timeout applies per scene. A scene
// Blender cannot reproduce is refused (UnsupportedFeature's text as its failure) before Blender
// runs.
std::vector<ReferenceOutcome> render_blender_references(
    const std::vector<const Scene*>& scenes, const BlenderOptions& options,
    const std::function<void(const std::string&)>& on_job = {});

// The sample count per pixel and the number of seeded runs of the scene's reference, as its
// provenance records them ("samples_per_pixel", "runs"), and for a statistical reference that
// it keeps its first run's image ("first_run_image").
nlohmann::json blender_sampling_inputs(const Scene& scene, const BlenderOptions& options);

// The number of Blender jobs (lights × seeds) the reference of `scene` takes.
int blender_reference_jobs(const Scene& scene, const BlenderOptions& options);

// One scene's reference; throws UnsupportedFeature (from the exporter) or RendererFailure.
RenderedReference render_blender_reference(const Scene& scene, const BlenderOptions& options);

// One Cycles image of the scene at the export options' samples, seed and pixel filter: every
// light a job of one Blender process, the images added (as for the references). For the
// bench's Cycles points: `seconds` is the wall time of that process, Blender's start-up
// included; `frame_seconds` the frame times Blender itself reports (render and saving only).
// Throws UnsupportedFeature (from the exporter) or RendererFailure.
struct CyclesImage {
    Image image;
    double seconds = 0;
    double frame_seconds = 0;
    int blender_runs = 0;  // Blender processes started
};
CyclesImage render_cycles_image(const Scene& scene, const BlenderExportOptions& export_options,
                                const BlenderOptions& options);

// This renderer behind the ReferenceRenderer interface (harness/references/reference_renderer.h).
std::unique_ptr<ReferenceRenderer> make_blender_reference_renderer(
    const ReferenceRendererSettings& settings);

}  // namespace cc
