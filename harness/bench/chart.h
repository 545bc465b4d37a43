// The bench's error-vs-time chart of one scene: every point by method, log-log, with the scene's
// Pareto front. Drawn by gnuplot from the points alone, so the bench's own index.html and the
// report (from bench.json) draw the same chart.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/point.h"

namespace cc {

// The scenes of `points`, in the order they first appear.
std::vector<std::string> bench_chart_scenes(const std::vector<BenchPoint>& points);

// The SVG element of `scene`'s chart; an HTML paragraph saying why when gnuplot is missing or
// fails (it then does not start with "<svg").
std::string bench_chart_svg(const std::string& scene, const std::vector<BenchPoint>& points);

}  // namespace cc
