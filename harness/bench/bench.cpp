#include "harness/bench/bench.h"

#include <fnmatch.h>
#include <tbb/info.h>

#include <ctime>

#include "harness/bench/perf.h"
#include "harness/bench/plan.h"
#include "harness/bench/sweep.h"
#include "harness/common/generated_scenes.h"
#include "harness/common/progress.h"
#include "harness/references/suite.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

std::string utc_now_iso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    ::gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

}  // namespace

std::vector<PerfFigure> choice_figures(const std::vector<BenchChoice>& choices) {
    std::vector<PerfFigure> rows;
    for (const BenchChoice& c : choices) {
        PerfFigure f;
        f.group = kChoiceGroup;
        f.what = c.scene;
        f.engine_seconds = c.cheapest_seconds;
        f.other_seconds = c.stated_seconds;
        f.ratio = c.factor;
        f.note = c.summary();
        rows.push_back(f);
    }
    return rows;
}

BenchResult run_bench(const BenchOptions& o) {
    BenchResult result;
    std::vector<Scene> scenes;
    for (const auto& f : list_scenes(o.scenes_dir)) {
        if (::fnmatch(o.scene_glob.c_str(), scene_name(f).c_str(), 0) == 0) {
            scenes.push_back(load_scene(f));
        }
    }
    // The generated tessellation scene: its analytic sphere is swept like any scene, and its
    // meshed spheres are added (harness/bench/tessellation.h).
    if (::fnmatch(o.scene_glob.c_str(), kTessellationSceneName, 0) == 0) {
        scenes.push_back(make_tessellation_scene(0, 160, 120));
    }
    int steps = 0;
    std::vector<BenchPlan> plans;
    for (const Scene& s : scenes) {
        plans.push_back(plan_bench_scene(s, scene_name(s.source), o.povray, o.blender));
        steps += sweep_steps(s, plans.back(), o);
    }
    if (o.perf) steps += perf_steps(o);
    Progress p(steps);
    for (std::size_t i = 0; i < scenes.size(); ++i) sweep_scene(scenes[i], plans[i], o, result, p);
    if (o.perf) {
        perf_figures(o, result, p);
        const auto rows = choice_figures(result.choices);
        result.perf.insert(result.perf.end(), rows.begin(), rows.end());
    }
    result.provenance = {utc_now_iso8601(), "",
                         o.threads > 0 ? o.threads : tbb::info::default_concurrency(), o.runs,
                         CROSSCHECK_VERSION};
    return result;
}

}  // namespace cc
