#include "harness/references/command_estimate.h"

#include <stdexcept>

#include "harness/process/work_dir.h"

namespace cc {

std::string command_estimate_test(bool seeded, int runs, int reference_runs) {
    const std::string r = std::to_string(reference_runs);
    if (seeded) {
        return "statistical z-test (harness/compare/statistical.h): the mean and variance of " +
               std::to_string(runs) + " runs of the renderer under test ({seed} = 1.." +
               std::to_string(runs) + ") against the reference's " + r + " runs";
    }
    return "statistical z-test (harness/compare/statistical.h) of one image (the command has no "
           "{seed}), assuming it is one draw with the per-pixel variance of one of the "
           "reference's " +
           r + " runs (" + r + " x the variance of its mean)";
}

CommandEstimate estimate_with_command(const CommandRenderer& renderer,
                                      const std::filesystem::path& scene_file, int width,
                                      int height, const SampledReference& reference,
                                      const std::optional<Image>& first) {
    CommandEstimate e;
    e.seeded = renderer.seeded() && renderer.runs > 1;
    std::vector<Image> images;
    images.push_back(first ? *first : render_with_command(renderer, scene_file, width, height, 1));
    if (e.seeded) {
        for (int seed = 2; seed <= renderer.runs; ++seed) {
            images.push_back(render_with_command(renderer, scene_file, width, height, seed));
        }
        e.estimate = mean_and_variance(images);
    } else {
        e.estimate = one_draw_estimate(images.front(), reference.variance, reference.runs);
    }
    e.runs = static_cast<int>(images.size());
    e.test = command_estimate_test(e.seeded, e.runs, reference.runs);
    return e;
}

std::vector<CommandEstimate> estimate_scenes_with_command(
    const CommandRenderer& renderer, const std::vector<const Scene*>& scenes,
    const std::vector<SampledReference>& references) {
    if (references.size() != scenes.size()) {
        throw std::invalid_argument("estimate_scenes_with_command: one reference a scene");
    }
    const WorkDir dir("renderer-under-test-scenes");
    std::vector<CommandEstimate> out;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const auto file = write_variant_scene(*scenes[i], dir.path(), i);
        out.push_back(estimate_with_command(renderer, file, scenes[i]->image.width,
                                            scenes[i]->image.height, references[i]));
    }
    return out;
}

}  // namespace cc
