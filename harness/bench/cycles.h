// Cycles on the bench: its converged image (for scenes POV-Ray cannot express) and its own
// speed/accuracy points, sample counts with a 1-pixel box filter (Cycles' anti-aliasing).
// Blender starts afresh for every light of every render (about 1–2 s each), so these points are
// timed over fewer runs than the engine's; each point records how many.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "harness/bench/point.h"
#include "harness/references/blender_renderer.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

class Progress;

struct CyclesSweep {
    std::vector<int> samples = {1, 16, 256};  // a few: each is a Blender start per light
    int runs = 1;
    int converged_sampled_spp = 16;  // per sub-pixel of the 8×8 grid, for sampled lights only
    // Per sub-pixel for an environment or paths, whose points reach Cycles' own 1024-sample error:
    // the converged image's noise is then well below the error it measures.
    int converged_monte_carlo_spp = 256;
    BlenderOptions blender;
};

// 8× the resolution at pixel centres (1 sample for delta lights, converged_sampled_spp for
// sampled ones, converged_monte_carlo_spp with an environment or paths), box-filtered 8×8: the
// engine's 8×8 sub-pixel grid, as POV-Ray's reference.
Image cycles_converged(const Scene& scene, const CyclesSweep& sweep);

// Judges a point by its image against the scene's own tolerance (harness/bench/tolerance.h).
using PointJudge = std::function<void(BenchPoint&, const Image&)>;

// One point per sample count: seed 1, box filter of width 1 px, the error against `reference`
// measured as for every other point (Cycles' noise included), and `judge` (when given) called
// with its image.
std::vector<BenchPoint> cycles_points(const Scene& scene, const std::string& name,
                                      const Image& reference, const std::string& reference_label,
                                      const CyclesSweep& sweep, Progress& progress,
                                      const PointJudge& judge = {});

}  // namespace cc
