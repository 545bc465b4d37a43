#include "harness/bench/tessellation.h"

#include "engine/integrator.h"
#include "harness/bench/measure.h"
#include "harness/common/generated_scenes.h"
#include "harness/common/progress.h"

namespace cc {

std::vector<BenchPoint> tessellation_points(int width, int height, const Image& reference,
                                            const std::string& reference_label,
                                            const TessellationSweep& sweep, Progress& progress) {
    std::vector<BenchPoint> points;
    for (const int segments : sweep.segments) {
        const Scene scene = make_tessellation_scene(segments, width, height);
        const std::size_t triangles =
            std::get<TriangleMesh>(scene.objects[0].shape).triangles.size();
        for (const int spp : sweep.spp) {
            const std::string config = "uv " + std::to_string(segments) + "x" +
                                       std::to_string(segments / 2) + " (" +
                                       std::to_string(triangles) + " triangles), spp " +
                                       std::to_string(spp) + "x" + std::to_string(spp);
            progress.step(std::string(kTessellationSceneName) + ": engine " + config);
            RenderOptions ro;
            ro.supersampling = spp;
            ro.threads = sweep.threads;
            Image image;
            const Timing t = time_runs(sweep.runs, [&] { image = render(scene, ro); });
            points.push_back(measured_point(kTessellationSceneName, "engine-tessellation", config,
                                            reference_label, sweep.runs, t, image, reference));
        }
    }
    return points;
}

}  // namespace cc
