#include "engine/shapes.h"

#include <cmath>

namespace cc {

std::optional<double> intersect_sphere(const Sphere& s, const Vec3& origin, const Vec3& dir,
                                       double t_min, double t_max) {
    // |o + t·d − c|² = r² with |d| = 1: t = (oc·d) ± sqrt(r² − |oc|² + (oc·d)²), oc = c − o.
    constexpr double kEpsilon = 1e-10;
    const Vec3 oc = s.center - origin;
    const double oc2 = dot(oc, oc);
    const double r2 = s.radius * s.radius;
    const double closest = dot(oc, dir);
    if (oc2 >= r2 && closest < kEpsilon) return std::nullopt;
    const double half_chord2 = r2 - oc2 + closest * closest;
    if (!(half_chord2 > kEpsilon)) return std::nullopt;
    const double half_chord = std::sqrt(half_chord2);
    for (const double t : {closest - half_chord, closest + half_chord}) {
        if (t >= t_min && t <= t_max) return t;
    }
    return std::nullopt;
}

// Each test a select on doubles, bitwise rather than short-circuit: a branch would keep the loop
// scalar. A square root of a negative half-chord² is computed and not used.
CROSSCHECK_LANE_CLONES void intersect_sphere_lanes(const Sphere& s, SphereLanes& io) {
    constexpr double kEpsilon = 1e-10;
    const double cx = s.center.x, cy = s.center.y, cz = s.center.z;
    const double r2 = s.radius * s.radius;
    for (int k = 0; k < kLanes; ++k) {
        const double ocx = cx - io.ox[k], ocy = cy - io.oy[k], ocz = cz - io.oz[k];
        const double oc2 = ocx * ocx + ocy * ocy + ocz * ocz;
        const double closest = ocx * io.dx[k] + ocy * io.dy[k] + ocz * io.dz[k];
        const bool away = (oc2 >= r2) & (closest < kEpsilon);
        const double half_chord2 = r2 - oc2 + closest * closest;
        const double half_chord = std::sqrt(half_chord2);
        const double near = closest - half_chord, far = closest + half_chord;
        const double t_min = io.t_min[k], t_max = io.t_max[k];
        const bool near_in = (near >= t_min) & (near <= t_max);
        const bool far_in = (far >= t_min) & (far <= t_max);
        const bool hit = !away & (half_chord2 > kEpsilon) & (near_in | far_in);
        io.t[k] = near_in ? near : far;
        io.hit[k] = hit ? 1.0 : 0.0;
    }
}

std::optional<double> intersect_plane(const Plane& p, const Vec3& origin, const Vec3& dir,
                                      double t_min, double t_max) {
    // n·(o + t·d) = offset.
    const double denom = dot(p.normal, dir);
    if (denom == 0) return std::nullopt;
    const double t = (p.offset - dot(p.normal, origin)) / denom;
    if (t >= t_min && t <= t_max) return t;
    return std::nullopt;
}

std::optional<TriangleHit> triangle_plane_hit(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                              const Vec3& origin, const Vec3& dir) {
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 pv = cross(dir, e2);
    const double det = dot(e1, pv);
    if (det == 0 || !std::isfinite(det)) return std::nullopt;
    const double inv = 1.0 / det;
    const Vec3 tv = origin - p0;
    const Vec3 qv = cross(tv, e1);
    return TriangleHit{dot(e2, qv) * inv, dot(tv, pv) * inv, dot(dir, qv) * inv};
}

std::optional<TriangleHit> intersect_triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                              const Vec3& origin, const Vec3& dir, double t_min,
                                              double t_max) {
    const auto hit = triangle_plane_hit(p0, p1, p2, origin, dir);
    if (!hit || hit->b1 < 0 || hit->b2 < 0 || hit->b1 + hit->b2 > 1) return std::nullopt;
    if (hit->t < t_min || hit->t > t_max) return std::nullopt;
    return hit;
}

}  // namespace cc
