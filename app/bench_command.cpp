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
        "bench", "Speed against accuracy: sweep the engine's and POV-Ray's knobs, chart them");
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
        "Skip POV-Ray (no converged references, no POV-Ray points)");
    cmd->callback([args] {
        args->options.scenes_dir = args->scenes_dir;
        const BenchResult r = run_bench(args->options);
        write_bench(r, args->out);
        std::printf("bench: %zu points -> %s/index.html (bench.csv, bench.json)\n", r.points.size(),
                    args->out.c_str());
    });
}

}  // namespace cc::app
