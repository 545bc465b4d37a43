// Speed against accuracy. For each canonical scene, the engine's accuracy knobs (supersampling,
// area-light samples, Embree's ROBUST flag) and POV-Ray's own (its anti-aliasing modes) are
// timed (median, min, max of several runs) and measured against a converged reference: POV-Ray
// supersampled 8×8 (box-filtered), with 17×17 sub-lights for grid area lights. `--perf` adds
// side-by-side figures: engine vs POV-Ray on the same image, engine vs bare Embree on the same
// rays, and scaling in pixels, triangles and lights.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/povray_renderer.h"

namespace cc {

struct BenchOptions {
    std::filesystem::path scenes_dir = "scenes";
    std::string scene_glob = "*";
    int runs = 5;
    int threads = 0;     // engine and POV-Ray alike; 0: every core
    bool povray = true;  // POV-Ray's points and the converged references
    bool perf = false;
    PovrayOptions povray_options;
};

struct BenchPoint {
    std::string scene;
    std::string method;  // "engine" or "povray"
    std::string config;  // e.g. "spp 4, robust on" or "+AM1 +R3"
    double median_seconds = 0, min_seconds = 0, max_seconds = 0;
    double rms_error = 0, max_error = 0;  // against the converged reference
    bool pareto = false;                  // on the scene's front: no point faster and better
};

struct PerfFigure {
    std::string group;  // "engine vs POV-Ray", "engine vs bare Embree", "scaling: pixels", …
    std::string what;
    double engine_seconds = 0;
    double other_seconds = 0;  // POV-Ray, bare Embree, or 0
    double ratio = 0;          // other / engine (speed-up), or time per unit for scaling
    std::string note;
};

struct BenchResult {
    std::vector<BenchPoint> points;
    std::vector<PerfFigure> perf;
};

BenchResult run_bench(const BenchOptions& options);

// bench.csv, bench.json, one SVG chart per scene (gnuplot), index.html with the charts and the
// perf table. Prints the perf figures to stdout.
void write_bench(const BenchResult& result, const std::filesystem::path& out);

}  // namespace cc
