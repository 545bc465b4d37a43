// The scene's geometry in Embree 3: meshes as triangle geometry, spheres and planes as user
// geometry with double-precision callbacks. Every ray query of the engine goes through here.
#pragma once

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "engine/ray.h"
#include "engine/shadow_packet.h"
#include "scene/scene.h"

namespace cc {

struct SurfaceHit {
    double t = 0;
    Vec3 point;
    Vec3 normal;  // unit shading normal (smooth where the mesh has normals), not yet faced
    int object = -1;
};

// POV-Ray's shadow rule (docs/povray-facts.md §5.2): the ray starts at the point itself and an
// opaque hit blocks only if ε < t < d − ε with ε = 1e-3. Far from the origin Embree's float ray and
// triangles are coarser than 1e-3, so ε grows with the coordinates (1e-6 of the largest), which
// changes nothing within ±1000 units of the origin: no self-shadowing at any scale.
inline double shadow_epsilon(const Vec3& p) {
    const double magnitude = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::max(kShadowTolerance, 1e-6 * magnitude);
}
// The interval for a ray from a point whose ε is already known.
inline RayInterval shadow_interval_for(double epsilon, double distance) {
    return {epsilon, distance - epsilon};
}
inline RayInterval shadow_interval(const Vec3& p, double distance) {
    return shadow_interval_for(shadow_epsilon(p), distance);
}

struct EmbreeOptions {
    // RTC_SCENE_FLAG_ROBUST: no arithmetic shortcuts, so rays through shared edges never leak.
    bool robust = true;
};

class EmbreeScene {
  public:
    explicit EmbreeScene(const Scene& scene, const EmbreeOptions& options = {});
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // Nearest hit with t in [t_min, t_max], refined in double precision.
    std::optional<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const;

    // True if anything lies along the ray with t in (t_min, t_max). `from_object`: the object
    // the ray starts on, or -1. A sphere or plane the ray leaves outward cannot block it (it is
    // convex), so it is not tested: exact, and no self-shadowing from rounding at any scale.
    bool occluded(const Ray& ray, double t_min, double t_max, int from_object = -1) const;

    // Up to 16 coherent rays as one Embree packet (rtcIntersect16); hits[i] answers rays[i].
    void intersect16(const Ray* rays, int count, double t_min, double t_max,
                     std::optional<SurfaceHit>* hits) const;
    // The same with an interval per ray: ranges[i] is rays[i]'s [t_min, t_max]. `coherent`:
    // the rays are about parallel and start close together (camera rays); else Embree is told
    // they are not (secondary and shadow rays of transparency: a third faster on its scenes).
    void intersect16(const Ray* rays, int count, const RayInterval* ranges,
                     std::optional<SurfaceHit>* hits, bool coherent = true) const;

    // Shadow rays as 16-wide packets (rtcOccluded16), in two steps (engine/shadow_packet.h): the
    // origins once, then one packet per light; blocked[i] answers lane i as occluded() would
    // when the lane traces, else false.
    void set_shadow_origins(const ShadowOrigins& origins, ShadowPacket& packet) const;
    void occluded16(ShadowPacket& packet, const ShadowTargets& targets, bool* blocked) const;

    // The bare ray-tracing limit, for the bench: rtcIntersect16 on up to 16 rays with no
    // refinement and no shading; returns how many hit.
    int count_hits16(const Ray* rays, int count, double t_min, double t_max) const;

  private:
    // Per object: its own ray-mask bit (a sphere or plane among the first 31), else 0; for a
    // sphere, its centre, to tell a ray that leaves it outward.
    struct SelfSkip {
        unsigned bit = 0;
        bool sphere = false;
        Vec3 center;
    };

    void trace16(const Ray* rays, int count, const RayInterval* ranges, RTCRayHit16& rh,
                 double* hit_t, bool coherent = true) const;
    // The hit Embree found, in double: `analytic_t` is the callback's t for a sphere or plane;
    // a triangle is re-solved from its float vertices. Written into `hit`.
    void refine(const Ray& ray, unsigned geom_id, unsigned prim_id, float t, float u, float v,
                double analytic_t, SurfaceHit& hit) const;

    // The ray-mask bit to leave out of a ray from `from_object`, or 0 (see occluded()).
    unsigned skip_mask(int from_object, const Ray& ray) const;
    // The rule, for a ray along d leaving an object with mask bit `bit` (`from_center` = o − c
    // for a sphere): a ray that leaves a plane never meets it again; a ray that leaves a sphere
    // outward, (o − c)·d > 0, has both roots at t <= 0 (o on the sphere: t = 0 and
    // t = −2(o − c)·d); a ray into the sphere meets its far side and must be tested.
    static unsigned skip_bit(unsigned bit, bool sphere, const Vec3& from_center, const Vec3& d) {
        return sphere && !(dot(from_center, d) > 0) ? 0 : bit;
    }

    static constexpr unsigned kSharedMask = 1;

    const Scene& scene_;
    RTCDevice device_ = nullptr;
    RTCScene rtc_scene_ = nullptr;
    // Per object, its mesh's float vertices (x, y, z per vertex) in Embree's own buffer: what
    // Embree and the refinement both see, as POV-Ray stores mesh vertices in float32. Null for
    // analytic shapes.
    std::vector<const float*> vertices_;
    std::vector<SelfSkip> self_skip_;
    // Shadow packets are traced as coherent (RTC_INTERSECT_CONTEXT_FLAG_COHERENT) when the scene
    // has a triangle mesh: the lanes of a 4×4 block aim at one light, and Embree's packet
    // traversal of a triangle BVH then wins (5-15 % of a frame from 10^3 to 10^6 triangles and 1
    // to 16 lights, bench scenes), while over a handful of analytic shapes it costs about 3 %.
    bool has_meshes_ = false;
};

}  // namespace cc
