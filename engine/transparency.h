// The integrator of scenes with transmission or Fresnel mirrors (scene.h uses_transparency):
// POV-Ray 3.7's recursive ray tracer for transparent surfaces, in double precision
// (docs/povray-facts.md §7–§12, cited as "facts"; POV-Ray backend/render/trace.cpp). Every other
// scene is rendered by the packet integrator of integrator.cpp, unchanged.
//
// A packet of camera rays is traced level by level (engine/transparency_packet.cpp): the rays of
// one depth of every sample's tree, reflected and transmitted alike, go to Embree 16 at a time,
// and so do the shadow rays of their hits, segment by segment through the transparent surfaces
// they cross; each sample's colour is then summed from its leaves up, in the order the recursion
// sums it. Each ray does the arithmetic of the recursive tracer, in the same order, so the two
// give the same bits; the recursion stays for a packet whose trees outgrow the packet's store or
// reach a limit below, and it raises the limit's error.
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

struct WhittedPacket;  // engine/transparency_packet.cpp

// The most secondary and shadow rays one camera sample may trace: 2^20. Past it the render stops
// with a SceneError naming max_trace_level (docs/scene-format.md, "Cost bound"): a tree of
// reflected and transmitted rays doubles at every level, and the load-time estimate
// (scene/ray_budget.h) counts one secondary ray per level.
inline constexpr std::uint64_t kMaxRaysPerCameraSample = std::uint64_t{1} << 20;
// The deepest nesting of one camera sample's rays: 1000 (about 1 MB of stack; a render thread has
// 4 MB or more).
inline constexpr int kMaxRayDepth = 1000;

// The most camera, reflected and transmitted rays a packet's trees may hold: 2^16 (about 13 MB a
// thread). A packet whose trees outgrow it is traced again by the recursion, whose stack holds one
// path of each tree at a time.
inline constexpr int kMaxPacketRays = 1 << 16;

// Whitted's method: every hit spawns its reflected and transmitted rays recursively, and its
// shadow rays through the transparent surfaces they cross.
class WhittedTracer {
  public:
    // Throws std::invalid_argument for area lights, which it does not model.
    WhittedTracer(const Scene& scene, const EmbreeScene& geometry, const RenderOptions& options);

    // A camera ray: it starts inside the interiors of the objects that contain its origin.
    Rgb trace_primary(const Ray& ray, RayCounts& counts) const;

    // Up to 16 camera rays traced together, level by level: out[k] is trace_primary(rays[k]),
    // to the bit, and `counts` gain the same rays.
    void trace_packet(const Ray* rays, int count, Rgb* out, RayCounts& counts) const;

  private:
    // The packet's trees, traced breadth first into `packet`; false where a tree outgrew the
    // store or reached a limit (then nothing of it counts, and the recursion traces it again).
    bool trace_trees(const Ray* rays, int count, WhittedPacket& packet) const;
    // One level's hits: their lights through the shadow rays, then their secondary rays.
    bool shade_level(WhittedPacket& packet) const;
    bool trace_shadow_chains(WhittedPacket& packet) const;
    void spawn(WhittedPacket& packet, int node) const;
    // The interiors containing a camera ray's origin.
    void camera_interiors(const Vec3& origin, InteriorList& inside) const;
    // A number no other tracer of the process has: a thread's packet store outlives the scene it
    // traced, so what it keeps of a scene (the camera's interiors) is keyed by it, not by the
    // tracer's address, which a later tracer may reuse.
    static std::uint64_t next_instance();
    std::uint64_t instance_ = next_instance();
    bool within_budget(const RayCounts& sample) const {
        return sample.shadow + sample.reflection + sample.transmitted <= kMaxRaysPerCameraSample;
    }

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
    // The surface's reflectance, c = −D·N: its mirror, or Fresnel's (facts §9); may be none.
    std::optional<Rgb> reflectance(const Material& m, const InteriorList& inside, int object,
                                   double c) const;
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
