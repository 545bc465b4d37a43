// The bench's error-vs-time chart of one scene, log-log: every point by method and numbered (the
// table beside the chart names each number's setting: harness/bench/choice_html.h), the
// scene's Pareto front, its tolerance as a line (harness/bench/tolerance.h), the stated setting
// and the cheapest within the tolerance marked, and a Cycles point at both its frame time and its
// process time joined by a line. Engine points within the tolerance are filled, the others open.
// Drawn by gnuplot from the points alone, so the bench's own index.html and the report (from
// bench.json) draw the same chart.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/cheapest.h"
#include "harness/bench/point.h"

namespace cc {

// The scenes of `points`, in the order they first appear.
std::vector<std::string> bench_chart_scenes(const std::vector<BenchPoint>& points);

// The points of `scene` in the order the chart numbers them, from 1.
std::vector<BenchPoint> bench_chart_points(const std::string& scene,
                                           const std::vector<BenchPoint>& points);

// The SVG element of `scene`'s chart; an HTML paragraph saying why when gnuplot is missing or
// fails (it then does not start with "<svg"). `choice` (may be null) gives the tolerance's line
// and the cheapest point.
std::string bench_chart_svg(const std::string& scene, const std::vector<BenchPoint>& points,
                            const BenchChoice* choice);

}  // namespace cc
