// render() and its three integrators, named for their method, each scene taking one:
//   local (LocalTracer, integrator.cpp): the lecture's local model with POV-Ray's rules where it
//     has one, and perfect mirrors traced recursively, in packets of 16 primary rays:
//       I = ρa·Ia + Σ_l V_l(x)·(ρd·⟨N·L⟩ + highlight)·I_l + ρm·I(reflected ray)
//     linear and unclamped; only the terms a material has are evaluated;
//   Whitted (WhittedTracer, engine/transparency.h): scenes with transmission or Fresnel mirrors;
//   path (PathTracer, engine/path_tracer.h): scenes with global illumination.
// Each keeps only its recursion: what a light adds at a hit is the direct-lighting module's
// (engine/direct_lighting.h), from the lights' one interface (engine/lights/light.h).
#pragma once

#include "engine/render_options.h"
#include "engine/shading.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// options.fault as it acts on `scene`, which render() applies: none where the fault scales a
// term of a light the scene does not have (by name; Environment::kLightName for the
// environment), so that such a scene renders by the code, and to the bits, of no fault (the
// packet integrator's plain materials among them). Every other fault as it is.
FaultInjection fault_in(const Scene& scene, const FaultInjection& fault);

// The most POV-Ray's last-occluder cache can take from each pixel of render()'s image
// (engine/shadow_ambiguity.h): for every shadow sample j of light l the cache may block,
//   w_j·(ρd·⟨N·L⟩ + highlight)·I_l
// (w_j = 1 for a single-ray light, the hierarchical weight for a grid area light), carried
// through mirror reflections by ρm and averaged over the pixel's samples as render() averages.
// The visibility is linear in the samples' verdicts (full subdivision, engine/lights/grid_area.h),
// so POV-Ray's pixel lies within [I − bound, I] up to float rounding. Zero where nothing can be
// blocked, for sampled rect area lights (never a POV-Ray reference), and for scenes with
// transparency, whose integrator does not compute it: none of their pixels can be explained by it.
Image shadow_cache_bound(const Scene& scene, const RenderOptions& options = {});

}  // namespace cc
