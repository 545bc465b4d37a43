#include "engine/embree_scene.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/next_double.h"
#include "engine/shapes.h"

namespace cc {

namespace {

void report_error(void*, RTCError code, const char* message) {
    throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                             (message ? message : ""));
}

// The double-precision ray travels with the query in an extended intersect context (Embree's
// documented way to pass per-query data to callbacks), so analytic shapes are solved in double,
// as POV-Ray does: a grazing shadow ray decides the same way in both.
// Each Embree ray's `id` indexes `rays` and `intervals`, so a callback finds its ray whatever
// packet width Embree calls it with. For nearest-hit queries, `hit_t[id]` receives the double t
// of the analytic hit a callback accepted last, so the hit is not solved a second time.
struct DoubleRayContext {
    RTCIntersectContext base;
    const Ray* rays;
    const RayInterval* intervals;
    double* hit_t = nullptr;
};

// std::nextafter(t, +inf): a positive finite float's successor is one bit pattern up (FLT_MAX's
// is +inf), with none of nextafterf's edge cases (a hundredth of the frame).
float float_up(float t) {
    if (t > 0 && t < INFINITY) return std::bit_cast<float>(std::bit_cast<std::uint32_t>(t) + 1);
    return std::nextafter(t, INFINITY);
}

// Analytic shapes as user geometry, solved in double precision.
template <typename Shape>
struct UserShape {
    static std::optional<double> solve(const Shape& s, const Vec3& o, const Vec3& d, double t0,
                                       double t1) {
        if constexpr (std::is_same_v<Shape, Sphere>) {
            return intersect_sphere(s, o, d, t0, t1);
        } else {
            return intersect_plane(s, o, d, t0, t1);
        }
    }

    static void bounds(const RTCBoundsFunctionArguments* args) {
        const Shape& s = *static_cast<const Shape*>(args->geometryUserPtr);
        RTCBounds* b = args->bounds_o;
        if constexpr (std::is_same_v<Shape, Sphere>) {
            const auto lo = [&](double c) {
                return std::nextafter(static_cast<float>(c - s.radius), -INFINITY);
            };
            const auto hi = [&](double c) {
                return std::nextafter(static_cast<float>(c + s.radius), INFINITY);
            };
            b->lower_x = lo(s.center.x);
            b->lower_y = lo(s.center.y);
            b->lower_z = lo(s.center.z);
            b->upper_x = hi(s.center.x);
            b->upper_y = hi(s.center.y);
            b->upper_z = hi(s.center.z);
        } else {
            // An infinite plane, clipped to POV-Ray's maximum distance. A plane normal to an
            // axis, n = ±e_k, is the slab x_k = offset/n_k, one float step either side: Embree's
            // box test then spares the callback every ray that does not cross it within its
            // interval (shadow rays rising from the shapes above a floor).
            constexpr auto m = static_cast<float>(kMaxDistance);
            b->lower_x = b->lower_y = b->lower_z = -m;
            b->upper_x = b->upper_y = b->upper_z = m;
            const Vec3& n = s.normal;
            const auto slab = [&](double nk, float& lower, float& upper) {
                const auto at = static_cast<float>(s.offset / nk);
                lower = std::nextafter(at, -INFINITY);
                upper = std::nextafter(at, INFINITY);
            };
            if (n.y == 0 && n.z == 0) slab(n.x, b->lower_x, b->upper_x);
            if (n.x == 0 && n.z == 0) slab(n.y, b->lower_y, b->upper_y);
            if (n.x == 0 && n.y == 0) slab(n.z, b->lower_z, b->upper_z);
        }
    }

    // The far end of lane i's interval: it shrinks as closer hits are found, so it is taken
    // from Embree's ray, one float step further (a hit Embree rounded down to it stays in).
    static double far_end(const DoubleRayContext& ctx, unsigned id, float t_far) {
        return std::min(ctx.intervals[id].t_max, static_cast<double>(float_up(t_far)));
    }
    // Lane i's root t, kept if Embree's t_far (read before the solve) has not passed it.
    static void accept(const RTCIntersectFunctionNArguments* args, unsigned i, unsigned id,
                       float t_far, double t) {
        if (t > static_cast<double>(t_far) * (1 + 1e-6)) return;
        RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
        RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
        reinterpret_cast<const DoubleRayContext*>(args->context)->hit_t[id] = t;
        RTCRayN_tfar(ray, args->N, i) = static_cast<float>(t);
        RTCHitN_Ng_x(hit, args->N, i) = 0;
        RTCHitN_Ng_y(hit, args->N, i) = 0;
        RTCHitN_Ng_z(hit, args->N, i) = 1;
        RTCHitN_u(hit, args->N, i) = 0;
        RTCHitN_v(hit, args->N, i) = 0;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }

