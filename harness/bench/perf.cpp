#include "harness/bench/perf.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "engine/integrator.h"
#include "harness/bench/bare_embree.h"
#include "harness/bench/measure.h"
#include "harness/bench/process_timing.h"
#include "harness/bench/scene_file.h"
#include "harness/common/generated_scenes.h"
#include "harness/compare/compare.h"
#include "harness/process/work_dir.h"
#include "harness/references/suite.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

// Engine wall time (build + render) for a scene, median of runs.
Timing engine_time(const Scene& s, const BenchOptions& o) {
    RenderOptions ro;
    ro.threads = o.threads;
    return time_runs(o.runs, [&] { (void)render(s, ro); });
}

// Trace to trace, from the paired rounds: the engine's render time (its frame without the BVH
// build) against the Trace Time POV-Ray reports for its run, Parse and Bounding Time beside it.
PerfFigure trace_to_trace(const std::string& name, const std::vector<double>& engine_renders,
                          const std::vector<double>& trace, const std::vector<double>& parse,
                          const std::vector<double>& bounding, const std::vector<double>& ratios) {
    const Timing te = summarize_seconds(engine_renders);
    if (ratios.empty()) {
        return {"trace to trace: engine render vs POV-Ray's Trace Time (1024x1024)",
                name,
                te.median,
                0,
                0,
                "POV-Ray reported no Trace Time"};
    }
    const Timing tt = summarize_seconds(trace), tr = summarize_seconds(ratios);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "median of %zu paired rounds' ratios (range %.3g-%.3g): POV-Ray's Trace Time "
                  "%.3f-%.3f s (its Parse Time %.3f s, Bounding Time %.3f s, medians) against the "
                  "engine's render time in the same round (median of the round's frames, %.4f-%.4f "
                  "s; without its BVH build)",
                  ratios.size(), tr.min, tr.max, tt.min, tt.max, summarize_seconds(parse).median,
                  summarize_seconds(bounding).median, te.min, te.max);
    return {"trace to trace: engine render vs POV-Ray's Trace Time (1024x1024)",
            name,
            te.median,
            tt.median,
            tr.median,
            buf};
}

// Process to process: a scene file rendered by a fresh `crosscheck render` and a fresh `povray`
// in alternated pairs.
PerfFigure process_figure(const BenchOptions& o, const PovrayOptions& po, const std::string& name,
                          const std::filesystem::path& file) {
    const ProcessPair pp = process_to_process(o.crosscheck_executable, file, po, o.threads, o.runs);
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "same image (max error %.3g); median of %d alternated pairs' ratios (range "
                  "%.3g-%.3g), each a fresh process started the same way, POV-Ray %.3f-%.3f s, "
                  "engine %.3f-%.3f s: `%s` against `%s`",
                  pp.max_error, pp.pairs, pp.ratio.min, pp.ratio.max, pp.povray.min, pp.povray.max,
                  pp.engine.min, pp.engine.max, pp.engine_command.c_str(),
                  pp.povray_command.c_str());
    return {"process to process: crosscheck render vs povray (1024x1024, same image)",
            name,
            pp.engine.median,
            pp.povray.median,
            pp.ratio.median,
            buf};
}

// The canonical scenes --perf compares with POV-Ray, each at 1024x1024: complete-colored (every
// local term), and glass-sphere (refraction, transmission, filtered shadows: the transparency
// integrator, one ray at a time).
constexpr const char* kPerfCanonicalScenes[] = {"complete-colored", "glass-sphere"};

// The --perf scenes as files: the canonical ones as committed with their image at 1024x1024,
// and the generated 10^6-triangle, 16-light scene (its mesh as binary glTF).
void process_figures(const BenchOptions& o, const PovrayOptions& po, BenchResult& result,
                     Progress& p) {
    const WorkDir dir("bench-scenes");
    std::vector<std::pair<std::string, std::filesystem::path>> files;
    for (const char* name : kPerfCanonicalScenes) {
        nlohmann::json doc =
            nlohmann::json::parse(read_file_bytes(o.scenes_dir / (std::string(name) + ".json")));
        doc["image"]["width"] = 1024;
        doc["image"]["height"] = 1024;
        files.emplace_back(name, dir.path() / (std::string(name) + ".json"));
        write_text_file(files.back().second, doc.dump(2));
    }
    const Scene mesh = make_bench_scene(1000000, 16, 1024, 1024);
    const std::string mesh_name = scene_name(mesh.source);
    files.emplace_back(mesh_name, write_bench_scene_file(mesh, dir.path(), mesh_name));
    for (const auto& [name, file] : files) {
        p.step("perf: process to process, " + name);
        result.perf.push_back(process_figure(o, po, name, file));
    }
}

}  // namespace

