#include "harness/bench.h"

#include <fnmatch.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "engine/atomic_file.h"
#include "engine/integrator.h"
#include "engine/scene_loader.h"
#include "engine/sha256.h"
#include "harness/bench_bare_embree.h"
#include "harness/bench_chart.h"
#include "harness/bench_measure.h"
#include "harness/bench_plan.h"
#include "harness/bench_process.h"
#include "harness/bench_scene_file.h"
#include "harness/bench_scenes.h"
#include "harness/bench_tessellation.h"
#include "harness/compare.h"
#include "harness/progress.h"
#include "harness/report_writer.h"
#include "harness/subprocess.h"
#include "harness/suite.h"
#include "harness/work_dir.h"

namespace cc {
namespace {

bool has_area_light(const Scene& s) {
    return std::any_of(s.lights.begin(), s.lights.end(), [](const Light& l) {
        return std::holds_alternative<GridAreaLight>(l.kind) ||
               std::holds_alternative<RectAreaLight>(l.kind);
    });
}

// n×n sub-lights (grid area lights) or n×n stratified samples (rect_area lights).
Scene with_area_samples(Scene s, int n) {
    for (auto& l : s.lights) {
        if (auto* a = std::get_if<GridAreaLight>(&l.kind)) a->n1 = a->n2 = n;
        if (auto* r = std::get_if<RectAreaLight>(&l.kind)) r->samples = n;
    }
    return s;
}

// The converged reference (conventions §5 c): POV-Ray at 8× the resolution, box-filtered 8×8,
// with 17×17 sub-lights; or Cycles the same way; or the engine's own 8×8 with 17×17.
Image converged(const Scene& scene, BenchReference kind, const BenchOptions& o) {
    const Scene s = has_area_light(scene) ? with_area_samples(scene, 17) : scene;
    constexpr int kN = 8;
    switch (kind) {
        case BenchReference::kPovray:
            return box_filter(render_povray_image(s, s.image.width * kN, s.image.height * kN, {},
                                                  o.povray_options)
                                  .image,
                              kN);
        case BenchReference::kCycles:
            return cycles_converged(scene, o.cycles);
        case BenchReference::kEngine:
            break;
    }
    RenderOptions ro;
    ro.supersampling = kN;
    ro.threads = o.threads;
    return render(s, ro);
}

void mark_pareto(std::vector<BenchPoint>& points, std::size_t from) {
    for (std::size_t i = from; i < points.size(); ++i) {
        points[i].pareto = true;
        for (std::size_t j = from; j < points.size(); ++j) {
            const bool faster = points[j].median_seconds <= points[i].median_seconds;
            const bool better = points[j].rms_error <= points[i].rms_error;
            const bool strictly = points[j].median_seconds < points[i].median_seconds ||
                                  points[j].rms_error < points[i].rms_error;
            if (j != i && faster && better && strictly) points[i].pareto = false;
        }
    }
}

// The engine's sweep: sub-light grids of area lights, supersampling per axis, Embree's robust
// flag; and POV-Ray's anti-aliasing modes (a label and its arguments).
constexpr int kAreaSampleGrids[] = {2, 3, 5, 9, 17};
constexpr int kSupersampling[] = {1, 2, 4, 8};
constexpr bool kRobust[] = {true, false};
const std::vector<std::pair<std::string, std::vector<std::string>>>& povray_modes() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> modes = {
        {"-A (1 ray)", {"-A", "-J"}},
        {"+AM1 +A0.0 +R2 (2x2+1)", {"+AM1", "+A0.0", "+R2", "-J"}},
        {"+AM1 +A0.0 +R3 (3x3+1)", {"+AM1", "+A0.0", "+R3", "-J"}},
        {"+AM2 +A0.0 +R3 (5x5 corners)", {"+AM2", "+A0.0", "+R3", "-J"}},
    };
    return modes;
}

// The progress items sweep_scene() steps through for a scene and its plan, so that "item i of
// n" ends at n.
int sweep_steps(const Scene& scene, const BenchPlan& plan, const BenchOptions& o) {
    const std::string name = scene_name(scene.source);
    const std::size_t variants = has_area_light(scene) ? std::size(kAreaSampleGrids) : 1;
    std::size_t n = 1 + variants * std::size(kSupersampling) * std::size(kRobust);
    if (name == kTessellationSceneName) {
        const TessellationSweep ts;
        n += ts.segments.size() * ts.spp.size();
    }
    if (plan.povray_points) n += povray_modes().size();
    if (plan.cycles_points) n += o.cycles.samples.size();
    return static_cast<int>(n);
}

void sweep_scene(const Scene& scene, const BenchPlan& plan, const BenchOptions& o,
                 BenchResult& result, Progress& p) {
    const std::string name = scene_name(scene.source);
    result.skips.insert(result.skips.end(), plan.skips.begin(), plan.skips.end());
    const std::string ref_label = reference_label(plan.reference);
    p.step(name + ": converged reference, " + ref_label);
    const Image reference = converged(scene, plan.reference, o);
    const std::size_t first = result.points.size();
    auto add = [&](const std::string& method, const std::string& config, int runs, const Timing& t,
                   const Image& image) {
        result.points.push_back(
            measured_point(name, method, config, ref_label, runs, t, image, reference));
    };
    std::vector<Scene> variants = {scene};
    std::vector<std::string> variant_names = {""};
    if (has_area_light(scene)) {
        variants.clear();
        variant_names.clear();
        for (const int n : kAreaSampleGrids) {
            variants.push_back(with_area_samples(scene, n));
            variant_names.push_back(", area " + std::to_string(n) + "x" + std::to_string(n));
        }
    }
    for (std::size_t v = 0; v < variants.size(); ++v) {
        for (const int spp : kSupersampling) {
            for (const bool robust : kRobust) {
                p.step(name + ": engine spp " + std::to_string(spp));
                RenderOptions ro;
                ro.supersampling = spp;
                ro.threads = o.threads;
                ro.embree.robust = robust;
                Image image;
                const Timing t = time_runs(o.runs, [&] { image = render(variants[v], ro); });
                add("engine",
                    "spp " + std::to_string(spp) + "x" + std::to_string(spp) + ", robust " +
                        (robust ? "on" : "off") + variant_names[v],
                    o.runs, t, image);
            }
        }
    }
    if (name == kTessellationSceneName) {
        TessellationSweep ts;
        ts.runs = o.runs;
        ts.threads = o.threads;
        const auto points =
            tessellation_points(scene.image.width, scene.image.height, reference, ref_label, ts, p);
        result.points.insert(result.points.end(), points.begin(), points.end());
    }
    if (plan.povray_points) {
        PovrayOptions po = o.povray_options;
        po.threads = o.threads;
        const double k = render_povray_image(scene, 8, 8, {}, po).k;  // scale for the image
        for (const auto& [label, args] : povray_modes()) {
            p.step(name + ": povray " + label);
            std::vector<double> t;
            PovrayImage last;
            for (int r = 0; r < o.runs; ++r) {
                last = render_povray_image(scene, scene.image.width, scene.image.height, args, po,
                                           std::max(k, 1.0) * 2);
                t.push_back(last.seconds);
            }
            add("povray", label, o.runs, summarize_seconds(t), last.image);
        }
    }
    if (plan.cycles_points) {
        const auto points = cycles_points(scene, name, reference, ref_label, o.cycles, p);
        result.points.insert(result.points.end(), points.begin(), points.end());
    }
    mark_pareto(result.points, first);
}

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

// The two --perf scenes as files: complete-colored as committed with its image at 1024x1024,
// and the generated 10^6-triangle, 16-light scene (its mesh as OBJ).
void process_figures(const BenchOptions& o, const PovrayOptions& po, BenchResult& result,
                     Progress& p) {
    const WorkDir dir("bench-scenes");
    nlohmann::json doc =
        nlohmann::json::parse(read_file_bytes(o.scenes_dir / "complete-colored.json"));
    doc["image"]["width"] = 1024;
    doc["image"]["height"] = 1024;
    const auto colored = dir.path() / "complete-colored.json";
    write_text_file(colored, doc.dump(2));
    const Scene mesh = make_bench_scene(1000000, 16, 1024, 1024);
    const std::string mesh_name = scene_name(mesh.source);
    const auto meshed = write_bench_scene_file(mesh, dir.path(), mesh_name);
    for (const auto& [name, file] :
         {std::pair{std::string("complete-colored"), colored}, std::pair{mesh_name, meshed}}) {
        p.step("perf: process to process, " + name);
        result.perf.push_back(process_figure(o, po, name, file));
    }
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
    {
        Scene s = load_scene(o.scenes_dir / "complete-colored.json");
        s.image = {1024, 1024, 1};
        scenes.push_back(s);
        scenes.push_back(make_bench_scene(1000000, 16, 1024, 1024));
    }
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

std::string utc_now_iso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    ::gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::string csv_field(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
    BenchResult result;
    std::vector<Scene> scenes;
    for (const auto& f : list_scenes(o.scenes_dir)) {
        if (::fnmatch(o.scene_glob.c_str(), scene_name(f).c_str(), 0) == 0) {
            scenes.push_back(load_scene(f));
        }
    }
    // The generated tessellation scene: its analytic sphere is swept like any scene, and its
    // meshed spheres are added (harness/bench_tessellation.h).
    if (::fnmatch(o.scene_glob.c_str(), kTessellationSceneName, 0) == 0) {
        scenes.push_back(make_tessellation_scene(0, 160, 120));
    }
    // perf_figures(): 21 items (2 scenes × 2, 2 stages, 4 sizes, 4 meshes, 7 light counts), and
    // each of its two POV-Ray comparisons' extra rounds.
    int steps = 0;
    std::vector<BenchPlan> plans;
    for (const Scene& s : scenes) {
        plans.push_back(plan_bench_scene(s, scene_name(s.source), o.povray, o.blender));
        steps += sweep_steps(s, plans.back(), o);
    }
    if (o.perf) steps += 21 + (o.povray ? 2 * (std::max(1, o.runs) - 1) : 0);
    if (o.perf && o.povray && !o.crosscheck_executable.empty()) steps += 2;  // process to process
    Progress p(steps);
    for (std::size_t i = 0; i < scenes.size(); ++i) sweep_scene(scenes[i], plans[i], o, result, p);
    if (o.perf) perf_figures(o, result, p);
    result.provenance = {utc_now_iso8601(), "",
                         o.threads > 0 ? o.threads : tbb::info::default_concurrency(), o.runs,
                         CROSSCHECK_VERSION};
    return result;
}

void write_bench(const BenchResult& r, const std::filesystem::path& out) {
    std::filesystem::create_directories(out);
    std::ostringstream csv;
    csv << "scene,method,config,reference,runs,median_s,min_s,max_s,rms_error,max_error,pareto,"
           "note\n";
    const BenchProvenance& pv = r.provenance;
    nlohmann::json j = {{"crosscheck_bench", 1},
                        {"provenance",
                         {{"date", pv.date},
                          {"command", pv.command},
                          {"threads", pv.threads},
                          {"runs", pv.runs},
                          {"crosscheck_version", pv.crosscheck_version}}},
                        {"points", nlohmann::json::array()},
                        {"skips", nlohmann::json::array()},
                        {"perf", nlohmann::json::array()}};
    for (const auto& b : r.points) {
        csv << b.scene << "," << b.method << "," << csv_field(b.config) << ","
            << csv_field(b.reference) << "," << b.runs << "," << b.median_seconds << ","
            << b.min_seconds << "," << b.max_seconds << "," << b.rms_error << "," << b.max_error
            << "," << (b.pareto ? 1 : 0) << "," << csv_field(b.note) << "\n";
        j["points"].push_back({{"scene", b.scene},
                               {"method", b.method},
                               {"config", b.config},
                               {"reference", b.reference},
                               {"runs", b.runs},
                               {"median_s", b.median_seconds},
                               {"min_s", b.min_seconds},
                               {"max_s", b.max_seconds},
                               {"rms_error", b.rms_error},
                               {"max_error", b.max_error},
                               {"pareto", b.pareto},
                               {"note", b.note}});
    }
    std::ostringstream skips_csv;
    skips_csv << "scene,method,reason\n";
    for (const auto& k : r.skips) {
        skips_csv << k.scene << "," << k.method << "," << csv_field(k.reason) << "\n";
        j["skips"].push_back({{"scene", k.scene}, {"method", k.method}, {"reason", k.reason}});
    }
    for (const auto& f : r.perf) {
        j["perf"].push_back({{"group", f.group},
                             {"what", f.what},
                             {"engine_s", f.engine_seconds},
                             {"other_s", f.other_seconds},
                             {"ratio", f.ratio},
                             {"note", f.note}});
        std::printf("%-45s %-28s engine %9.4f s  other %9.4f s  ratio %9.3g  %s\n", f.group.c_str(),
                    f.what.c_str(), f.engine_seconds, f.other_seconds, f.ratio, f.note.c_str());
    }
    write_text_file(out / "bench.csv", csv.str());
    write_text_file(out / "bench-skips.csv", skips_csv.str());
    write_text_file(out / "bench.json", j.dump(1) + "\n");

    std::ostringstream h;
    h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crosscheck "
         "bench</title><style>body{font-family:system-ui,sans-serif;margin:1.2em}"
         ".charts{display:flex;flex-wrap:wrap;gap:1em}table{border-collapse:collapse}"
         "td,th{border-bottom:1px solid #ddd;padding:.3em .6em;font-size:.9em;text-align:left}"
         "</style></head><body>\n<h1>crosscheck bench: speed against accuracy</h1>\n"
         "<p>Error (RMS against the scene's converged reference, named on each chart: POV-Ray "
         "supersampled 8x8, else Cycles 8x8, else the engine's own 8x8) against time (median of "
         "the runs: see the runs column of bench.csv; Cycles points are timed over fewer runs, "
         "one Blender process per point, its start-up included), log-log; the grey line is the "
         "Pareto front.</p>\n"
         "<div class=\"charts\">";
    for (const auto& s : bench_chart_scenes(r.points)) {
        h << "<div>" << bench_chart_svg(s, r.points) << "</div>\n";
    }
    h << "</div>\n";
    if (!r.skips.empty()) {
        h << "<h2>Renderers left out</h2>\n<table><tr><th>scene</th><th>method</th><th>reason"
             "</th></tr>\n";
        for (const auto& k : r.skips) {
            h << "<tr><td>" << html_escape(k.scene) << "</td><td>" << html_escape(k.method)
              << "</td><td>" << html_escape(k.reason) << "</td></tr>\n";
        }
        h << "</table>\n";
    }
    if (!r.perf.empty()) {
        h << "<h2>Side by side (crosscheck bench --perf)</h2>\n<table><tr><th>figure</th><th>what"
             "</th><th>engine s</th><th>other s</th><th>ratio</th><th>note</th></tr>\n";
        for (const auto& f : r.perf) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "<td>%.4f</td><td>%.4f</td><td>%.3g</td>",
                          f.engine_seconds, f.other_seconds, f.ratio);
            h << "<tr><td>" << html_escape(f.group) << "</td><td>" << html_escape(f.what) << "</td>"
              << buf << "<td>" << html_escape(f.note) << "</td></tr>\n";
        }
        h << "</table>\n";
    }
    h << "</body></html>\n";
    write_text_file(out / "index.html", h.str());
}

}  // namespace cc
