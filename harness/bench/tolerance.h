// The scene's own tolerance as the bench applies it to each point (docs/performance.md §8, "The
// cheapest setting within the scene's tolerance"): the comparison the scene's own test makes,
// against the committed reference that test uses, never against the bench's converged image (which
// averages each pixel's footprint, while the scenes and their references sample pixel centres).
//   per pixel (a deterministic reference, POV-Ray's or Cycles' with delta lights): `check`'s
//     comparison (harness/compare/scene_check.h), the scene's meta.tolerance with idiff's
//     semantics, a renderer's known bound (POV-Ray's shadow cache) explaining what it can. Its
//     line on the chart is the largest RMS error an image that passes can have over the pixels
//     it judges (the chart's error leaves the explained ones out, as `check` leaves them out of
//     its figures), √((1 − p)·fail² + p·hard²) with p = fail_percent / 100.
//   z-test (a statistical reference): the report's test (harness/compare/statistical.h) on the
//     point's mean over kEngineSeeds seeded runs, with the report's thresholds, and the RMS error
//     of the point's image against the reference at most the stated setting's. The z-test alone
//     would accept any unbiased setting, however noisy, only less sharply (its scale is the
//     estimate's own noise); the RMS condition holds a setting to the accuracy the scene states.
//     Both errors share the reference's noise, so it cancels from the comparison.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/compare/compare.h"
#include "harness/compare/scene_check.h"
#include "harness/compare/statistical.h"
#include "harness/store/reference_store.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

enum class BenchCriterion { kNone, kPerPixel, kZTest };

// "per pixel", "z-test", "none".
std::string criterion_name(BenchCriterion criterion);

struct BenchTolerance {
    BenchCriterion criterion = BenchCriterion::kNone;
    std::string renderer;          // whose committed reference the points are compared with
    Reference reference;           // that reference: image and provenance
    Image variance;                // kZTest: the variance of the reference's mean
    CompareThresholds thresholds;  // kPerPixel: as `check` derives them
    ZTestOptions z;                // kZTest: the report's
    double line_rms = 0;           // kPerPixel: the chart's line (kZTest: the stated point's RMS)
    std::string description;       // what it is, or why the scene has none
};

// The committed reference of `preferred` when the scene names it in meta.references, else of the
// first renderer it names that has one: statistical gives kZTest, deterministic kPerPixel. kNone,
// with the reason, for a scene without meta.tolerance, without a committed reference under
// `references`, or whose reference's size is not the scene's.
BenchTolerance bench_tolerance(const Scene& scene, const std::filesystem::path& references,
                               const std::string& preferred);

struct ToleranceTest {
    bool pass = false;
    // RMS error of the point's image against the committed reference (kPerPixel: over the pixels
    // the comparison judges, those a bound explains left out, as `check` leaves them out).
    double rms = -1;
    std::string note;  // what the test found, for the point's note
};

// kPerPixel: check_against (harness/compare/scene_check.h) with `bound`, which is asked for only
// when the image fails without it and could pass with it: `bound` must be one-sided (the reference
// darker than the image, as POV-Ray's shadow-cache bound), so a pixel whose reference is brighter
// than the image by more than the fail threshold is never explained.
ToleranceTest per_pixel_test(const BenchTolerance& tolerance, const Scene& scene,
                             const Image& image, const DifferenceBound& bound = {});

// kZTest: the z-test of the mean and variance of the mean of `runs` (the point's seeded renders,
// the first its image) against the reference. `pass` is the z-test's alone; within_z_tolerance
// adds the RMS condition.
ToleranceTest z_test_of_runs(const BenchTolerance& tolerance, const std::vector<Image>& runs);

// kZTest: the test passed and its RMS error is at most the stated setting's.
bool within_z_tolerance(const ToleranceTest& test, double stated_rms);

}  // namespace cc
