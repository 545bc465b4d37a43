#include "app/bench_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/exit_codes.h"
#include "harness/bench/bench.h"

namespace cc::app {
namespace {

// The command line that reproduces a run: every option that differs from its default.
std::string command_line(const BenchOptions& o, const std::string& out,
                         const std::string& scenes_dir) {
    const BenchOptions d;
    std::string c = "crosscheck bench";
    if (out != "out/bench") c += " --out '" + out + "'";
    if (o.scene_glob != d.scene_glob) c += " --scenes '" + o.scene_glob + "'";
    if (scenes_dir != "scenes") c += " --scenes-dir '" + scenes_dir + "'";
    if (o.references_dir != d.references_dir) {
        c += " --references '" + o.references_dir.string() + "'";
    }
    if (o.runs != d.runs) c += " --runs " + std::to_string(o.runs);
    if (o.threads != d.threads) c += " --threads " + std::to_string(o.threads);
    if (o.perf) c += " --perf";
    if (!o.povray) c += " --no-povray";
    if (!o.blender) c += " --no-blender";
    if (o.cycles.samples != d.cycles.samples) {
        c += " --cycles-samples";
        for (const int n : o.cycles.samples) c += " " + std::to_string(n);
    }
    if (o.cycles.runs != d.cycles.runs) c += " --cycles-runs " + std::to_string(o.cycles.runs);
    return c;
}

}  // namespace

void add_bench_command(CLI::App& app) {
    struct Args {
        BenchOptions options;
        std::string out = "out/bench";
        std::string scenes_dir = "scenes";
        std::string references = "references";
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "bench",
        "Speed against accuracy: sweep the engine's, POV-Ray's and Cycles' knobs, chart them");
    cmd->add_option("--out", args->out, "Output folder (default out/bench)");
    cmd->add_option("--scenes", args->options.scene_glob, "Glob on scene names (default *)");
    cmd->add_option("--scenes-dir", args->scenes_dir, "Folder of the canonical scenes");
    cmd->add_option("--references", args->references,
                    "Folder of the committed references, whose encoding step or noise sets each "
                    "scene's tolerance (default references)");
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
                    "Timed runs per Cycles point (default 1: each run starts Blender once)")
        ->check(CLI::Range(1, 100));
    cmd->callback([args] {
        args->options.scenes_dir = args->scenes_dir;
        args->options.references_dir = args->references;
        // --perf's process-to-process pair runs this executable's `render`.
        args->options.crosscheck_executable = std::filesystem::read_symlink("/proc/self/exe");
        BenchResult r = run_bench(args->options);
        r.provenance.command = command_line(args->options, args->out, args->scenes_dir);
        write_bench(r, args->out);
        int unexplained = 0;
        for (const auto& c : r.choices) {
            if (c.needs_reason()) {
                std::printf(
                    "bench: %s: the stated setting spends %.3gx the cheapest within the "
                    "tolerance (%s) and the scene states no meta.setting_reason\n",
                    c.scene.c_str(), c.factor, c.cheapest.c_str());
                ++unexplained;
            }
        }
        for (const auto& k : r.skips) {
            std::printf("bench: %s: no %s points: %s\n", k.scene.c_str(), k.method.c_str(),
                        k.reason.c_str());
        }
        std::printf("bench: %zu points -> %s/index.html (bench.csv, bench-skips.csv, bench.json)\n",
                    r.points.size(), args->out.c_str());
        // A costlier stated setting must say why (docs/performance.md §8): exit 1, as the report
        // does for a failing row, with everything written.
        if (unexplained > 0) throw ExitWith{kExitFailure};
    });
}

}  // namespace cc::app
