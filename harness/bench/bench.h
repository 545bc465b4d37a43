// Speed against accuracy. For each canonical scene (and the generated tessellation scene), the
// engine's accuracy knobs (supersampling, area-light samples, Embree's ROBUST flag, and on the
// tessellation scene the sphere's mesh level), POV-Ray's (its anti-aliasing modes) and Cycles'
// (sample counts with a box pixel filter) are timed (median, min, max of several runs) and
// measured against a converged reference: POV-Ray supersampled 8×8 (box-filtered), with 17×17
// sub-lights for grid area lights; Cycles 8×8 where POV-Ray cannot express the scene; the
// engine's own 8×8 where neither can (harness/bench/plan.h). A renderer that refuses a scene is
// recorded with its reason. `--perf` adds side-by-side figures, each ratio paired in one run:
// engine vs POV-Ray on the same image (process to process, trace to trace, and the engine's
// in-process frame against POV-Ray's whole process), engine vs bare Embree on the same rays, and
// scaling in pixels, triangles and lights.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/bench/cheapest.h"
#include "harness/bench/cycles.h"
#include "harness/bench/point.h"
#include "harness/references/povray_renderer.h"

namespace cc {

struct BenchOptions {
    std::filesystem::path scenes_dir = "scenes";
    // The committed references, whose encoding step or noise sets each scene's tolerance on the
    // bench (harness/bench/tolerance.h).
    std::filesystem::path references_dir = "references";
    std::string scene_glob = "*";
    int runs = 5;
    int threads = 0;      // engine and POV-Ray alike; 0: every core
    bool povray = true;   // POV-Ray's points and the converged references
    bool blender = true;  // Cycles' points, and its converged references where POV-Ray refuses
    bool perf = false;
    PovrayOptions povray_options;
    // The crosscheck executable, for --perf's process-to-process pair (empty: that pair is left
    // out).
    std::filesystem::path crosscheck_executable;
    CyclesSweep cycles;  // its runs are separate from `runs`: Blender starts for every light
};

struct PerfFigure {
    std::string group;  // "engine vs POV-Ray", "engine vs bare Embree", "scaling: pixels", …
    std::string what;
    double engine_seconds = 0;
    double other_seconds = 0;  // POV-Ray, bare Embree, or 0
    double ratio = 0;          // other / engine (speed-up), or time per unit for scaling
    std::string note;
};

// When and how a bench ran, recorded in bench.json so that a report embedding it can say so.
struct BenchProvenance {
    std::string date;     // UTC, ISO 8601, when the run finished
    std::string command;  // the command line that reproduces it
    int threads = 0;      // the thread count used (resolved: never 0)
    int runs = 0;         // timed runs per engine and POV-Ray point
    std::string crosscheck_version;
};

struct BenchResult {
    BenchProvenance provenance;
    std::vector<BenchPoint> points;
    std::vector<BenchSkip> skips;
    std::vector<PerfFigure> perf;
    std::vector<BenchChoice> choices;  // one per scene swept
};

// The perf table's group of the choices' rows: engine_s is the cheapest setting's time, other_s
// the stated setting's, ratio the factor the stated one spends beyond it.
inline constexpr const char* kChoiceGroup = "cheapest within the scene's tolerance vs stated";

// The perf table's rows of the choices: the cheapest setting's time against the stated one's.
std::vector<PerfFigure> choice_figures(const std::vector<BenchChoice>& choices);

BenchResult run_bench(const BenchOptions& options);

// bench.csv, bench-skips.csv, bench.json (format: harness/bench/results.h, which reads it back),
// index.html with one SVG chart per scene (gnuplot) and the perf table. Prints the perf figures.
void write_bench(const BenchResult& result, const std::filesystem::path& out);

}  // namespace cc