    static void intersect(const RTCIntersectFunctionNArguments* args) {
        const Shape& s = *static_cast<const Shape*>(args->geometryUserPtr);
        if constexpr (std::is_same_v<Shape, Sphere>) {
            // Embree's 16-wide packets reach a sphere with 11 to 14 of their rays on average
            // (glass-sphere, nested-spheres): solved as lanes.
            if (args->N == kLanes) return intersect_lanes(args, s);
        }
        RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
        const auto& ctx = *reinterpret_cast<const DoubleRayContext*>(args->context);
        for (unsigned i = 0; i < args->N; ++i) {
            if (args->valid[i] != -1) continue;
            const unsigned id = RTCRayN_id(ray, args->N, i);
            const Ray& r = ctx.rays[id];
            const float t_far = RTCRayN_tfar(ray, args->N, i);
            const auto t =
                solve(s, r.origin, r.direction, ctx.intervals[id].t_min, far_end(ctx, id, t_far));
            if (t) accept(args, i, id, t_far, *t);
        }
    }

    static void intersect_lanes(const RTCIntersectFunctionNArguments* args, const Sphere& s) {
        // N = 16: Embree's RTCRayHitN is then laid out as RTCRayHit16.
        const RTCRay16& ray = reinterpret_cast<const RTCRayHit16*>(args->rayhit)->ray;
        const auto& ctx = *reinterpret_cast<const DoubleRayContext*>(args->context);
        SphereLanes lanes;
        std::array<unsigned, kLanes> id;
        std::array<float, kLanes> t_far;
        // Without a branch per lane (which lanes are valid is not predictable): a lane without
        // a ray takes the numbers of ray 0 (a packet has one) and an empty interval (NaN).
        for (unsigned i = 0; i < kLanes; ++i) {
            const bool valid = args->valid[i] == -1;
            const unsigned k = valid ? ray.id[i] : 0u;
            const Ray& r = ctx.rays[k];
            id[i] = k;
            t_far[i] = ray.tfar[i];
            lanes.set(static_cast<int>(i), r, ctx.intervals[k].t_min,
                      valid ? far_end(ctx, k, t_far[i]) : std::numeric_limits<double>::quiet_NaN());
        }
        intersect_sphere_lanes(s, lanes);
        unsigned hits = 0;
        for (unsigned i = 0; i < kLanes; ++i) hits |= (lanes.hit[i] != 0 ? 1u : 0u) << i;
        for (; hits != 0; hits &= hits - 1) {
            const auto i = static_cast<unsigned>(std::countr_zero(hits));
            accept(args, i, id[i], t_far[i], lanes.t[i]);
        }
    }

    static void occluded(const RTCOccludedFunctionNArguments* args) {
        const Shape& s = *static_cast<const Shape*>(args->geometryUserPtr);
        for (unsigned i = 0; i < args->N; ++i) {
            if (args->valid[i] != -1) continue;
            const auto* ctx = reinterpret_cast<const DoubleRayContext*>(args->context);
            const unsigned id = RTCRayN_id(args->ray, args->N, i);
            const Ray& r = ctx->rays[id];
            // The interval is already the open one (open_interval): strict on both sides.
            const auto t =
                solve(s, r.origin, r.direction, ctx->intervals[id].t_min, ctx->intervals[id].t_max);
            if (t) RTCRayN_tfar(args->ray, args->N, i) = -INFINITY;
        }
    }

    static RTCGeometry create(RTCDevice device, const Shape& shape) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, 1);
        rtcSetGeometryUserData(g, const_cast<Shape*>(&shape));
        rtcSetGeometryBoundsFunction(g, &bounds, nullptr);
        rtcSetGeometryIntersectFunction(g, &intersect);
        rtcSetGeometryOccludedFunction(g, &occluded);
        return g;
    }
};

// The neighbours of a shadow interval's ends: a positive finite double's are one bit pattern
// away, with none of next_double's edge cases (which the other values take).
double above(double t) {
    if (t > 0 && t < INFINITY) return std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) + 1);
    return next_double_up(t);
}
double below(double t) {
    if (t > 0) return std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) - 1);
    return next_double_down(t);
}

// POV-Ray's shadow test is strict on both sides: t_min < t < t_max. As a closed interval for
// the solvers, once per ray rather than in every callback.
RayInterval open_interval(const RayInterval& r) {
    return {above(r.t_min), below(r.t_max)};
}

