#include "harness/bench/plan.h"

#include "exporters/blender/blender_exporter.h"
#include "exporters/povray/povray_exporter.h"

namespace cc {
namespace {

// True when `method` can run: enabled and its exporter accepts the scene; else the reason is
// recorded in skips.
template <typename Export>
bool usable(const std::string& scene, const std::string& method, bool enabled,
            const std::string& exporter, const std::string& flag, Export&& export_scene,
            std::vector<BenchSkip>& skips) {
    if (!enabled) {
        skips.push_back({scene, method, "switched off (" + flag + ")"});
        return false;
    }
    try {
        export_scene();
        return true;
    } catch (const UnsupportedFeature& e) {
        skips.push_back({scene, method, exporter + " exporter refuses: " + e.what()});
        return false;
    }
}

}  // namespace

std::string reference_label(BenchReference reference) {
    switch (reference) {
        case BenchReference::kPovray:
            return "POV-Ray 8x8";
        case BenchReference::kCycles:
            return "Cycles 8x8";
        case BenchReference::kEngine:
            break;
    }
    return "engine 8x8 (self-convergence)";
}

BenchPlan plan_bench_scene(const Scene& scene, const std::string& name, bool povray, bool blender) {
    BenchPlan plan;
    plan.povray_points = usable(
        name, "povray", povray, "POV-Ray", "--no-povray", [&] { (void)export_povray(scene); },
        plan.skips);
    plan.cycles_points = usable(
        name, "cycles", blender, "Blender", "--no-blender", [&] { (void)export_blender(scene); },
        plan.skips);
    plan.reference = plan.povray_points   ? BenchReference::kPovray
                     : plan.cycles_points ? BenchReference::kCycles
                                          : BenchReference::kEngine;
    return plan;
}

}  // namespace cc
