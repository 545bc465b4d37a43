// Attribution of a failing comparison with a sampled reference (harness/compare/statistical.h):
// each single-light and single-term variant (harness/attribution/variants.h) is z-tested, the
// renderer's estimate against the reference renderer's, and the part whose variant has the
// largest global |z| is the one that carries the failure. Shadow toggles, the mirror and the
// transmission are differences of variants: not attributed here (no sampled scene has mirrors or
// transmission; Cycles refuses both in the suite's model).
#pragma once

#include <functional>
#include <vector>

#include "harness/attribution/attribution.h"
#include "harness/compare/statistical.h"
#include "scene/scene.h"

namespace cc {

// The means and the variances of the means of variant scenes, in order, in one call.
using SampledRender = std::function<std::vector<MeanVariance>(const std::vector<const Scene*>&)>;

// The variants each renderer is given: the single-light and single-term ones, each distinct
// scene once (a variant that is the scene itself, as for a single light of diffuse materials, is
// one of them). `under_test` and `reference` are called once each with this list.
std::vector<const Scene*> sampled_variants(const AttributionVariants& variants);

Attribution attribute_statistically(const Scene& scene, const SampledRender& under_test,
                                    const SampledRender& reference);

// Whether two scenes are the same model (their scene files would be the same).
bool same_scene(const Scene& a, const Scene& b);

}  // namespace cc