Vec3 vertex(const float* vertices, std::uint32_t i) {
    const float* v = vertices + 3 * static_cast<std::size_t>(i);
    return {v[0], v[1], v[2]};
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene, const EmbreeOptions& options) : scene_(scene) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(device_, &report_error, nullptr);
    rtc_scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(rtc_scene_, options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    // LOW, for the scene and for each mesh: it takes both for Embree's fast builder, which
    // builds a 10^6-triangle mesh in about 45-55 ms on 2 cores against 0.15-0.17 s with either
    // at MEDIUM (measured 2026-12-17), for about 5 % slower tracing. A frame is build plus
    // render, so LOW wins up to many frames per build.
    rtcSetSceneBuildQuality(rtc_scene_, RTC_BUILD_QUALITY_LOW);

    vertices_.assign(scene.objects.size(), nullptr);
    self_skip_.assign(scene.objects.size(), {});
    unsigned next_bit = 1;
    for (std::size_t id = 0; id < scene.objects.size(); ++id) {
        const Object& obj = scene.objects[id];
        RTCGeometry geom = nullptr;
        if (const auto* s = std::get_if<Sphere>(&obj.shape)) {
            geom = UserShape<Sphere>::create(device_, *s);
        } else if (const auto* p = std::get_if<Plane>(&obj.shape)) {
            geom = UserShape<Plane>::create(device_, *p);
        } else {
            const auto& mesh = std::get<TriangleMesh>(obj.shape);
            geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
            rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_LOW);
            auto* vertices = static_cast<float*>(
                rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        3 * sizeof(float), mesh.positions.size()));
            const auto& positions = mesh.positions;
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 1 << 14),
                              [&](const tbb::blocked_range<std::size_t>& r) {
                                  for (std::size_t i = r.begin(); i < r.end(); ++i) {
                                      vertices[3 * i] = static_cast<float>(positions[i].x);
                                      vertices[3 * i + 1] = static_cast<float>(positions[i].y);
                                      vertices[3 * i + 2] = static_cast<float>(positions[i].z);
                                  }
                              });
            // The scene's index triples, shared rather than copied (the scene outlives this).
            static_assert(sizeof(mesh.triangles[0]) == 3 * sizeof(unsigned));
            rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                       mesh.triangles.data(), 0, 3 * sizeof(unsigned),
                                       mesh.triangles.size());
            vertices_[id] = vertices;
            has_meshes_ = true;
        }
        // Ray masks (Embree's rtcSetGeometryMask): the first 31 spheres and planes get a bit of
        // their own, so a shadow ray can leave out the shape it starts on (skip_mask); every
        // other geometry shares bit 0, which no ray leaves out.
        unsigned mask = kSharedMask;
        if (!std::holds_alternative<TriangleMesh>(obj.shape) && next_bit < 32) {
            mask = 1u << next_bit++;
            const auto* sphere = std::get_if<Sphere>(&obj.shape);
            self_skip_[id] = {mask, sphere != nullptr, sphere ? sphere->center : Vec3{}};
        }
        rtcSetGeometryMask(geom, mask);
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(rtc_scene_, geom, static_cast<unsigned>(id));
        rtcReleaseGeometry(geom);
    }
    rtcCommitScene(rtc_scene_);
}

EmbreeScene::~EmbreeScene() {
    if (rtc_scene_) rtcReleaseScene(rtc_scene_);
    if (device_) rtcReleaseDevice(device_);
}

namespace {

RTCRay to_rtc(const Ray& ray, double t_min, double t_max, unsigned id,
              unsigned mask = 0xFFFFFFFFu) {
    RTCRay r{};
    r.org_x = static_cast<float>(ray.origin.x);
    r.org_y = static_cast<float>(ray.origin.y);
    r.org_z = static_cast<float>(ray.origin.z);
    r.dir_x = static_cast<float>(ray.direction.x);
    r.dir_y = static_cast<float>(ray.direction.y);
    r.dir_z = static_cast<float>(ray.direction.z);
    r.tnear = static_cast<float>(t_min);
    r.tfar = std::isinf(t_max) ? INFINITY : static_cast<float>(t_max);
    r.mask = mask;
    r.id = id;
    r.flags = 0;
    return r;
}

// Lane i of a 16-wide packet.
void set_lane(RTCRay16& p, int i, const RTCRay& r) {
    p.org_x[i] = r.org_x;
    p.org_y[i] = r.org_y;
    p.org_z[i] = r.org_z;
    p.dir_x[i] = r.dir_x;
    p.dir_y[i] = r.dir_y;
    p.dir_z[i] = r.dir_z;
    p.tnear[i] = r.tnear;
    p.tfar[i] = r.tfar;
    p.time[i] = 0;
    p.mask[i] = r.mask;
    p.id[i] = r.id;
    p.flags[i] = 0;
}

}  // namespace

