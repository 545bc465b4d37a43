#include "harness/bench/cycles.h"

#include <cstdio>

#include "harness/bench/measure.h"
#include "harness/common/progress.h"
#include "harness/references/povray_renderer.h"  // box_filter

namespace cc {

Image cycles_converged(const Scene& scene, const CyclesSweep& sweep) {
    constexpr int kN = 8;
    Scene big = scene;
    big.image.width *= kN;
    big.image.height *= kN;
    BlenderExportOptions e;
    e.samples = scene.environment || scene.global_illumination ? sweep.converged_monte_carlo_spp
                : has_sampled_lights(scene)                    ? sweep.converged_sampled_spp
                                                               : 1;
    e.seed = 1;
    return box_filter(render_cycles_image(big, e, sweep.blender).image, kN);
}

std::vector<BenchPoint> cycles_points(const Scene& scene, const std::string& name,
                                      const Image& reference, const std::string& reference_label,
                                      const CyclesSweep& sweep, Progress& progress,
                                      const PointJudge& judge) {
    std::vector<BenchPoint> points;
    for (const int samples : sweep.samples) {
        const std::string config = std::to_string(samples) + " samples, box 1 px";
        progress.step(name + ": cycles " + config);
        BlenderExportOptions e;
        e.samples = samples;
        e.seed = 1;
        e.filter = BlenderPixelFilter::kBox;
        e.filter_width = 1.0;
        std::vector<double> seconds;
        CyclesImage last;
        for (int r = 0; r < sweep.runs; ++r) {
            last = render_cycles_image(scene, e, sweep.blender);
            seconds.push_back(last.seconds);
        }
        const std::string runs = " (" + std::to_string(last.blender_runs) + " Blender run" +
                                 (last.blender_runs == 1 ? "" : "s") + ")";
        BenchPoint b = measured_point(name, "cycles", config + runs, reference_label, sweep.runs,
                                      summarize_seconds(seconds), last.image, reference);
        char note[160];
        std::snprintf(note, sizeof note,
                      "wall time of one Blender process rendering every light, its start-up "
                      "included; its own frame times (last run, summed over the lights) %.3g s",
                      last.frame_seconds);
        b.note = note;
        b.frame_seconds = last.frame_seconds;
        if (judge) judge(b, last.image);
        points.push_back(b);
    }
    return points;
}

}  // namespace cc
