#include "engine/integrator.h"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/camera.h"
#include "engine/direct_lighting.h"
#include "engine/lights/environment.h"
#include "engine/lights/light.h"
#include "engine/path_tracer.h"
#include "engine/ray_counts.h"
#include "engine/shadow_ambiguity.h"
#include "engine/sobol.h"
#include "engine/transparency.h"
#include "engine/visibility.h"

namespace cc {
namespace {

// Per-tile working memory of the packet path, reused from packet to packet: no allocation or
// clearing per pixel. arrival[i] is light i's arrival at each lane's hit; entry 16·i + k of
// visibility is light i's for lane k, from the packets of shadow rays of `shadows`.
struct PacketScratch {
    explicit PacketScratch(std::size_t lights) : arrival(lights), visibility(16 * lights) {}
    PointLanes points;  // the packet's hits
    std::vector<ArrivalLanes> arrival;
    std::vector<double> visibility;
    PacketVisibility shadows;
};

// The local integrator (the local model of engine/shading.h with mirror recursion): the shading
// of one hit, given each light's visibility there, shared by the single-ray path (mirror
// recursion) and the packet path (primary rays), so both compute the same terms. Visibility is
// the policy (engine/visibility.h): RayVisibility for the image (PacketVisibility, its packet
// form, for the primary rays' hits), CacheBlockable for shadow_cache_bound's terms (no ambient,
// no background, each shadowed light weighted by its samples the shadow cache may block, every
// ray traced alone through trace()).
template <typename Visibility>
class LocalTracer {
  public:
    LocalTracer(const Scene& scene, const EmbreeScene& geometry, const RenderOptions& options)
        : scene_(scene),
          geometry_(geometry),
          terms_(options.terms),
          fault_(Visibility::kImage ? options.fault : FaultInjection{}),
          lighting_(options.terms, fault_),
          observer_(options.observer) {
        for (ActiveLight& light : active_lights(scene, options.lights)) {
            if (!Visibility::kImage && !light.light->shadows) continue;  // nothing to block
            lights_.push_back(std::move(light));
        }
        if (Visibility::kImage) {
            if (scene.ambient_light && (terms_ & kTermAmbient))
                ambient_light_ = *scene.ambient_light;
            if (terms_ & kTermBackground) background_ = scene.background.value_or(Rgb{});
            if (scene.environment) {
                environment_.emplace(*scene.environment);
                camera_sees_environment_ =
                    scene.environment->visible_to_camera && (terms_ & kTermBackground);
                reflections_see_environment_ = (terms_ & kTermBackground) != 0;
            }
        }
        // MaterialSet::kPlain (shading.h) where nothing but a plain material's terms can be met:
        // no fault to inject, no sampled light, no mirror (its reflected ray is a call).
        const bool sampled = std::any_of(lights_.begin(), lights_.end(),
                                         [](const ActiveLight& a) { return a.sampled(); });
        for (const Material& m : scene.materials) {
            plain_.push_back(!lighting_.faults() && !sampled && !environment_ &&
                             is_plain_material(m) && !m.mirror);
        }
    }

    std::size_t light_count() const { return lights_.size(); }

    // One ray, traced alone (mirror recursion; single shadow rays). A reflected ray that misses
    // sees the environment whether or not the camera does, as Cycles' reflected rays see its
    // world (docs/blender-mapping.md §1, the world's Mix by Is Camera Ray).
    // `at`: the pixel sample the camera ray belongs to (the environment's numbers).
    Rgb trace(const Ray& ray, int level, const PixelSample& at, RayCounts& counts) const {
        const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
        if (!hit) {
            return reflections_see_environment_ ? environment_->radiance(ray.direction)
                                                : background_;
        }
        const Vec3 N = facing(*hit, ray.direction);
        Rgb c;
        shade_any(
            *hit, N, ray.direction, level, at, counts,
            [&](std::size_t i) { return lights_[i].arrival(hit->point); },
            [&](std::size_t i, const LightArrival& a) {
                return Visibility::seen(geometry_, *hit, a, lights_[i].shadow_samples(), counts);
            },
            c);
        return c;
    }

