#include "app/report_command.h"

#include <malloc.h>

#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <thread>

#include "app/exit_codes.h"
#include "app/fault_option.h"
#include "app/renderer_command_option.h"
#include "harness/bench/results.h"
#include "harness/common/stage_clock.h"
#include "harness/compare/statistical.h"
#include "harness/report/bench_section.h"
#include "harness/report/local_global.h"
#include "harness/report/runner.h"
#include "harness/report/writer.h"
#include "harness/stability/charts.h"

namespace cc::app {
namespace {

struct ReportArgs {
    std::string out = "out/report";
    std::string junit;
    std::string scenes = "*";
    std::string profile = "all";
    std::string renderers;
    std::string shard;
    std::vector<std::string> merge;
    std::string scenes_dir = "scenes";
    std::string references = "references";
    std::string povray = "povray";
    std::string fault;
    std::string renderer_command;     // another renderer under test, in the engine's place
    int timeout = 300;                // seconds per scene, for renderer_command
    int runs = 0;                     // seeded runs against a statistical reference; 0: 8
    HeldTolerance held;               // --tolerance-scale, --tolerance-reason
    std::string bench = "out/bench";  // bench's own default --out, relative to the same folder
    int jobs = 0;                     // scenes at once; 0: as many as the cores
    bool timings = false;             // print where the time went, scene by scene
    bool no_attribution = false;
    bool no_stability = false;
};

// The report allocates and frees many large buffers (images of up to 9 MB, the measured twins'
// 35 MB tables three times a lobe). glibc serves those from fresh mmap'd pages, freed back at once,
// so each allocation pays a page fault per 4 KB page; on a virtual machine that costs about
// 2.5 ms of CPU per MB (docs/performance.md §9). Served from the heap and kept there, a freed
// buffer's pages are reused.
void keep_large_buffers() {
    ::mallopt(M_MMAP_THRESHOLD, 256 << 20);
    ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

void run_report_command(const ReportArgs& args) {
    keep_large_buffers();
    // Read before rendering anything: a malformed bench.json fails the report at once (exit 2).
    const std::optional<BenchRecord> bench_record = read_bench_results(args.bench);
    // The bench, local-and-global and stability sections are the engine's own figures: a report
    // about a renderer under test speaks of that renderer only.
    const bool engine_sections = args.renderer_command.empty();
    // The stability section depends on no scene of the suite: its series and charts are made on
    // a thread of their own while the scenes run (docs/performance.md §9), not after them.
    StageTimes stability_times{"the stability section", {}};
    std::vector<StabilityChart> stability;
    std::exception_ptr stability_error;
    std::jthread stability_thread;
    if (!args.no_stability && engine_sections) {
        stability_thread = std::jthread([&] {
            try {
                const RecordStages record(stability_times);
                std::optional<StageClock> clock(std::in_place, "stability series");
                std::vector<StabilitySeries> series = run_stability_series();
                clock.emplace("stability charts");
                stability = chart_stability_series(std::move(series));
            } catch (...) {
                stability_error = std::current_exception();
            }
        });
    }
    std::vector<ReportEntry> entries;
    LocalGlobalMade local_global_made;  // the rows' local-and-global entries
    std::vector<StageTimes> times;      // of each scene, then of the sections
    if (!args.merge.empty()) {
        for (const auto& dir : args.merge) {
            auto part = read_results_json(std::filesystem::path(dir) / "results.json");
            entries.insert(entries.end(), part.begin(), part.end());
        }
    } else {
        ReportOptions o;
        o.scenes_dir = args.scenes_dir;
        o.references = args.references;
        o.scene_glob = args.scenes;
        o.profile = args.profile == "physical" ? SceneProfile::kPhysical : SceneProfile::kAll;
        o.povray.executable = args.povray;
        o.attribution = !args.no_attribution;
        o.engine.fault = parse_fault(args.fault);
        if (!args.renderer_command.empty()) {
            o.under_test = CommandRenderer{args.renderer_command,
                                           std::chrono::seconds(args.timeout),
                                           {args.references, args.scenes_dir}};
            o.under_test->runs = seeded_runs(args.renderer_command, args.runs);
            o.held = held_tolerance(args.held);
        } else if (args.held.loosened()) {
            throw BadInput(
                "--tolerance-scale: only with --renderer-command (the engine is held "
                "to each scene's tolerance)");
        } else if (args.runs != 0) {
            throw BadInput("--runs " + std::to_string(args.runs) +
                           ": only with --renderer-command (the engine makes its own " +
                           std::to_string(kEngineSeeds) + " seeded runs)");
        }
        if (!args.renderers.empty()) {
            std::stringstream list(args.renderers);
            for (std::string r; std::getline(list, r, ',');) {
                if (!r.empty()) o.renderers.push_back(r);
            }
        }
        if (!args.shard.empty()) {
            static const std::regex shard(R"(([0-9]+)/([0-9]+))");
            std::smatch m;
            if (!std::regex_match(args.shard, m, shard) || std::stoi(m[1]) < 1 ||
                std::stoi(m[1]) > std::stoi(m[2])) {
                throw BadInput("--shard " + args.shard + ": expected i/n with 1 <= i <= n");
            }
            o.shard_index = std::stoi(m[1]);
            o.shard_count = std::stoi(m[2]);
        }
        o.local_global = &local_global_made;
        o.jobs = args.jobs;
        if (args.timings) o.stage_times = &times;
        entries = run_report(o);
    }
    sort_for_report(entries);
    const std::string bench =
        engine_sections ? bench_section_html(bench_record, args.bench) : std::string();
    const std::filesystem::path out = args.out;
    std::filesystem::create_directories(out);
    StageTimes sections{"the page's sections", {}};
    {
        const RecordStages record(sections);
        std::optional<StageClock> clock(std::in_place, "results.json");
        write_results_json(entries, out / "results.json");
        clock.emplace("local and global");
        const std::string local_global =
            engine_sections ? local_global_section_html(render_local_global(
                                  args.scenes_dir, args.references, local_global_made))
                            : std::string();
        clock.emplace("stability section, waited for");
        if (stability_thread.joinable()) stability_thread.join();
        if (stability_error) std::rethrow_exception(stability_error);
        clock.emplace("index.html");
        write_html(entries, out / "index.html", stability, bench, local_global);
        clock.emplace("junit.xml");
        write_junit(entries,
                    args.junit.empty() ? out / "junit.xml" : std::filesystem::path(args.junit));
    }
    if (args.timings) {
        times.push_back(sections);
        if (!stability_times.stages.empty()) times.push_back(stability_times);
        std::fprintf(stderr, "report: wall time by stage (scenes run %s)\n%s",
                     args.jobs == 1 ? "one at a time" : "in parallel: stages overlap",
                     stage_table(times).c_str());
    }
    const ReportSummary s = summarize(entries);
    std::printf("report: %s%zu comparisons, %d fail, %d warn, %d pass, %d not supported -> %s\n",
                args.profile == "physical" ? "profile physical, " : "", entries.size(), s.fail,
                s.warn, s.pass, s.not_supported, (out / "index.html").c_str());
    std::size_t under_test_runs = 0;
    for (const auto& e : entries) {
        const auto& d = e.attribution_detail;
        if (d.contains("under_test_runs") && !d.value("under_test_runs_reused", false)) {
            under_test_runs += d["under_test_runs"].get<std::size_t>();
        }
        if (e.status == "not-supported") {
            std::printf("  NOT SUPPORTED %s vs %s: %s\n", e.scene.c_str(), e.renderer.c_str(),
                        e.message.c_str());
        }
        if (!e.failed()) continue;
        // Isolated pixels apart from the rest (docs/report.md): alone, no term carries them.
        std::string cause = e.message.empty() || e.attribution.empty()
                                ? (e.message.empty() ? e.attribution : e.message)
                                : e.attribution + "; " + e.message;
        if (e.message.empty() && e.outliers.isolated > 0) {
            cause = outliers_text(e) +
                    (e.outliers.systematic > 0 && !cause.empty() ? "; " + cause : "");
        }
        std::printf("  FAIL %s vs %s: %s\n", e.scene.c_str(), e.renderer.c_str(), cause.c_str());
    }
    if (under_test_runs > 0) {
        std::printf(
            "attribution: %zu extra runs of the renderer under test (at most twice a failing "
            "scene's lights + 10 each)\n",
            under_test_runs);
    }
    if (s.fail > 0) throw ExitWith{kExitFailure};
}

}  // namespace

void add_report_command(CLI::App& app) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* cmd = app.add_subcommand(
        "report", "Render the canonical suite, compare with the references, write the report");
    cmd->add_option("--out", args->out, "Report folder (default out/report)");
    cmd->add_option("--junit", args->junit, "JUnit XML file (default OUT/junit.xml)");
    cmd->add_option("--scenes", args->scenes, "Glob on scene names (default *)");
    cmd->add_option("--profile", args->profile,
                    "all, or physical: of those scenes, the ones whose model a physically based "
                    "renderer shares (docs/scene-format.md §1.7)")
        ->check(CLI::IsMember({"all", "physical"}));
    cmd->add_option("--renderers", args->renderers,
                    "Comma-separated reference renderers (default: every one each scene declares)");
    cmd->add_option("--shard", args->shard, "Render and compare slice i of n (i/n)");
    cmd->add_option("--merge", args->merge, "Build one report from shards' report folders")
        ->expected(1, -1);
    cmd->add_option("--scenes-dir", args->scenes_dir, "Folder of the canonical scenes");
    cmd->add_option("--references", args->references, "Folder of the references");
    cmd->add_option("--povray", args->povray, "POV-Ray executable, for error attribution");
    cmd->add_flag("--no-attribution", args->no_attribution,
                  "Skip re-rendering failing scenes per light and per term");
    cmd->add_option("--bench", args->bench,
                    "Folder of the latest `crosscheck bench` run, embedded when its bench.json "
                    "exists (default out/bench; the bench is not re-run)");
    cmd->add_flag("--no-stability", args->no_stability,
                  "Leave out the stability section (its charts render a few small scenes)");
    cmd->add_option(
           "--renderer-command", args->renderer_command,
           "Put another renderer under test: CMD with {scene} (the scene file) and {out} "
           "(the EXR it must write), run once per scene, confined in a fresh folder; exit status "
           "3 declines a scene (not supported)")
        ->check(renderer_command_template());
    cmd->add_option("--timeout", args->timeout,
                    "Seconds before --renderer-command is killed, per scene")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--jobs", args->jobs,
                    "Scenes rendered and compared at once (default: as many as the cores; 1: "
                    "one at a time); the report is the same")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--timings", args->timings,
                  "Print to stderr each scene's wall time by stage (render, seeded runs, "
                  "compare, PNG encoding, …), the slowest first, then the page's sections'");
    add_runs_option(*cmd, args->runs);
    add_tolerance_options(*cmd, args->held);
    cmd->add_option("--inject-fault", args->fault,
                    "Testing aid: break the engine on purpose (unclamped-n-dot-l, or "
                    "scale:diffuse|highlight:LIGHT:FACTOR, LIGHT a light's name, environment for "
                    "the environment or * for all) to see the report catch it");
    cmd->callback([args] { run_report_command(*args); });
}

}  // namespace cc::app