void EmbreeScene::refine(const Ray& ray, unsigned geom_id, unsigned prim_id, float t, float u,
                         float v, double analytic_t, SurfaceHit& hit) const {
    hit.object = static_cast<int>(geom_id);
    const Object& obj = scene_.objects[geom_id];
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    // Analytic shapes were solved in double by the callback that accepted the hit
    // (`analytic_t`); triangles are re-solved in double below.
    if (const auto* s = std::get_if<Sphere>(&obj.shape)) {
        hit.t = analytic_t;
        hit.point = o + d * hit.t;
        hit.normal = (hit.point - s->center) / s->radius;
    } else if (const auto* p = std::get_if<Plane>(&obj.shape)) {
        hit.t = analytic_t;
        hit.point = o + d * hit.t;
        hit.normal = p->normal;
    } else {
        const auto& mesh = std::get<TriangleMesh>(obj.shape);
        const auto& tri = mesh.triangles[prim_id];
        const float* vertices = vertices_[geom_id];
        const Vec3 p0 = vertex(vertices, tri[0]), p1 = vertex(vertices, tri[1]),
                   p2 = vertex(vertices, tri[2]);
        const auto th = triangle_plane_hit(p0, p1, p2, o, d);
        const TriangleHit refined = th.value_or(TriangleHit{t, u, v});
        hit.t = refined.t;
        hit.point = o + d * hit.t;
        const Vec3 geometric = normalize(cross(p1 - p0, p2 - p0));
        if (mesh.normals.empty()) {
            hit.normal = geometric;
        } else {
            // Smooth shading: normalize(b0·N0 + b1·N1 + b2·N2), true barycentrics (conventions
            // §6, POV-Ray's Smooth_Mesh_Normal). A face whose three normals are equal is flat.
            const Vec3 &n0 = mesh.normals[tri[0]], &n1 = mesh.normals[tri[1]],
                       &n2 = mesh.normals[tri[2]];
            if (n0 == n1 && n1 == n2) {
                hit.normal = geometric;
            } else {
                const double b1 = refined.b1, b2 = refined.b2, b0 = 1 - b1 - b2;
                const Vec3 n = n0 * b0 + n1 * b1 + n2 * b2;
                const double len = length(n);
                hit.normal = len > 0 ? n / len : geometric;
            }
        }
    }
}

std::optional<SurfaceHit> EmbreeScene::intersect(const Ray& ray, double t_min, double t_max) const {
    const RayInterval range{t_min, t_max};
    double hit_t = 0;
    DoubleRayContext context{{}, &ray, &range, &hit_t};
    rtcInitIntersectContext(&context.base);
    RTCRayHit rh{};
    rh.ray = to_rtc(ray, t_min, t_max, 0);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc_scene_, &context.base, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    std::optional<SurfaceHit> hit(std::in_place);
    refine(ray, rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v, hit_t, *hit);
    return hit;
}

void EmbreeScene::trace16(const Ray* rays, int count, const RayInterval* ranges, RTCRayHit16& rh,
                          double* hit_t, bool coherent) const {
    DoubleRayContext context{{}, rays, ranges, hit_t};
    rtcInitIntersectContext(&context.base);
    context.base.flags =
        coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
        valid[i] = i < count ? -1 : 0;
        const int k = i < count ? i : 0;
        set_lane(rh.ray, i,
                 to_rtc(rays[k], ranges[k].t_min, ranges[k].t_max, static_cast<unsigned>(i)));
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, rtc_scene_, &context.base, &rh);
}

void EmbreeScene::intersect16(const Ray* rays, int count, double t_min, double t_max,
                              std::optional<SurfaceHit>* hits) const {
    std::array<RayInterval, 16> ranges;
    ranges.fill({t_min, t_max});
    intersect16(rays, count, ranges.data(), hits);
}

void EmbreeScene::intersect16(const Ray* rays, int count, const RayInterval* ranges,
                              std::optional<SurfaceHit>* hits, bool coherent) const {
    std::array<double, 16> hit_t;
    alignas(64) RTCRayHit16 rh;
    trace16(rays, count, ranges, rh, hit_t.data(), coherent);
    for (int i = 0; i < count; ++i) {
        if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
            hits[i].reset();
        } else {
            // Refined in place: a copy of the freshly written hit stalls on store forwarding.
            refine(rays[i], rh.hit.geomID[i], rh.hit.primID[i], rh.ray.tfar[i], rh.hit.u[i],
                   rh.hit.v[i], hit_t[static_cast<std::size_t>(i)], hits[i].emplace());
        }
    }
}

