#include "engine/shadow_ambiguity.h"

#include <cmath>

namespace cc {

bool cache_may_block(const EmbreeScene& geometry, const Vec3& point, const Vec3& direction,
                     double distance, int from_object) {
    const RayInterval documented = shadow_interval(point, distance);
    const Ray ray{point, direction};
    if (geometry.occluded(ray, documented.t_min, documented.t_max, from_object)) return false;
    // Every object, the ray's own included: the cached test does not skip the surface the ray
    // starts on, and at t ≥ 1e-4 its own root at t = 0 is never met.
    if (geometry.occluded(ray, kMinHitDistance, documented.t_min, -1)) return true;
    return std::isfinite(distance) && geometry.occluded(ray, documented.t_max, distance, -1);
}

}  // namespace cc
