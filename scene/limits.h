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

// Every texel of an environment map and every entry of a measured (MERL) table: <= 1e15. A
// tabulated Ward lobe reaches 1.9e11 in grazing cells (the measured-twin tests' tables); 1e15
// times two radiometric limits still stays below 1e27, far from float's 3.4e38.
inline constexpr double kMaxTabulated = 1.0e15;

// An interior's index of refraction: in [1e-3, 1e3]. The refracted direction scales with the
// ratio of two indices and its square: at most 1e12, where 1e160 overflows to a NaN direction.
inline constexpr double kMinIor = 1.0e-3;
inline constexpr double kMaxIor = 1.0e3;

}  // namespace cc