    // Up to 16 coherent primary rays: one intersection packet, then, once per light, its arrival
    // at every hit (computed once, for both the shadow rays and the shading) and its shadow
    // packets (one per sub-light for grid area lights), then shading.
    void trace_packet(const Ray* rays, int count, const PixelSample* at, Rgb* out,
                      PacketScratch& scratch, RayCounts& counts) const {
        std::array<std::optional<SurfaceHit>, 16> hits;
        if (observer_) observer_->primary_packet(rays, count, kMinHitDistance, kMaxDistance);
        geometry_.intersect16(rays, count, kMinHitDistance, kMaxDistance, hits.data());
        std::array<Vec3, 16> normals;
        for (int k = 0; k < count; ++k) {
            if (hits[k]) normals[k] = facing(*hits[k], rays[k].direction);
        }
        const std::size_t L = lights_.size();
        PointLanes& points = scratch.points;
        for (int k = 0; k < kLanes; ++k) {
            points.present[k] = k < count && hits[k];
            // A lane without a hit keeps the previous packet's point, or the origin: finite.
            if (points.present[k]) points.p.set(k, hits[k]->point);
        }
        bool origins_set = false;
        for (std::size_t i = 0; i < L; ++i) {
            std::fill_n(scratch.visibility.data() + 16 * i, 16, 1.0);
            std::visit(
                [&](const auto& source) {
                    if constexpr (std::decay_t<decltype(source)>::kSampled) {
                        // Its strata are shaded lane by lane (direct_sampled()).
                        scratch.arrival[i].reaches.fill(false);
                    } else {
                        source.arrivals(points, scratch.arrival[i]);
                        if (!source.light().shadows) return;
                        if (!origins_set) {
                            scratch.shadows.set_origins(geometry_, hits, count, observer_);
                            origins_set = true;
                        }
                        scratch.shadows.seen(geometry_, hits, normals, count, scratch.arrival[i],
                                             source.shadow_samples(),
                                             scratch.visibility.data() + 16 * i, counts, observer_);
                    }
                },
                lights_[i].source);
        }
        for (int k = 0; k < count; ++k) {
            if (!hits[k]) {
                out[k] = camera_sees_environment_ ? environment_->radiance(rays[k].direction)
                                                  : background_;
                continue;
            }
            // data(), offset only inside the calls: with no lights the vectors are empty, their
            // data() may be null, and neither [0] nor null + k is defined (the calls are then
            // never made).
            const ArrivalLanes* arrival = scratch.arrival.data();
            const double* vis = scratch.visibility.data();
            shade_any(
                *hits[k], normals[k], rays[k].direction, 1, at[k], counts,
                [=](std::size_t i) { return arrival[i].at(k); },
                [vis, k](std::size_t i, const LightArrival&) { return vis[16 * i + k]; }, out[k]);
        }
    }

  private:
    // The normal facing the viewer: POV-Ray flips it when N·D > 0.
    static Vec3 facing(const SurfaceHit& hit, const Vec3& D) {
        return dot(hit.normal, D) > 0 ? -hit.normal : hit.normal;
    }

    const Material& material(const SurfaceHit& hit) const {
        return scene_.materials[scene_.objects[hit.object].material];
    }

    // out = shade(), compiled for plain materials where the hit's material is one
    // (MaterialSet). Each branch writes `out` itself: a value returned from both would be put in
    // memory, written in 8-byte parts and read back whole, and the read would stall.
    template <typename Arrival, typename Seen>
    void shade_any(const SurfaceHit& hit, const Vec3& N, const Vec3& D, int level,
                   const PixelSample& at, RayCounts& counts, const Arrival& arrival_of,
                   const Seen& visibility_of, Rgb& out) const {
        if (plain_[scene_.objects[hit.object].material]) {
            out =
                shade<MaterialSet::kPlain>(hit, N, D, level, at, counts, arrival_of, visibility_of);
        } else {
            out = shade<MaterialSet::kAny>(hit, N, D, level, at, counts, arrival_of, visibility_of);
        }
    }

