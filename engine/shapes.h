// Closed-form ray–shape intersections in double precision. Embree's user-geometry callbacks call
// these, and hits found by Embree are refined with them, so every hit the engine shades has a
// double-precision distance, as in POV-Ray.
#pragma once

#include <optional>

#include "engine/lanes.h"
#include "engine/ray.h"
#include "scene/scene.h"

namespace cc {

// Nearest root in [t_min, t_max]. Follows POV-Ray's sphere test (shapes/sphere.cpp): a ray that
// starts outside and points away misses, and the half-chord² must exceed 1e-10, so an exactly
// grazing ray misses.
std::optional<double> intersect_sphere(const Sphere& s, const Vec3& origin, const Vec3& dir,
                                       double t_min, double t_max);

// intersect_sphere on 16 rays as lanes (engine/lanes.h), with the same operations in the same
// order, so the same bits: lane k's ray o[k] + t·d[k] over [t_min[k], t_max[k]] has its root t[k]
// where hit[k] is 1. A lane without a ray has numbers and a NaN t_max.
struct SphereLanes {
    alignas(64) double ox[kLanes], oy[kLanes], oz[kLanes];
    alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes];
    alignas(64) double t_min[kLanes], t_max[kLanes];
    alignas(64) double t[kLanes], hit[kLanes];

    // Lane k: the ray and its interval [from, to].
    void set(int k, const Ray& ray, double from, double to) {
        ox[k] = ray.origin.x;
        oy[k] = ray.origin.y;
        oz[k] = ray.origin.z;
        dx[k] = ray.direction.x;
        dy[k] = ray.direction.y;
        dz[k] = ray.direction.z;
        t_min[k] = from;
        t_max[k] = to;
    }
};
void intersect_sphere_lanes(const Sphere& s, SphereLanes& lanes);

std::optional<double> intersect_plane(const Plane& p, const Vec3& origin, const Vec3& dir,
                                      double t_min, double t_max);

struct TriangleHit {
    double t;
    double b1, b2;  // barycentric weights of vertices 1 and 2; vertex 0 has 1 − b1 − b2
};

// Where the ray's line meets the triangle's plane, in Möller–Trumbore form, with no range checks
// (used to refine a hit Embree has already found); nullopt only for a degenerate triangle.
std::optional<TriangleHit> triangle_plane_hit(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                              const Vec3& origin, const Vec3& dir);

// Möller–Trumbore, double precision, no culling; degenerate triangles never hit.
std::optional<TriangleHit> intersect_triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                              const Vec3& origin, const Vec3& dir, double t_min,
                                              double t_max);

}  // namespace cc
