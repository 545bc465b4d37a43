// The integrator of scenes with global_illumination (scene.h GlobalIllumination): a path tracer
// with next-event estimation, whose bounce count means what Cycles 3.4's max_bounces means
// (blender-3.4-cycles-environment-gi.md §4): with B bounces a path has hits x_0 … x_{B+1};
//   - every hit adds its emission (x_0 as the camera sees it, x_k reached by a BSDF direction);
//   - x_0 … x_B add every light by next-event estimation (point, spot, directional and grid area
//     lights with their shadow rays, rect_area lights with their strata, the environment with one
//     importance sample), each as the local model computes it (engine/integrator.h), since each
//     light's value there is Cycles' reflected radiance (docs/blender-mapping.md §1);
//   - x_0 … x_B continue along a cosine-weighted direction ω (density cos θ/π), the throughput
//     multiplied by π·f_r(ω) = shade(ω, 1)/cos θ (ρd for Lambert); a direction that misses sees
//     the environment (weighted against its importance sample by the power heuristic, as in
//     engine/environment.h) or the background.
// No Russian roulette: every path runs to its last bounce (Cycles with min_light_bounces ≥
// max_bounces). Each camera ray traces `samples` paths, their numbers from a hash of (seed, ray,
// path, hit): deterministic and independent of the thread count.
#pragma once

#include <optional>
#include <vector>

#include "engine/embree_scene.h"
#include "engine/environment.h"
#include "engine/integrator.h"
#include "engine/lights.h"
#include "engine/ray_counts.h"
#include "scene/scene.h"

namespace cc {

class PathTracer {
  public:
    PathTracer(const Scene& scene, const EmbreeScene& geometry, const RenderOptions& options);

    // The mean of `samples` paths from a camera ray.
    Rgb trace_primary(const Ray& ray, RayCounts& counts) const;

  private:
    Rgb path(const Ray& camera_ray, std::uint64_t key, RayCounts& counts) const;
    // Every light's next-event estimate at a hit (not the emission).
    Rgb next_event(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                   std::uint64_t key, RayCounts& counts) const;
    bool blocked(const SurfaceHit& from, const Vec3& direction, double distance,
                 RayCounts& counts) const;

    struct PreparedLight {
        const Light* light;
        std::vector<ShadowSample> area_samples;  // grid area lights only
    };

    const Scene& scene_;
    const EmbreeScene& geometry_;
    unsigned terms_;
    GlobalIllumination gi_;
    std::vector<PreparedLight> lights_;
    std::optional<EnvironmentLight> environment_;
    Rgb background_;
};

}  // namespace cc
