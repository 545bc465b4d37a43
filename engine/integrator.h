// Whitted-style local illumination (the lecture's model, with POV-Ray's rules where it has one):
//   I = ρa·Ia + Σ_l V_l(x)·(ρd·⟨N·L⟩ + highlight)·I_l + ρm·I(reflected ray)
// linear and unclamped. Only the terms a material has are evaluated.
#pragma once

#include "engine/render_options.h"
#include "engine/shading.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The most POV-Ray's last-occluder cache can take from each pixel of render()'s image
// (engine/shadow_ambiguity.h): for every shadow sample j of light l the cache may block,
//   w_j·(ρd·⟨N·L⟩ + highlight)·I_l
// (w_j = 1 for a single-ray light, the hierarchical weight for a grid area light), carried
// through mirror reflections by ρm and averaged over the pixel's samples as render() averages.
// The visibility is linear in the samples' verdicts (full subdivision, lights.h), so POV-Ray's
// pixel lies within [I − bound, I] up to float rounding. Zero where nothing can be blocked, for
// sampled rect area lights (never a POV-Ray reference), and for scenes with transparency, whose
// integrator does not compute it: none of their pixels can be explained by it.
Image shadow_cache_bound(const Scene& scene, const RenderOptions& options = {});

}  // namespace cc
