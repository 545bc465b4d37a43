// The scene's own tolerance as the bench applies it to each point, against the converged
// reference (docs/performance.md §8). The criterion is the one the scene's comparison uses:
//   per pixel (a deterministic reference): the scene's meta.tolerance with idiff's semantics
//     (harness/compare/scene_check.h): fail = fail_steps × the committed reference's encoding
//     step, hard_fail × the converged image's maximum, at most fail_percent % of the pixels over
//     fail. Its line on the chart is the largest RMS error an image that passes can have,
//     √((1 − p)·fail² + p·hard²) with p = fail_percent / 100: every point above it fails.
//   noise (a statistical reference, judged by the z-test, harness/compare/statistical.h): the
//     z-test accepts a difference as large as the two estimates' noise, so its scale is the
//     committed reference's own standard error. A point is within when its RMS error is at most
//     the RMS of that standard error, √(mean of the reference's variance of the mean): it is as
//     close to the converged image as the reference the scene is compared with.
#pragma once

#include <filesystem>
#include <string>

#include "harness/compare/compare.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

enum class BenchCriterion { kNone, kPerPixel, kNoise };

// "per pixel", "noise", "none".
std::string criterion_name(BenchCriterion criterion);

struct BenchTolerance {
    BenchCriterion criterion = BenchCriterion::kNone;
    CompareThresholds thresholds;  // kPerPixel
    double line_rms = 0;           // the chart's line; kNoise: the threshold itself
    std::string description;       // what it is, or why the scene has none
};

// From the scene's committed references under `references` (the first of meta.references that
// is statistical gives kNoise; else `preferred`'s, else the first one's encoding step with
// meta.tolerance gives kPerPixel) and the converged image. kNone, with the reason, for a scene
// without meta.tolerance or without a committed reference.
BenchTolerance bench_tolerance(const Scene& scene, const Image& converged,
                               const std::filesystem::path& references,
                               const std::string& preferred);

// Whether `image` (whose RMS error against `converged` is `rms`) meets the tolerance.
bool meets_tolerance(const BenchTolerance& tolerance, const Image& image, const Image& converged,
                     double rms);

}  // namespace cc
