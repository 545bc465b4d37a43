// Renders a scene with Blender 3.4 Cycles as a per-pixel reference
// (blender-3.4-cycles-conventions.md): the scene is exported as data
// (exporters/blender/blender_exporter.h) and rendered by the one fixed script
// exporters/blender/render_scene.py, one light per Blender run (Cycles samples one light per
// sample), the linear float EXRs added in double precision.
//
// Delta lights: 1 sample per pixel at the pixel centre (BLACKMAN_HARRIS width 0.01), no noise.
// The encoding step is kBlenderDeltaStep × the image's maximum: Cycles computes in float32 and
// its sample sits δ ≈ 1e-5 px off the centre; the conventions measured ≤ 2.8e-6 (point light)
// and ≤ 1.4e-4 of the pixel value on glossy peaks, so 5e-5 of the maximum is the unit in which
// the scenes' tolerances are stated (2 steps = the acceptance bound 1e-4 of the maximum).
//
// Sampled lights (rect_area): `runs` renders per light with seeds 1..runs at `samples` spp; the
// reference is their mean, and a per-pixel variance image (of the mean: the runs' sample
// variance / runs) is stored beside it for the statistical test (harness/statistical.h).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "engine/image.h"
#include "engine/scene.h"
#include "exporters/blender/blender_exporter.h"
#include "harness/reference_store.h"

namespace cc {

inline constexpr double kBlenderDeltaStep = 5e-5;

struct BlenderOptions {
    std::string executable = "blender";
    std::filesystem::path script = CROSSCHECK_BLENDER_SCRIPT;
    std::chrono::seconds timeout{600};
    int sampled_spp = 512;  // per run, for scenes with sampled lights
    int sampled_runs = 8;
};

// "3.4.1" from `blender --version`; throws RendererFailure when Blender cannot be run.
std::string blender_version(const BlenderOptions& options);

// The SHA-256 of the render script (part of the reference's inputs).
std::string blender_script_sha256(const BlenderOptions& options);

struct BlenderReference {
    Reference reference;
    std::optional<Image> variance;  // sampled scenes only: variance of the mean, per pixel
};

// Throws UnsupportedFeature (from the exporter) or RendererFailure.
BlenderReference render_blender_reference(const Scene& scene, const BlenderOptions& options);

// One Cycles image of the scene at the export options' samples, seed and pixel filter: every
// light in its own Blender run, the runs added (as for the references). For the bench's Cycles
// points: `seconds` is the wall time of those runs, Blender's start-up included;
// `frame_seconds` the frame times Blender itself reports (render and saving only). Throws
// UnsupportedFeature (from the exporter) or RendererFailure.
struct CyclesImage {
    Image image;
    double seconds = 0;
    double frame_seconds = 0;
    int blender_runs = 0;
};
CyclesImage render_cycles_image(const Scene& scene, const BlenderExportOptions& export_options,
                                const BlenderOptions& options);

// references/blender/<scene>.variance.exr beside the reference image.
std::filesystem::path variance_path(const ReferencePaths& paths);

// Writes the variance image (if any) and then the reference (atomically each; the reference's
// provenance names the variance image's hash, so a stale pair is detected on reading).
void write_blender_reference(const ReferencePaths& paths, const BlenderReference& ref);

// The variance image of a statistical reference; throws if it is missing or does not match the
// hash recorded in the provenance.
Image read_variance(const ReferencePaths& paths, const nlohmann::json& provenance);

}  // namespace cc