    // arrival_of(i): light i's arrival at the hit, or nullopt where it does not reach it (and for
    // sampled lights); visibility_of(i, arrival): the fraction of light i that is not shadowed.
    template <MaterialSet kSet, typename Arrival, typename Seen>
    Rgb shade(const SurfaceHit& hit, const Vec3& N, const Vec3& D, int level, const PixelSample& at,
              RayCounts& counts, const Arrival& arrival_of, const Seen& visibility_of) const {
        const Material& m = material(hit);
        const Vec3& p = hit.point;
        Rgb c;
        if (m.ambient && ambient_light_) c += *m.ambient * *ambient_light_;  // ρa·Ia
        if (m.diffuse || m.highlight || m.glossy || m.measured) {
            for (std::size_t i = 0; i < lights_.size(); ++i) {
                c += direct<kSet>(
                    m, lights_[i], hit, N, D, counts, [&] { return arrival_of(i); },
                    [&](const LightArrival& a) { return visibility_of(i, a); });
            }
        }
        if (kSet == MaterialSet::kAny && environment_ &&
            (m.diffuse || m.highlight || m.glossy || m.measured)) {
            // The pixel sample's directions, two pairs per trace level.
            const Environment& env = environment_->environment();
            const SampleNumbers xi{pixel_sequence(env.seed, at),
                                   at.sub * static_cast<std::uint32_t>(env.samples),
                                   2 * static_cast<std::uint32_t>(level - 1)};
            c += lighting_.environment(*environment_, geometry_, m, hit, N, D, xi, counts);
        }
        if (kSet == MaterialSet::kAny && m.mirror && (terms_ & kTermMirror) &&
            level < scene_.max_trace_level) {
            // Perfect mirror, no Fresnel: ρm·I(R), R = D − 2(D·N)N from the hit point itself
            // (docs/povray-facts.md §3.4, ComputeReflection); at the trace limit it is black.
            const Ray reflected{p, normalize(D - N * (2 * dot(D, N)))};
            ++counts.reflection;
            c += *m.mirror * trace(reflected, level + 1, at, counts);
        }
        return c;
    }

    // With kSet = kPlain, the light is not a sampled light and no fault is injected (plain_).
    template <MaterialSet kSet, typename Arrival, typename Seen>
    Rgb direct(const Material& m, const ActiveLight& active, const SurfaceHit& hit, const Vec3& N,
               const Vec3& D, RayCounts& counts, const Arrival& arrival_of,
               const Seen& visibility_of) const {
        if constexpr (kSet == MaterialSet::kAny) {
            if (active.sampled()) return direct_sampled(m, active, hit, N, D, counts);
        }
        const std::optional<LightArrival> arrival = arrival_of();
        if (!arrival) return {};
        return lighting_.arrival_light<kSet>(m, *active.light, N, D, *arrival, visibility_of);
    }

    // A sampled light's strata, cell by cell (engine/lights/light.h), each a point light with
    // its own shadow ray; nothing for shadow_cache_bound (no POV-Ray reference has one).
    Rgb direct_sampled(const Material& m, const ActiveLight& active, const SurfaceHit& hit,
                       const Vec3& N, const Vec3& D, RayCounts& counts) const {
        if constexpr (!Visibility::kImage) return {};
        return std::visit(
            [&](const auto& source) -> Rgb {
                if constexpr (!std::decay_t<decltype(source)>::kSampled) {
                    return {};
                } else {
                    Rgb sum;
                    for (int c = 0; c < source.cells(); ++c) {
                        Rgb cell;
                        source.for_each_arrival(
                            c, hit.point, std::nullopt, [&](const LightArrival& a) {
                                cell += lighting_.arrival_light(
                                    m, *active.light, N, D, a, [&](const LightArrival& stratum) {
                                        return Visibility::seen(geometry_, hit, stratum, {},
                                                                counts);
                                    });
                            });
                        sum += cell;
                    }
                    return sum;
                }
            },
            active.source);
    }

