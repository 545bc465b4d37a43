// The bench's accuracy sweep of one scene: its converged reference (POV-Ray, Cycles or the
// engine, as the plan says), then every engine knob (supersampling, area-light samples, Embree's
// robust flag; on the tessellation scene the mesh level), POV-Ray's anti-aliasing modes and
// Cycles' sample counts, each timed and measured against that reference. The points on the
// time–error Pareto front are marked.
#pragma once

#include "harness/bench/bench.h"
#include "harness/bench/plan.h"
#include "harness/common/progress.h"
#include "scene/scene.h"

namespace cc {

// The progress items sweep_scene() steps through, so that "item i of n" ends at n.
int sweep_steps(const Scene& scene, const BenchPlan& plan, const BenchOptions& options);

void sweep_scene(const Scene& scene, const BenchPlan& plan, const BenchOptions& options,
                 BenchResult& result, Progress& progress);

}  // namespace cc
