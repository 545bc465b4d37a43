// Error attribution: which shading term and which light carry a difference between the engine
// and a reference. Both are re-rendered one light at a time and one term at a time; the local
// model is linear in the lights and a sum of its terms, so the parts' differences add up to the
// whole difference (the lecture's linearity, I(a + b) = I(a) + I(b)).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/integrator.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct Share {
    // "light 'key'", "ambient", "background", "diffuse", "highlight" (Phong and Blinn–Phong
    // highlights, glossy and measured lobes: kTermHighlight), "mirror"
    std::string part;
    // Fraction, over the parts of its kind, of Σ max(0, |engine − reference| − noise): the
    // reference's encoding noise is no one's share.
    double share = 0;
    double max_error = 0;
    // The scale that fits the reference's part onto the renderer's, s = Σ t·r / Σ r² (least
    // squares over every pixel and channel), and the fraction of the difference it explains,
    // 1 − Σ (t − s·r)² / Σ (t − r)²: a part off by a constant factor has explains ≈ 1.
    double factor = 1;
    double factor_explains = 0;
};

struct Attribution {
    std::vector<Share> by_light;  // each light, plus "ambient" and "background" where used
    std::vector<Share> by_term;   // ambient, diffuse, highlight, mirror, background where used
    // "highlight of light 'blue' (93% of the difference by term, 97% by light)"; a term that
    // belongs to no light is named alone: "mirror (80% of the difference by term)".
    std::string summary() const;
};

// "mirror": what the mirrors add, whichever light's (or the ambient's) light they reflect.
bool belongs_to_no_light(const std::string& term);

// Renders the variant scenes, in order, in one call: with the reference renderer (one Blender
// process for all; POV-Ray processes in parallel), or with the renderer under test.
using VariantRender = std::function<std::vector<Image>(const std::vector<const Scene*>&)>;
using ReferenceRender = VariantRender;

// How many variant scenes attribution renders for `scene`: one a light, one for each of ambient
// and background by light and by term, one for each of diffuse and highlight, two for mirrors
// (with and without): at most the number of lights + 8.
std::size_t attribution_runs(const Scene& scene);

// `under_test` renders the variants as the renderer under test does; `noise` is the per-channel
// difference attributed to no one (a step of the reference's encoding).
Attribution attribute(const Scene& scene, const VariantRender& under_test,
                      const ReferenceRender& reference, double noise);

// The engine under test, with these options (a deliberate fault included).
Attribution attribute(const Scene& scene, const RenderOptions& engine,
                      const ReferenceRender& reference, double noise);

}  // namespace cc