    const Scene& scene_;
    const EmbreeScene& geometry_;
    unsigned terms_;
    FaultInjection fault_;
    DirectLighting lighting_;
    PacketObserver* observer_;
    std::vector<ActiveLight> lights_;
    std::optional<Rgb> ambient_light_;
    Rgb background_;
    std::vector<char> plain_;  // per material: shaded as MaterialSet::kPlain
    std::optional<EnvironmentLight> environment_;
    bool camera_sees_environment_ = false;      // camera rays that miss see the environment
    bool reflections_see_environment_ = false;  // and mirror rays that miss
};

using ImageTracer = LocalTracer<RayVisibility>;
using CacheBoundTracer = LocalTracer<CacheBlockable>;

// The packets of a tile: the local, the transparency and the path integrators trace each as one;
// the shadow-cache bound traces its rays one at a time, in the same order.
// at[k]: the pixel sample of rays[k] (the numbers of sampled estimates, engine/sobol.h).
void trace_rays(const ImageTracer& tracer, const Ray* rays, const PixelSample* at, int count,
                Rgb* out, PacketScratch& scratch, RayCounts& counts) {
    tracer.trace_packet(rays, count, at, out, scratch, counts);
}
void trace_rays(const CacheBoundTracer& tracer, const Ray* rays, const PixelSample* at, int count,
                Rgb* out, PacketScratch&, RayCounts& counts) {
    for (int k = 0; k < count; ++k) out[k] = tracer.trace(rays[k], 1, at[k], counts);
}
void trace_rays(const PathTracer& tracer, const Ray* rays, const PixelSample* at, int count,
                Rgb* out, PacketScratch&, RayCounts& counts) {
    tracer.trace_packet(rays, at, count, out, counts);
}
void trace_rays(const WhittedTracer& tracer, const Ray* rays, const PixelSample*, int count,
                Rgb* out, PacketScratch&, RayCounts& counts) {
    tracer.trace_packet(rays, count, out, counts);
}
// The packet scratch's lights: the local integrator's packets only.
std::size_t light_count(const ImageTracer& tracer) {
    return tracer.light_count();
}
template <typename Other>
std::size_t light_count(const Other&) {
    return 0;
}

// The pixels [x0, x1) × [y0, y1) of `image`.
template <typename AnyTracer>
void render_tile(const AnyTracer& tracer, const CameraModel& camera, int N, int x0, int y0, int x1,
                 int y1, Image& image, RayCounts& counts) {
    const int sw = (x1 - x0) * N, sh = (y1 - y0) * N;
    std::vector<Rgb> samples(static_cast<std::size_t>(sw) * sh);
    // Sub-pixel centres x0 + (i + 0.5)/N and y0 + (j + 0.5)/N, once per tile rather than once
    // per ray (two divisions per ray were a twentieth of the frame).
    std::vector<double> sample_x(static_cast<std::size_t>(sw)),
        sample_y(static_cast<std::size_t>(sh));
    for (int i = 0; i < sw; ++i) sample_x[i] = x0 + (i + 0.5) / N;
    for (int j = 0; j < sh; ++j) sample_y[j] = y0 + (j + 0.5) / N;
    PacketScratch scratch(light_count(tracer));
    std::array<Ray, 16> rays;
    std::array<Rgb, 16> values;
    std::array<int, 16> slot;
    std::array<PixelSample, 16> at;
    const auto W = static_cast<std::uint32_t>(image.width);
    for (int by = 0; by < sh; by += 4) {
        for (int bx = 0; bx < sw; bx += 4) {
            int n = 0;
            for (int j = by; j < std::min(by + 4, sh); ++j) {
                for (int i = bx; i < std::min(bx + 4, sw); ++i) {
                    rays[n] = camera.primary(sample_x[i], sample_y[j]);
                    at[n] = {static_cast<std::uint32_t>(y0 + j / N) * W +
                                 static_cast<std::uint32_t>(x0 + i / N),
                             static_cast<std::uint32_t>((j % N) * N + i % N)};
                    slot[n++] = j * sw + i;
                }
            }
            counts.primary += static_cast<std::uint64_t>(n);
            trace_rays(tracer, rays.data(), at.data(), n, values.data(), scratch, counts);
            for (int k = 0; k < n; ++k) samples[slot[k]] = values[k];
        }
    }
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            Rgb sum;
            for (int sy = 0; sy < N; ++sy) {
                for (int sx = 0; sx < N; ++sx) {
                    sum += samples[((y - y0) * N + sy) * sw + (x - x0) * N + sx];
                }
            }
            image.set(x, y, sum * (1.0 / (N * N)));
        }
    }
}

}  // namespace

FaultInjection fault_in(const Scene& scene, const FaultInjection& fault) {
    if (fault.kind != FaultInjection::Kind::kScaleTerm || fault.light.empty()) return fault;
    for (const Light& l : scene.lights) {
        if (l.name == fault.light) return fault;
    }
    if (scene.environment && fault.light == Environment::kLightName) return fault;
    return {};
}

