// Where POV-Ray's shadow test is not a function of the scene alone (docs/povray-facts.md
// §5.3): each thread caches the last opaque object that blocked a light, and tests it first with
// only 1e-4 ≤ t < d_light instead of the documented ε < t < d_light − ε (ε = 1e-3). Whether
// that object is in the cache depends on which ray the thread traced before, so a shadow ray that
// the documented rule leaves unblocked may be blocked in POV-Ray exactly when some opaque object
// crosses it within t ∈ [1e-4, ε] or t ∈ [d_light − ε, d_light). It never unblocks a ray: a miss
// in the cache falls back to the documented test.
#pragma once

#include "engine/embree_scene.h"

namespace cc {

// True when the shadow ray from `point` along unit `direction` to a light at `distance` (+inf
// for a directional light) passes the documented test but POV-Ray's cache may block it.
bool cache_may_block(const EmbreeScene& geometry, const Vec3& point, const Vec3& direction,
                     double distance, int from_object);

}  // namespace cc
