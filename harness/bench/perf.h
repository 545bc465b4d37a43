// bench --perf: side-by-side speed figures, each ratio paired in one run. Engine against POV-Ray
// on the same image (process to process, trace to trace, and the engine's in-process frame
// against POV-Ray's whole process, labelled as that), engine against bare Embree on the same
// rays, and scaling in pixels, triangles and lights (docs/performance.md).
#pragma once

#include "harness/bench/bench.h"
#include "harness/common/progress.h"

namespace cc {

// The progress items perf_figures() steps through.
int perf_steps(const BenchOptions& options);

void perf_figures(const BenchOptions& options, BenchResult& result, Progress& progress);

}  // namespace cc