namespace {

Image render_as(const Scene& scene, const RenderOptions& requested, RenderStats* stats,
                bool cache_bound) {
    RenderOptions options = requested;
    options.fault = fault_in(scene, requested.fault);
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
    // Embree's BVH build uses TBB too; the global limit keeps every phase at `threads`.
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    const EmbreeScene geometry(scene, options.embree);
    const auto t1 = Clock::now();

    const int W = scene.image.width, H = scene.image.height;
    const int N = options.supersampling > 0 ? options.supersampling : scene.image.supersampling;
    const CameraModel camera(scene.camera, W, H);
    // Scenes with global illumination take the path tracer, scenes with transmission or Fresnel
    // mirrors the transparency integrator; every other scene the packet integrator alone.
    std::optional<ImageTracer> opaque;
    std::optional<CacheBoundTracer> bound;  // shadow_cache_bound's terms instead of the image
    std::optional<WhittedTracer> transparent;
    std::optional<PathTracer> paths;  // scenes with global illumination
    if (scene.global_illumination) {
        if (cache_bound) return Image(W, H);
        paths.emplace(scene, geometry, options);
    } else if (uses_transparency(scene)) {
        if (cache_bound) return Image(W, H);
        transparent.emplace(scene, geometry, options);
    } else if (cache_bound) {
        bound.emplace(scene, geometry, options);
    } else {
        opaque.emplace(scene, geometry, options);
    }
    // Every pixel (of the band) is set by exactly one tile below, by the thread that renders it,
    // so the image is not cleared first (50 MB at 2048², a sixth of that frame).
    Image image = Image::uninitialized(W, H);
    tbb::combinable<RayCounts> counts;

    // Tiles of 16×16 pixels on a fixed grid from the top-left corner (the last row and column
    // of tiles may be smaller), one task each; within a tile, the N·16 × N·16 sub-pixel samples
    // are traced as 4×4 packets, then each pixel averages its N² samples in a fixed order, so
    // the image does not depend on the thread count, and a band of rows is traced in the same
    // packets as in the whole image.
    constexpr int kTile = kRenderTile;
    const RowBand rows = options.rows.value_or(RowBand{0, H});
    if (rows.begin < 0 || rows.end > H || rows.begin > rows.end || rows.begin % kTile != 0 ||
        (rows.end % kTile != 0 && rows.end != H)) {
        throw std::invalid_argument("render: rows [" + std::to_string(rows.begin) + ", " +
                                    std::to_string(rows.end) + ") are not whole rows of " +
                                    std::to_string(kTile) + "-pixel tiles of a " +
                                    std::to_string(H) + "-row image");
    }
    const int tile_cols = (W + kTile - 1) / kTile;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range2d<int>(rows.begin / kTile, (rows.end + kTile - 1) / kTile, 1, 0,
                                      tile_cols, 1),
            [&](const tbb::blocked_range2d<int>& r) {
                for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty) {
                    for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) {
                        const int x0 = tx * kTile, y0 = ty * kTile;
                        const int x1 = std::min(x0 + kTile, W), y1 = std::min(y0 + kTile, rows.end);
                        if (paths) {
                            render_tile(*paths, camera, N, x0, y0, x1, y1, image, counts.local());
                        } else if (transparent) {
                            render_tile(*transparent, camera, N, x0, y0, x1, y1, image,
                                        counts.local());
                        } else if (bound) {
                            render_tile(*bound, camera, N, x0, y0, x1, y1, image, counts.local());
                        } else {
                            render_tile(*opaque, camera, N, x0, y0, x1, y1, image, counts.local());
                        }
                    }
                }
            },
            tbb::simple_partitioner());
    });

    if (stats) {
        const auto t2 = Clock::now();
        *stats = {};
        stats->build_seconds = std::chrono::duration<double>(t1 - t0).count();
        stats->seconds = std::chrono::duration<double>(t2 - t1).count();
        counts.combine_each([&](const RayCounts& c) {
            stats->primary_rays += c.primary;
            stats->shadow_rays += c.shadow;
            stats->reflection_rays += c.reflection;
            stats->transmitted_rays += c.transmitted;
        });
    }
    return image;
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    return render_as(scene, options, stats, false);
}

Image shadow_cache_bound(const Scene& scene, const RenderOptions& options) {
    return render_as(scene, options, nullptr, true);
}

}  // namespace cc
