// One comparison of the engine with a reference, under the scene's stated tolerance:
//   fail = fail_steps × the reference's encoding step, per channel;
//   hard_fail = hard_fail × the reference's maximum;
//   warn at half the fail threshold, with the same percentage.
// Pixels over the fail threshold that a computed bound explains (harness/compare/explained.h)
// are counted apart and judged no further.
#pragma once

#include <functional>

#include "engine/integrator.h"
#include "harness/compare/compare.h"
#include "harness/compare/explained.h"
#include "harness/store/reference_store.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct SceneCheck {
    CompareThresholds thresholds;
    CompareResult result;  // of the pixels not explained
    Explained explained;
    double reference_max = 0;
    double encoding_step = 0;
};

// Throws std::runtime_error if the scene states no tolerance or the reference has no step.
CompareThresholds thresholds_for(const Tolerance& tolerance, const Reference& reference);

// The bound of what the reference may differ by for a computed reason (explained.h); asked for
// only when some pixel fails the threshold.
using DifferenceBound = std::function<ComputedBound()>;

// The bound a renderer's references carry for the engine's model: for POV-Ray, what its
// last-occluder shadow cache may take away (shadow_cache_bound); none for the others.
DifferenceBound known_bound(const Scene& scene, const std::string& renderer,
                            const RenderOptions& engine = {});

// The engine's image, or any renderer's image of the scene, against the reference.
SceneCheck check_against(const Scene& scene, const Image& engine, const Reference& reference,
                         const DifferenceBound& bound = {});

}  // namespace cc
