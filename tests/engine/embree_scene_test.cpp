// EmbreeScene's ray queries against closed forms: nearest hits in double precision, shadow
// rays, the self-skip of convex analytic shapes, and the packet queries agreeing with the
// single-ray ones.
#include "engine/embree_scene.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <optional>
#include <random>

#include "engine/shapes.h"

namespace cc {
namespace {

Scene two_spheres_over_a_plane() {
    Scene s;
    s.materials.push_back(Material{});
    s.objects.push_back(Object{"big", 0, Sphere{{0, 1, 0}, 1}});
    s.objects.push_back(Object{"small", 0, Sphere{{3, 0.5, 0}, 0.5}});
    s.objects.push_back(Object{"ground", 0, Plane{{0, 1, 0}, 0}});
    return s;
}

TEST(EmbreeSceneTest, NearestHitIsTheDoubleSolution) {
    const Scene s = two_spheres_over_a_plane();
    const EmbreeScene g(s);
    // Down the y axis from y = 5: the big sphere's top at t = 3, exactly.
    const auto top = g.intersect({{0, 5, 0}, {0, -1, 0}}, kMinHitDistance, kMaxDistance);
    ASSERT_TRUE(top);
    EXPECT_EQ(top->object, 0);
    EXPECT_EQ(top->t, 3.0);
    EXPECT_EQ(top->normal, (Vec3{0, 1, 0}));
    // Beside both spheres: the plane at t = 5.
    const auto ground = g.intersect({{-2, 5, 0}, {0, -1, 0}}, kMinHitDistance, kMaxDistance);
    ASSERT_TRUE(ground);
    EXPECT_EQ(ground->object, 2);
    EXPECT_EQ(ground->t, 5.0);
    // Along x at y = 0.5 from x = -5: the big sphere's near side, t = 5 − √0.75.
    const auto side = g.intersect({{-5, 0.5, 0}, {1, 0, 0}}, kMinHitDistance, kMaxDistance);
    ASSERT_TRUE(side);
    EXPECT_EQ(side->object, 0);
    EXPECT_EQ(side->t, 5 - std::sqrt(0.75));
}

// A plane normal to an axis is bounded by a thin slab (embree_scene.cpp): rays are still
// answered from either side, for each axis, either sign and a normal of any length; the short
// intervals would miss a slab in the wrong place.
TEST(EmbreeSceneTest, PlanesNormalToAnAxisAreHitWhereverRaysCrossThem) {
    for (int axis = 0; axis < 3; ++axis) {
        for (double scale : {1.0, -1.0, 0.5, -4.0}) {
            Vec3 n{0, 0, 0}, e{0, 0, 0};
            (axis == 0 ? n.x : axis == 1 ? n.y : n.z) = scale;
            (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = 1;
            Scene s;
            s.materials.push_back(Material{});
            // n·x = offset: the plane x_axis = 2.5 whatever the normal's sign and length.
            s.objects.push_back(Object{"wall", 0, Plane{n, 2.5 * scale}});
            // A second shape, far off: with one primitive Embree tests no box at all.
            s.objects.push_back(Object{"far", 0, Sphere{{50, 60, 70}, 1}});
            const EmbreeScene g(s);
            const Vec3 beside = Vec3{0.3, -0.2, 0.1} - e * dot(Vec3{0.3, -0.2, 0.1}, e);
            for (double from : {2.0, 3.0}) {
                const Vec3 o = beside + e * from;
                const Vec3 d = e * (from < 2.5 ? 1.0 : -1.0);
                const auto hit = g.intersect({o, d}, kMinHitDistance, 1.0);
                ASSERT_TRUE(hit) << axis << " " << scale << " " << from;
                EXPECT_EQ(hit->t, 0.5);
                EXPECT_TRUE(g.occluded({o, d}, 0, 1.0));
                // A ray that stops short of the plane, or runs beside it, meets nothing.
                EXPECT_FALSE(g.occluded({o, d}, 0, 0.49));
                const Vec3 along = axis == 0 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
                EXPECT_FALSE(g.intersect({o, along}, kMinHitDistance, kMaxDistance));
            }
        }
    }
}

TEST(EmbreeSceneTest, AShapeTheRayLeavesOutwardIsNotTested) {
    const Scene s = two_spheres_over_a_plane();
    const EmbreeScene g(s);
    // From the big sphere's top, up: nothing above.
    const Ray up{{0, 2, 0}, {0, 1, 0}};
    EXPECT_FALSE(g.occluded(up, kShadowTolerance, 10, 0));
    // From the sphere's bottom into it (leaving the ground upward): the sphere's far side
    // at t = 2 blocks, whether or not the ray names the ground or the sphere it enters.
    const Ray into{{0, 0, 0}, {0, 1, 0}};
    EXPECT_TRUE(g.occluded(into, kShadowTolerance, 10, 2));
    EXPECT_TRUE(g.occluded(into, kShadowTolerance, 10, -1));
    // A ray from a point on the big sphere's surface that goes inward meets the far side
    // (t = 2): leaving the sphere inward must still be tested.
    const Ray inward{{0, 2, 0}, {0, -1, 0}};
    EXPECT_TRUE(g.occluded(inward, kShadowTolerance, 1.5 + 1, 0));
    // From the ground towards the small sphere: blocked; the ground itself never blocks a ray
    // that leaves it.
    const Vec3 p{5, 0, 0};
    const Vec3 to_small = normalize(Vec3{3, 0.5, 0} - p);
    EXPECT_TRUE(g.occluded({p, to_small}, kShadowTolerance, 10, 2));
    EXPECT_FALSE(g.occluded({p, {0, 1, 0}}, kShadowTolerance, 10, 2));
}

// A point on a tilted plane far from the origin is off the plane by rounding; a shadow ray
// that grazes the plane then meets it again at a t beyond the tolerance, unless the plane it
// leaves is left out.
TEST(EmbreeSceneTest, APlaneNeverShadowsThePointsOnIt) {
    Scene s;
    s.materials.push_back(Material{});
    const Vec3 n = normalize(Vec3{0.3, 1, 0.2});
    s.objects.push_back(Object{"ground", 0, Plane{n, 0}});
    const EmbreeScene g(s);
    const Vec3 along = normalize(cross(n, Vec3{0, 0, 1}));
    int self_shadowed_without_skip = 0;
    for (int i = 1; i <= 64; ++i) {
        const Vec3 p = along * (1000.0 + 7.3 * i);  // on the plane, up to rounding
        const Vec3 grazing = normalize(along + n * 1e-12);
        EXPECT_FALSE(g.occluded({p, grazing}, kShadowTolerance, 1e6, 0)) << i;
        self_shadowed_without_skip += g.occluded({p, grazing}, kShadowTolerance, 1e6, -1);
    }
    EXPECT_GT(self_shadowed_without_skip, 0) << "the case no longer exercises the skip";
}

TEST(EmbreeSceneTest, PacketShadowQueriesAnswerLikeSingleRays) {
    const Scene s = two_spheres_over_a_plane();
    const EmbreeScene g(s);
    ShadowOrigins origins;
    ShadowTargets targets;
    origins.count = 13;
    for (int k = 0; k < 16; ++k) {
        const double x = -4 + 0.5 * k;
        origins.present[k] = true;
        origins.point[k] = {x, 0, 0.1};
        origins.t_min[k] = kShadowTolerance;
        origins.from[k] = k % 2 ? 2 : -1;
        targets.active[k] = k % 5 != 3;
        targets.direction[k] = normalize(Vec3{3 - x, 4, -0.1});
        targets.t_max[k] = 6;
    }
    ShadowPacket packet;
    g.set_shadow_origins(origins, packet);
    std::array<bool, 16> blocked;
    g.occluded16(packet, targets, blocked.data());
    int blocked_count = 0;
    for (int k = 0; k < 13; ++k) {
        const bool single =
            targets.active[k] && g.occluded({origins.point[k], targets.direction[k]},
                                            origins.t_min[k], targets.t_max[k], origins.from[k]);
        EXPECT_EQ(blocked[k], single) << "lane " << k;
        blocked_count += blocked[k];
    }
    EXPECT_GT(blocked_count, 0);
    EXPECT_LT(blocked_count, 13);
}

// One set of origins, then a packet per light: each answers like single rays, whatever the
// lanes traced for the lights before it. Origins on the ground (left out when leaving it) and on
// the big sphere's surface (left out only when leaving it outward).
TEST(EmbreeSceneTest, ShadowPacketsFromSharedOriginsAnswerLikeSingleRays) {
    const Scene s = two_spheres_over_a_plane();
    const EmbreeScene g(s);
    ShadowOrigins origins;
    origins.count = 14;
    for (int k = 0; k < 14; ++k) {
        origins.present[k] = k != 6;
        if (k < 8) {
            origins.point[k] = {-3 + 0.8 * k, 0, 0.2};
            origins.from[k] = 2;
        } else {
            const double a = 0.5 * (k - 8);  // around the big sphere, y >= 1 - 1
            origins.point[k] = Vec3{0, 1, 0} + Vec3{std::cos(a), -std::sin(a), 0.1};
            origins.point[k] = Vec3{0, 1, 0} + normalize(origins.point[k] - Vec3{0, 1, 0});
            origins.from[k] = 0;
        }
        origins.t_min[k] = shadow_epsilon(origins.point[k]);
    }
    ShadowPacket packet;
    g.set_shadow_origins(origins, packet);
    const std::array<Vec3, 3> lights{Vec3{4, 4, 0}, Vec3{-4, 3, 0.5}, Vec3{0.5, -3, 0}};
    int blocked_count = 0, traced = 0;
    for (std::size_t l = 0; l < lights.size(); ++l) {
        ShadowTargets targets;
        for (int k = 0; k < 14; ++k) {
            const Vec3 to = lights[l] - origins.point[k];
            targets.active[k] = origins.present[k] && (k + static_cast<int>(l)) % 4 != 0;
            targets.direction[k] = normalize(to);
            targets.t_max[k] = length(to) - origins.t_min[k];
        }
        std::array<bool, 16> blocked;
        g.occluded16(packet, targets, blocked.data());
        for (int k = 0; k < 14; ++k) {
            const bool single = targets.active[k] &&
                                g.occluded({origins.point[k], targets.direction[k]},
                                           origins.t_min[k], targets.t_max[k], origins.from[k]);
            EXPECT_EQ(blocked[k], single) << "light " << l << ", lane " << k;
            blocked_count += blocked[k];
            traced += targets.active[k];
        }
    }
    EXPECT_GT(blocked_count, 0);
    EXPECT_LT(blocked_count, traced);
}

TEST(EmbreeSceneTest, PacketHitsEqualSingleRayHits) {
    const Scene s = two_spheres_over_a_plane();
    const EmbreeScene g(s);
    std::array<Ray, 16> rays;
    for (int k = 0; k < 16; ++k) {
        rays[k] = {{0.3 * k - 1, 4, 5}, normalize(Vec3{0.1 * k, -4, -5})};
    }
    std::array<std::optional<SurfaceHit>, 16> hits;
    g.intersect16(rays.data(), 16, kMinHitDistance, kMaxDistance, hits.data());
    for (int k = 0; k < 16; ++k) {
        const auto single = g.intersect(rays[k], kMinHitDistance, kMaxDistance);
        ASSERT_EQ(hits[k].has_value(), single.has_value()) << k;
        if (!single) continue;
        EXPECT_EQ(hits[k]->object, single->object) << k;
        EXPECT_EQ(hits[k]->t, single->t) << k;
        EXPECT_EQ(hits[k]->point, single->point) << k;
    }
}

// The sphere callback's lanes against the scalar solver, bit for bit: rays from outside, inside
// and on the sphere, aimed at it, past it and grazing it, over intervals that keep either root,
// both or neither, and lanes without a ray (a NaN far end).
TEST(EmbreeSceneTest, SphereLanesGiveTheScalarSolversBits) {
    const Sphere sphere{{0.3, 1.1, -2.0}, 0.9};
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    const auto direction = [&] {
        Vec3 d{unit(random), unit(random), unit(random)};
        return normalize(d);
    };
    int hits = 0, misses = 0;
    for (int round = 0; round < 2000; ++round) {
        SphereLanes lanes;
        std::array<Ray, kLanes> rays;
        std::array<RayInterval, kLanes> ranges;
        for (int k = 0; k < kLanes; ++k) {
            // A point 0 to 3 radii from the centre (on the sphere for a quarter of the rays).
            const double r =
                k % 4 == 0 ? sphere.radius : 3 * sphere.radius * (unit(random) + 1) / 2;
            const Vec3 o = sphere.center + direction() * r;
            // Aimed at the centre, through a point near the rim (grazing), or anywhere.
            Vec3 d = direction();
            if (k % 3 == 0) d = normalize(sphere.center + direction() * (0.2 * unit(random)) - o);
            if (k % 3 == 1) d = normalize(sphere.center + direction() * sphere.radius - o);
            const double t_min = k % 5 == 0 ? kMinHitDistance : 2 * (unit(random) + 1);
            const double t_max = k % 7 == 0 ? t_min / 2 : t_min + 3 * (unit(random) + 1);
            rays[k] = {o, d};
            ranges[k] = {t_min, t_max};
            lanes.set(k, rays[k], t_min,
                      k == 15 ? std::numeric_limits<double>::quiet_NaN() : t_max);
        }
        intersect_sphere_lanes(sphere, lanes);
        for (int k = 0; k < kLanes; ++k) {
            const auto t = k == 15 ? std::nullopt
                                   : intersect_sphere(sphere, rays[k].origin, rays[k].direction,
                                                      ranges[k].t_min, ranges[k].t_max);
            ASSERT_EQ(lanes.hit[k] != 0, t.has_value()) << "round " << round << " lane " << k;
            if (t) {
                ASSERT_EQ(lanes.t[k], *t) << "round " << round << " lane " << k;
                ++hits;
            } else {
                ++misses;
            }
        }
    }
    // Both outcomes well represented.
    EXPECT_GT(hits, 5000);
    EXPECT_GT(misses, 5000);
}

}  // namespace
}  // namespace cc
