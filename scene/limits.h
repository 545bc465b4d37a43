// The bounds a scene's values are held to so that every ray the engine casts stays finite and
// inside the range Embree accepts (its ray.valid() check: |origin| and |direction| components
// below about 1.8e18, distances finite), and every pixel stays a finite float. Each limit is
// documented next to its key in docs/scene-format.md and listed in docs/bad-input.md.
#pragma once

namespace cc {

// Every position, centre, offset, radius and length of a scene, and every vertex of its meshes,
// in scene units: |value| <= 1e6. Ten orders of magnitude below Embree's bound leaves room for
// the products of ray distances and directions, and float32 still resolves 0.1 units at the
// limit.
inline constexpr double kMaxAbsCoordinate = 1.0e6;

// Every colour, intensity, weight and tabulated radiance or reflectance: |value| <= 1e6, so that
// a product of a few of them along a ray stays far from float's 3.4e38.
inline constexpr double kMaxAbsRadiometric = 1.0e6;

}  // namespace cc
