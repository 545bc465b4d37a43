#include "harness/bench/process_timing.h"

#include <algorithm>
#include <vector>

#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "image/image_io.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

struct EngineProcess {
    double seconds = 0;
    Image image;
    std::string command;
};

EngineProcess run_engine_process(const std::filesystem::path& crosscheck,
                                 const std::filesystem::path& scene_file, int threads) {
    const WorkDir dir("bench-render");
    ProcessSpec spec;
    spec.argv = {crosscheck.string(), "render", std::filesystem::absolute(scene_file).string(),
                 "-o", (dir.path() / "out.exr").string()};
    if (threads > 0) spec.argv.insert(spec.argv.end(), {"--threads", std::to_string(threads)});
    spec.working_directory = dir.path();
    spec.env = {{"HOME", dir.path().string()}};
    spec.writable_only_under = dir.path();
    const ProcessResult r = run_process(spec);
    if (!r.ok()) throw std::runtime_error("crosscheck render " + r.describe());
    return {r.seconds, read_image(dir.path() / "out.exr"), shell_quote(spec.argv)};
}

}  // namespace

ProcessPair process_to_process(const std::filesystem::path& crosscheck,
                               const std::filesystem::path& scene_file, const PovrayOptions& po,
                               int threads, int runs) {
    const Scene scene = load_scene(scene_file);
    const int w = scene.image.width, h = scene.image.height;
    // The untimed pair: POV-Ray's light scale k (its pre-pass), and both sides' files in cache.
    const double k = render_povray_image(scene, w, h, {}, po).k;
    (void)run_engine_process(crosscheck, scene_file, threads);
    std::vector<double> pov_seconds, engine_seconds, ratios;
    ProcessPair pair;
    for (int r = 0; r < std::max(1, runs); ++r) {
        const PovrayImage pov = render_povray_image(scene, w, h, {}, po, k);
        const EngineProcess engine = run_engine_process(crosscheck, scene_file, threads);
        pov_seconds.push_back(pov.seconds);
        engine_seconds.push_back(engine.seconds);
        ratios.push_back(pov.seconds / engine.seconds);
        if (r == 0) {
            (void)rms_error(engine.image, pov.image, &pair.max_error);
            pair.engine_command = engine.command;
            pair.povray_command = pov.command;
        }
    }
    pair.engine = summarize_seconds(engine_seconds);
    pair.povray = summarize_seconds(pov_seconds);
    pair.ratio = summarize_seconds(ratios);
    pair.pairs = static_cast<int>(ratios.size());
    return pair;
}

}  // namespace cc