int perf_steps(const BenchOptions& o) {
    // 22 items (3 scenes against POV-Ray, 2 of them against bare Embree, 2 stages, 4 sizes,
    // 4 meshes, 7 light counts), each of the three POV-Ray comparisons' extra rounds, and the
    // process-to-process pairs.
    int steps = 22 + (o.povray ? 3 * (std::max(1, o.runs) - 1) : 0);
    if (o.povray && !o.crosscheck_executable.empty()) steps += 3;
    return steps;
}

void perf_figures(const BenchOptions& o, BenchResult& result, Progress& p) {
    PovrayOptions po = o.povray_options;
    po.threads = o.threads;
    po.statistics = true;  // POV-Ray's own Trace Time, for trace to trace
    if (o.povray && !o.crosscheck_executable.empty()) {
        PovrayOptions plain = po;
        plain.statistics = false;  // POV-Ray exactly as the references run it
        process_figures(o, plain, result, p);
    }
    RenderOptions ro;
    ro.threads = o.threads;
    // Engine vs POV-Ray, same image at 1024².
    std::vector<Scene> scenes;
    for (const char* name : kPerfCanonicalScenes) {
        Scene s = load_scene(o.scenes_dir / (std::string(name) + ".json"));
        s.image = {1024, 1024, 1};
        scenes.push_back(s);
    }
    scenes.push_back(make_bench_scene(1000000, 16, 1024, 1024));
    for (const Scene& s : scenes) {
        const std::string name = scene_name(s.source);
        p.step("perf: engine vs POV-Ray, " + name);
        // A first frame, untimed (thread start-up, first touch): its image is the one compared
        // with POV-Ray's, its ray counts (the same every run) are checked against the bare
        // figure's.
        RenderStats stats;
        const Image engine = render(s, ro, &stats);
        std::vector<double> build_seconds;
        Timing te;
        double pov_seconds = 0, ratio = 0;
        std::string note;
        std::optional<PerfFigure> trace_row;
        if (o.povray) {
            // Paired rounds. Load on a shared machine comes in bursts of seconds, longer than
            // an engine frame and shorter than the bench: each round times one POV-Ray run,
            // then renders the engine's frame back to back for as long as that run took, and
            // divides POV-Ray's time by the engine's mean frame in that window, so both sides
            // are averaged over the same length of the same stretch of time. The figure is the
            // median of the rounds' ratios.
            // The same rounds give trace to trace: the median render time (no BVH build) of
            // the round's frames against POV-Ray's own Trace Time of its run.
            std::vector<double> pov_runs, engine_means, ratios;
            std::vector<double> pov_trace, pov_parse, pov_bounding, engine_renders, trace_ratios;
            PovrayImage pov;
            int frames = 0;
            for (int r = 0; r < std::max(1, o.runs); ++r) {
                if (r > 0) {
                    p.step("perf: round " + std::to_string(r + 1) +
                           " of POV-Ray, then the engine, " + name);
                }
                pov = render_povray_image(s, 1024, 1024, {}, po);
                pov_runs.push_back(pov.seconds);
                double window = 0;
                int n = 0;
                std::vector<double> renders;
                do {
                    RenderStats run;
                    window += time_once([&] { (void)render(s, ro, &run); });
                    build_seconds.push_back(run.build_seconds);
                    renders.push_back(run.seconds);
                    ++n;
                } while (window < pov.seconds);
                engine_means.push_back(window / n);
                ratios.push_back(pov.seconds / (window / n));
                frames += n;
                const double render_median = summarize_seconds(renders).median;
                engine_renders.push_back(render_median);
                if (pov.times.trace > 0) {
                    pov_trace.push_back(pov.times.trace);
                    pov_parse.push_back(pov.times.parse);
                    pov_bounding.push_back(pov.times.bounding);
                    trace_ratios.push_back(pov.times.trace / render_median);
                }
            }
            trace_row = trace_to_trace(name, engine_renders, pov_trace, pov_parse, pov_bounding,
                                       trace_ratios);
            te = summarize_seconds(engine_means);
            const Timing tp = summarize_seconds(pov_runs);
            const Timing tr = summarize_seconds(ratios);
            pov_seconds = tp.median;
            ratio = tr.median;
            double max_error = 0;
            (void)rms_error(engine, pov.image, &max_error);
            CompareThresholds t;
            t.fail = 2 * pov.k / 65535;
            const CompareResult c = compare_images(engine, pov.image, t);
            char buf[512];
            std::snprintf(
                buf, sizeof buf,
                "same image: max error %.3g, %.3g%% of pixels over 2 steps; median of %zu "
                "paired rounds' ratios (range %.3g-%.3g), each a POV-Ray run and then "
                "the engine's frames for as long (%d frames in all; mean frame per round "
                "%.4f-%.4f s, POV-Ray %.3f-%.3f s)",
                max_error, 100 * c.fail_fraction(), ratios.size(), tr.min, tr.max, frames, te.min,
                te.max, tp.min, tp.max);
            note = buf;
        } else {
            te = time_runs(o.runs, [&] {
                RenderStats run;
                (void)render(s, ro, &run);
                build_seconds.push_back(run.build_seconds);
            });
        }
        result.perf.push_back(
            {"engine in-process frame (build + render) vs POV-Ray whole process "
             "(1024x1024, same image)",
             name, te.median, pov_seconds, ratio, note});
        if (trace_row) result.perf.push_back(*trace_row);
        // The bare-Embree replay records the packet integrator's rays; the transparency
        // integrator traces one ray at a time and records none.
        if (uses_transparency(s)) continue;
        p.step("perf: engine vs bare Embree, " + name);
        const BareEmbree bare = bare_embree(s, o.threads, o.runs);
        const double engine_build = summarize_seconds(build_seconds).median;
        const std::uint64_t engine_rays = stats.total_rays();
        const std::uint64_t bare_rays = bare.primary + bare.shadow;
        const double engine_rays_per_s = double(engine_rays) / bare.engine_seconds;
        const double bare_rays_per_s = double(bare_rays) / bare.seconds;
        using ull = unsigned long long;
        char buf[768];
        if (bare_rays == engine_rays) {
            std::snprintf(buf, sizeof buf,
                          "engine %.1f Mrays/s vs bare Embree %.1f Mrays/s on the same %llu rays "
                          "(%llu primary + %llu shadow, no shading: the replay fills Embree's "
                          "16-ray packets as the engine does, and traces them with its double-"
                          "precision sphere and plane callbacks); median of %d runs' ratios "
                          "(range %.3g-%.3g), each band of rows rendered and then replayed (the "
                          "recorded rays read into cache untimed, then traced)",
                          engine_rays_per_s / 1e6, bare_rays_per_s / 1e6, ull(bare_rays),
                          ull(bare.primary), ull(bare.shadow), std::max(1, o.runs), bare.share.min,
                          bare.share.max);
        } else {
            std::snprintf(buf, sizeof buf,
                          "engine %.1f Mrays/s on %llu rays (%llu primary + %llu shadow + %llu "
                          "reflection) vs bare Embree %.1f Mrays/s on %llu rays (%llu primary + "
                          "%llu shadow, no shading): the ray counts differ",
                          engine_rays_per_s / 1e6, ull(engine_rays), ull(stats.primary_rays),
                          ull(stats.shadow_rays), ull(stats.reflection_rays), bare_rays_per_s / 1e6,
                          ull(bare_rays), ull(bare.primary), ull(bare.shadow));
        }
        std::string bare_note = buf;
        for (const auto& l : bare.left_out) bare_note += "; left out of the bare figure: " + l;
        // Equal ray counts: the share is the time ratio, paired run by run.
        const double share =
            bare_rays == engine_rays ? bare.share.median : engine_rays_per_s / bare_rays_per_s;
        result.perf.push_back({"engine vs bare Embree (throughput)", name, bare.engine_seconds,
                               bare.seconds, share, bare_note});
        if (pov_seconds > 0) {
            // The fastest any Embree-based engine could be on these rays: its BVH build plus the
            // bare queries, with no ray generation and no shading.
            const double floor = bare.seconds + engine_build;
            std::snprintf(buf, sizeof buf,
                          "POV-Ray %.3f s / (bare Embree %.4f s + BVH build %.4f s): the largest "
                          "engine-vs-POV-Ray ratio an Embree-based engine could reach here; this "
                          "engine reaches %.3g",
                          pov_seconds, bare.seconds, engine_build, ratio);
            result.perf.push_back({"bound: POV-Ray time / bare-Embree time", name, floor,
                                   pov_seconds, pov_seconds / floor, buf});
        }
    }
    // complete-colored's share of bare Embree, stage by stage (share_stage_scenes), each against
    // the bare replay of its own rays.
    for (const auto& [what, scene] : share_stage_scenes(scenes.front())) {
        p.step(std::string("perf: engine vs bare Embree, complete-colored, ") + what);
        const BareEmbree bare = bare_embree(scene, o.threads, o.runs);
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "%llu primary rays; engine %.4f s, bare Embree %.4f s; median of %d runs' "
                      "ratios (range %.3g-%.3g), paired as for the whole scene",
                      static_cast<unsigned long long>(bare.primary), bare.engine_seconds,
                      bare.seconds, std::max(1, o.runs), bare.share.min, bare.share.max);
        result.perf.push_back({"engine vs bare Embree by stage (complete-colored)", what,
                               bare.engine_seconds, bare.seconds, bare.share.median, buf});
    }
    // Scaling.
    Scene base = load_scene(o.scenes_dir / "complete-colored.json");
    for (int size : {256, 512, 1024, 2048}) {
        p.step("perf: pixels " + std::to_string(size));
        base.image = {size, size, 1};
        const Timing t = engine_time(base, o);
        result.perf.push_back({"scaling: pixels", std::to_string(size) + "x" + std::to_string(size),
                               t.median, 0, t.median / (double(size) * size) * 1e9,
                               "ns per pixel"});
    }
    // At 1024², the size of the POV-Ray comparison. The ratio pairs runs as above: each run of a
    // mesh follows a run of the 10^3-triangle mesh, and the figure is the median of the pairs'
    // ratios. A frame is Embree's BVH build plus the render; the build is what grows with the
    // triangle count, and no engine on Embree has a faster one (LOW quality, its fastest: the
    // docs/performance.md), so a second row gives the render alone, paired the same way.
    const Scene smallest = make_bench_scene(1000, 1, 1024, 1024);
    auto frame_seconds = [&](const Scene& s, RenderStats* stats) {
        return time_once([&] { (void)render(s, ro, stats); });
    };
    (void)frame_seconds(smallest, nullptr);  // thread start-up and first touch, untimed
    for (int tris : {1000, 10000, 100000, 1000000}) {
        p.step("perf: triangles " + std::to_string(tris));
        const Scene s = make_bench_scene(tris, 1, 1024, 1024);
        std::vector<double> seconds, ratios, builds, renders, render_ratios;
        for (int r = 0; r < std::max(1, o.runs); ++r) {
            RenderStats before, stats;
            const double before_seconds = frame_seconds(smallest, &before);
            seconds.push_back(frame_seconds(s, &stats));
            ratios.push_back(seconds.back() / before_seconds);
            builds.push_back(stats.build_seconds);
            renders.push_back(stats.seconds);
            render_ratios.push_back(stats.seconds / before.seconds);
        }
        const Timing build = summarize_seconds(builds);
        // One row: the median time and the median of the pairs' ratios, with their range.
        auto add = [&](const char* group, const std::vector<double>& times,
                       const std::vector<double>& pair_ratios, const std::string& what) {
            const Timing r = summarize_seconds(pair_ratios);
            char note[256];
            std::snprintf(note, sizeof note, "%s, median of %zu pairs (range %.3g-%.3g)",
                          what.c_str(), pair_ratios.size(), r.min, r.max);
            result.perf.push_back(
                {group, std::to_string(tris), summarize_seconds(times).median, 0, r.median, note});
        };
        char what[160];
        std::snprintf(what, sizeof what,
                      "build %.3f s + render %.3f s (medians); ratio: time relative to a 10^3-"
                      "triangle frame just before",
                      build.median, summarize_seconds(renders).median);
        add("scaling: triangles (1024x1024, 1 light)", seconds, ratios, what);
        std::snprintf(what, sizeof what,
                      "the render without Embree's BVH build (%.3f-%.3f s), relative to the 10^3-"
                      "triangle render just before",
                      build.min, build.max);
        add("scaling: triangles, render alone (1024x1024)", renders, render_ratios, what);
    }
    for (int lights : {1, 2, 4, 8, 16, 32, 64}) {
        p.step("perf: lights " + std::to_string(lights));
        const Timing t = engine_time(make_bench_scene(10000, lights, 512, 512), o);
        result.perf.push_back({"scaling: lights (512x512, 10^4 triangles)", std::to_string(lights),
                               t.median, 0, t.median / lights, "s per light"});
    }
}

}  // namespace cc
