// One comparison of the engine with a reference, under the scene's stated tolerance:
//   fail = fail_steps × the reference's encoding step, per channel;
//   hard_fail = hard_fail × the reference's maximum;
//   warn at half the fail threshold, with the same percentage.
#pragma once

#include "harness/compare/compare.h"
#include "harness/store/reference_store.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct SceneCheck {
    CompareThresholds thresholds;
    CompareResult result;
    double reference_max = 0;
    double encoding_step = 0;
};

// Throws std::runtime_error if the scene states no tolerance or the reference has no step.
CompareThresholds thresholds_for(const Tolerance& tolerance, const Reference& reference);

SceneCheck check_against(const Scene& scene, const Image& engine, const Reference& reference);

}  // namespace cc