int EmbreeScene::count_hits16(const Ray* rays, int count, double t_min, double t_max) const {
    std::array<RayInterval, 16> ranges;
    ranges.fill({t_min, t_max});
    std::array<double, 16> hit_t;
    alignas(64) RTCRayHit16 rh;
    trace16(rays, count, ranges.data(), rh, hit_t.data());
    int hits = 0;
    for (int i = 0; i < count; ++i) hits += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    return hits;
}

unsigned EmbreeScene::skip_mask(int from_object, const Ray& ray) const {
    if (from_object < 0 || static_cast<std::size_t>(from_object) >= self_skip_.size()) return 0;
    const SelfSkip& skip = self_skip_[static_cast<std::size_t>(from_object)];
    return skip_bit(skip.bit, skip.sphere, ray.origin - skip.center, ray.direction);
}

ShadowPacket::ShadowPacket() {
    const RTCRay idle = to_rtc({{0, 0, 0}, {0, 0, 1}}, 0, 0, 0);
    for (int i = 0; i < 16; ++i) set_lane(rtc_, i, idle);
}

void EmbreeScene::set_shadow_origins(const ShadowOrigins& origins, ShadowPacket& packet) const {
    // Only the lanes with a point: the others never trace (occluded16), and keep the empty ray
    // of the constructor or a previous packet's (writing them all was a third of this call).
    packet.count_ = origins.count;
    for (int i = 0; i < origins.count; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        if (!origins.present[k]) continue;
        const Vec3& o = origins.point[k];
        const double t_min = origins.t_min[k];
        packet.rays_[k].origin = o;
        // The open interval's near end (open_interval).
        packet.t_min_[k] = t_min;
        packet.open_[k].t_min = above(t_min);
        RTCRay16& r = packet.rtc_;
        r.org_x[i] = static_cast<float>(o.x);
        r.org_y[i] = static_cast<float>(o.y);
        r.org_z[i] = static_cast<float>(o.z);
        r.tnear[i] = static_cast<float>(t_min);
        r.id[i] = static_cast<unsigned>(i);
        ShadowPacket::Lane& lane = packet.lanes_[k];
        lane = {};
        const int from = origins.from[k];
        if (from >= 0 && static_cast<std::size_t>(from) < self_skip_.size()) {
            const SelfSkip& skip = self_skip_[static_cast<std::size_t>(from)];
            lane.skip_bit = skip.bit;
            lane.sphere = skip.sphere;
            if (skip.sphere) lane.from_center = o - skip.center;
        }
    }
}

void EmbreeScene::occluded16(ShadowPacket& packet, const ShadowTargets& targets,
                             bool* blocked) const {
    DoubleRayContext context{{}, packet.rays_.data(), packet.open_.data()};
    rtcInitIntersectContext(&context.base);
    if (has_meshes_) context.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRay16& r = packet.rtc_;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        const double t_max = targets.t_max[k];
        // Lanes that do not trace keep the previous light's ray: only active lanes' data is read.
        const bool on = i < packet.count_ && targets.active[k] && t_max > packet.t_min_[k];
        valid[i] = on ? -1 : 0;
        if (!on) continue;
        const Vec3& d = targets.direction[k];
        packet.rays_[k].direction = d;
        // The far end (open_interval).
        packet.open_[k].t_max = below(t_max);
        const ShadowPacket::Lane& lane = packet.lanes_[k];
        const unsigned skip = skip_bit(lane.skip_bit, lane.sphere, lane.from_center, d);
        r.dir_x[i] = static_cast<float>(d.x);
        r.dir_y[i] = static_cast<float>(d.y);
        r.dir_z[i] = static_cast<float>(d.z);
        r.tfar[i] = std::isinf(t_max) ? INFINITY : static_cast<float>(t_max);
        r.mask[i] = ~skip;
    }
    rtcOccluded16(valid, rtc_scene_, &context.base, &r);
    for (int i = 0; i < packet.count_; ++i) blocked[i] = valid[i] == -1 && r.tfar[i] == -INFINITY;
}

bool EmbreeScene::occluded(const Ray& ray, double t_min, double t_max, int from_object) const {
    if (!(t_max > t_min)) return false;
    const RayInterval open = open_interval({t_min, t_max});
    DoubleRayContext context{{}, &ray, &open};
    rtcInitIntersectContext(&context.base);
    RTCRay r = to_rtc(ray, t_min, t_max, 0, ~skip_mask(from_object, ray));
    rtcOccluded1(rtc_scene_, &context.base, &r);
    return r.tfar == -INFINITY;
}

}  // namespace cc
