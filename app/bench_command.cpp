#include "app/bench_command.h"

#include <cstdio>
#include <memory>

#include "harness/bench.h"

namespace cc::app {

void add_bench_command(CLI::App& app) {
    struct Args {
        BenchOptions options;
        std::string out = "out/bench";
        std::string scenes_dir = "scenes";
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "bench",
        "Speed against accuracy: sweep the engine's, POV-Ray's and Cycles' knobs, chart them");
    cmd->add_option("--out", args->out, "Output folder (default out/bench)");
    cmd->add_option("--scenes", args->options.scene_glob, "Glob on scene names (default *)");
    cmd->add_option("--scenes-dir", args->scenes_dir, "Folder of the canonical scenes");
    cmd->add_option("--runs", args->options.runs, "Timed runs per point (median, min, max)")
        ->check(CLI::Range(1, 100));
    cmd->add_option("--threads", args->options.threads, "Threads for the engine and POV-Ray");
    cmd->add_flag("--perf", args->options.perf,
                  "Also the side-by-side figures: vs POV-Ray, vs bare Embree, scaling");
    cmd->add_flag(
        "--no-povray", [args](std::int64_t) { args->options.povray = false; },
        "Skip POV-Ray (no POV-Ray points or references: Cycles', else the engine's own 8x8)");
    cmd->add_flag(
        "--no-blender", [args](std::int64_t) { args->options.blender = false; },
        "Skip Blender (no Cycles points or references)");
    cmd->add_option("--cycles-samples", args->options.cycles.samples,
                    "Cycles sample counts, one point each (default 1 16 256)")
        ->expected(1, 16)
        ->check(CLI::Range(1, 65536));
    cmd->add_option("--cycles-runs", args->options.cycles.runs,
                    "Timed runs per Cycles point (default 1: Blender starts once per light)")
        ->check(CLI::Range(1, 100));
    cmd->callback([args] {
        args->options.scenes_dir = args->scenes_dir;
        const BenchResult r = run_bench(args->options);
        write_bench(r, args->out);
        for (const auto& k : r.skips) {
            std::printf("bench: %s: no %s points: %s\n", k.scene.c_str(), k.method.c_str(),
                        k.reason.c_str());
        }
        std::printf("bench: %zu points -> %s/index.html (bench.csv, bench-skips.csv, bench.json)\n",
                    r.points.size(), args->out.c_str());
    });
}

}  // namespace cc::app
