// What the bench does on one scene: which converged reference the errors are measured against,
// and which renderers besides the engine put points on it. A renderer that cannot express the
// scene, or is switched off, is recorded with the reason, never left out silently.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/point.h"
#include "scene/scene.h"

namespace cc {

enum class BenchReference {
    kPovray,  // POV-Ray at 8× the resolution, box-filtered 8×8 (17×17 sub-lights)
    kCycles,  // Cycles at 8× the resolution at pixel centres, box-filtered 8×8
    kEngine,  // the engine's own 8×8 (self-convergence: neither renderer can be used)
};

std::string reference_label(BenchReference reference);

struct BenchPlan {
    BenchReference reference = BenchReference::kEngine;
    bool povray_points = false;
    bool cycles_points = false;
    std::vector<BenchSkip> skips;
};

// POV-Ray is the reference when it can express the scene and is enabled, else Cycles when it
// can and is enabled, else the engine itself. Asks the exporters only; renders nothing.
BenchPlan plan_bench_scene(const Scene& scene, const std::string& name, bool povray, bool blender);

}  // namespace cc
