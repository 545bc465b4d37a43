// The integrator of scenes with transmission or Fresnel mirrors (scene.h uses_transparency):
// POV-Ray 3.7's recursive ray tracer for transparent surfaces, one ray at a time, in double
// precision (docs/povray-facts.md §7–§12, cited as "facts"; POV-Ray backend/render/trace.cpp).
// Every other scene is rendered by the packet integrator of integrator.cpp, unchanged.
//
// At a hit, with att = 1 − f − t and filCol = P·f + t (facts §7, ComputeLightedTexture):
//   C = att·ρa·Ia + Σ_l (att·ρd·⟨N·L⟩ + highlight)·S_l      S_l: the light through every
//                                                          surface its shadow ray crosses (§4)
//     + fade·filCol·T                                      T: the transmitted ray (§2, §5)
//     + refl·R                                             R: the reflected ray, skipped after
//                                                          total internal reflection (§2, §3)
// adc_bailout is 0 (the exporter writes it): no ray is cut by its weight.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/direct_lighting.h"
#include "engine/embree_scene.h"
#include "engine/ray_counts.h"
#include "engine/render_options.h"
#include "engine/transparency_rules.h"
#include "scene/scene.h"

namespace cc {

// The most secondary and shadow rays one camera sample may trace: 2^20. Past it the render stops
// with a SceneError naming max_trace_level (docs/scene-format.md, "Cost bound"): a tree of
// reflected and transmitted rays doubles at every level, and the load-time estimate
// (scene/ray_budget.h) counts one secondary ray per level.
inline constexpr std::uint64_t kMaxRaysPerCameraSample = std::uint64_t{1} << 20;
// The deepest nesting of one camera sample's rays: 1000 (about 1 MB of stack; a render thread has
// 4 MB or more).
inline constexpr int kMaxRayDepth = 1000;

// Whitted's method: every hit spawns its reflected and transmitted rays recursively, and its
// shadow rays through the transparent surfaces they cross.
class WhittedTracer {
  public:
    // Throws std::invalid_argument for area lights, which it does not model.
    WhittedTracer(const Scene& scene, const EmbreeScene& geometry, const RenderOptions& options);

    // A camera ray: it starts inside the interiors of the objects that contain its origin.
    Rgb trace_primary(const Ray& ray, RayCounts& counts) const;

  private:
    // POV-Ray's TraceRay (facts §12): black once `level` reaches max_trace_level; a hit is
    // shaded at level + 1, or at `level` for a continued (eta = 1) ray. `depth` counts the
    // nested rays of the camera sample whatever their level; `counts` are the sample's own.
    Rgb trace(const Ray& ray, int level, bool continued, const InteriorList& inside,
              RayCounts& counts, int depth) const;
    Rgb shade(const SurfaceHit& hit, const Vec3& D, int level, const InteriorList& inside,
              RayCounts& counts, int depth) const;
    // Light `intensity` after the shadow ray from p towards the light (facts §10).
    Rgb filtered_light(Rgb intensity, const Vec3& p, const Vec3& L, double distance,
                       const InteriorList& inside, RayCounts& counts) const;
    // Throws SceneError once `sample` is over kMaxRaysPerCameraSample.
    void require_within_budget(const RayCounts& sample) const;
    double ior(int object) const;
    const std::optional<InteriorFade>& fade(int object) const;

    const Scene& scene_;
    const EmbreeScene& geometry_;
    unsigned terms_;
    DirectLighting lighting_;
    std::vector<ActiveLight> lights_;
    std::optional<Rgb> ambient_light_;
    Rgb background_;
    // Per material, its ambient and diffuse already multiplied by att (facts §7).
    std::vector<Material> lit_;
};

}  // namespace cc
