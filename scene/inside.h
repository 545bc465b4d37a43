// Whether a point lies inside an object: what a ray starting there is inside of, for the
// transparency integrator (engine/transparency.h) and for the POV-Ray exporter's check of where
// the camera stands.
#pragma once

#include <variant>

#include "core/vec3.h"
#include "scene/scene.h"

namespace cc {

// POV-Ray's Inside() at a point, for the interiors a primary ray starts in
// (docs/povray-facts.md §8.1; POV-Ray's tracepixel.cpp InitRayContainerState): a sphere's interior
// is |p − c|² < r², a plane's the half-space n·p < offset, both with POV-Ray's 1e-10 margin; a
// mesh has no inside.
inline bool inside_object(const Object& o, const Vec3& p) {
    if (const auto* s = std::get_if<Sphere>(&o.shape)) {
        const Vec3 d = p - s->center;
        return dot(d, d) - s->radius * s->radius < -1e-10;
    }
    if (const auto* pl = std::get_if<Plane>(&o.shape))
        return dot(pl->normal, p) - pl->offset < -1e-10;
    return false;
}

}  // namespace cc
