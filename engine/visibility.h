// The visibility policies of the direct-lighting module (engine/direct_lighting.h): what an
// integrator's shadow rays see of a light's arrival at a hit.
//   RayVisibility    the image: the weight of the shadow samples no object blocks, one ray each
//   CacheBlockable   shadow_cache_bound's terms (engine/integrator.h): the weight of the samples
//                    POV-Ray's last-occluder cache may block (engine/shadow_ambiguity.h)
//   PacketVisibility RayVisibility's rays for a packet's 16 hits at once, as Embree packets (the
//                    local integrator's primary rays, engine/integrator.cpp)
// The transparency integrator filters RayVisibility's rays through the transparent surfaces they
// cross (engine/transparency.h). A light without shadow samples sends one ray along its arrival, of
// weight 1; a grid area light one ray to each sub-light, of its weight (engine/lights/light.h).
#pragma once

#include <array>
#include <optional>
#include <span>

#include "engine/embree_scene.h"
#include "engine/lights/arrival.h"
#include "engine/packet_observer.h"
#include "engine/ray_counts.h"
#include "engine/shadow_ambiguity.h"
#include "engine/shadow_packet.h"

namespace cc {

// Σ w_j over the samples j whose ray from p satisfies passes(direction, distance); without
// samples, 1 or 0 for the ray along the arrival.
template <typename Passes>
double weighted_visibility(const Vec3& p, const LightArrival& a,
                           std::span<const ShadowSample> samples, const Passes& passes) {
    if (samples.empty()) return passes(a.to_light, a.distance) ? 1 : 0;
    double v = 0;
    for (const ShadowSample& s : samples) {
        const Vec3 to = s.position - p;
        const double d = length(to);
        if (d > 0 && passes(to / d, d)) v += s.weight;
    }
    return v;
}

// One shadow ray from the hit towards a light at `distance`, counted in counts.shadow.
inline bool shadow_ray_blocked(const EmbreeScene& geometry, const SurfaceHit& from,
                               const Vec3& direction, double distance, RayCounts& counts) {
    ++counts.shadow;
    const RayInterval range = shadow_interval(from.point, distance);
    return geometry.occluded({from.point, direction}, range.t_min, range.t_max, from.object);
}

struct RayVisibility {
    // The image's terms: ambient, background, the environment, faults and the sampled lights.
    static constexpr bool kImage = true;
    static double seen(const EmbreeScene& geometry, const SurfaceHit& from, const LightArrival& a,
                       std::span<const ShadowSample> samples, RayCounts& counts) {
        return weighted_visibility(from.point, a, samples, [&](const Vec3& L, double d) {
            return !shadow_ray_blocked(geometry, from, L, d, counts);
        });
    }
};

struct CacheBlockable {
    // Only the shadowed lights' lit terms: POV-Ray's cache takes nothing else, and never a
    // sampled light's (no POV-Ray reference has one).
    static constexpr bool kImage = false;
    static double seen(const EmbreeScene& geometry, const SurfaceHit& from, const LightArrival& a,
                       std::span<const ShadowSample> samples, RayCounts&) {
        return weighted_visibility(from.point, a, samples, [&](const Vec3& L, double d) {
            return cache_may_block(geometry, from.point, L, d, from.object);
        });
    }
};

// RayVisibility::seen for every lane of a packet of hits: the same rays, tolerances and weights,
// traced 16 at a time (EmbreeScene::occluded16) from origins prepared once for every light's
// shadow packets (EmbreeScene::set_shadow_origins), so each lane's visibility is seen's to the
// bit. One per thread, reused from packet to packet.
class PacketVisibility {
  public:
    using Hits = std::array<std::optional<SurfaceHit>, 16>;

    // The packet's hits, lanes [0, count): where the shadow rays of its lights start until the
    // next call. Shown to `observer` (may be null).
    void set_origins(const EmbreeScene& geometry, const Hits& hits, int count,
                     PacketObserver* observer);

    // A light's visibility, with its arrival `arrival` at each lane's hit and its shadow samples,
    // into vis[k] for each lane k < count it reaches on the front side of normals[k] (the lanes
    // whose shading asks for it, DirectLighting::arrival_light's test); the other lanes keep
    // vis[k]. Its shadow rays counted in counts.shadow and each packet shown to `observer`.
    void seen(const EmbreeScene& geometry, const Hits& hits, const std::array<Vec3, 16>& normals,
              int count, const ArrivalLanes& arrival, std::span<const ShadowSample> samples,
              double* vis, RayCounts& counts, PacketObserver* observer);

  private:
    ShadowOrigins origins_;
    ShadowPacket packet_;
    ShadowTargets targets_;
    std::array<bool, 16> blocked_{};
};

}  // namespace cc
