#pragma once

#include "core/vec3.h"

namespace cc {

struct Ray {
    Vec3 origin;
    Vec3 direction;  // unit length
};

// The part of a ray a query looks at: t_min <= t <= t_max, or strictly within for shadow rays.
struct RayInterval {
    double t_min, t_max;
};

// POV-Ray's intersection depth limits (docs/povray-facts.md §5.1, §5.2): every hit needs
// t >= 1e-4; a shadow ray is blocked only by hits with 1e-3 < t < d_light - 1e-3; nothing
// beyond 1e7.
inline constexpr double kMinHitDistance = 1e-4;
inline constexpr double kShadowTolerance = 1e-3;
inline constexpr double kMaxDistance = 1e7;

}  // namespace cc
