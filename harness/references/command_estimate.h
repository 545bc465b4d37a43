// A renderer under test against a statistical reference (a sampled Cycles render,
// harness/compare/statistical.h): the estimate its z-test is given, and the test's statement.
//
// With {seed} in its command, the renderer is run `runs` times with seeds 1..runs and its
// estimate is the mean and variance of the mean of those images, as for the engine's seeded runs.
// Without {seed} it gives one image, taken as one draw with the per-pixel variance of one of the
// reference's runs (one_draw_estimate): an assumption the row and `check` state.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/compare/statistical.h"
#include "harness/references/command_renderer.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct CommandEstimate {
    MeanVariance estimate;
    int runs = 1;  // images the renderer made for it
    bool seeded = false;
    std::string test;  // the z-test and what it assumes, one sentence
};

// The reference's side that an estimate needs: its variance of the mean and its runs.
struct SampledReference {
    Image variance;
    int runs = 1;
};

// `first`, when given, is the renderer's image of the scene with seed 1, already made.
// Throws as render_with_command does.
CommandEstimate estimate_with_command(const CommandRenderer& renderer,
                                      const std::filesystem::path& scene_file, int width,
                                      int height, const SampledReference& reference,
                                      const std::optional<Image>& first = std::nullopt);

// The same for scene models (attribution's variants), each written as a scene file.
std::vector<CommandEstimate> estimate_scenes_with_command(
    const CommandRenderer& renderer, const std::vector<const Scene*>& scenes,
    const std::vector<SampledReference>& references);

// The statement of the test an estimate of `runs` images takes, for `reference_runs`.
std::string command_estimate_test(bool seeded, int runs, int reference_runs);

}  // namespace cc
