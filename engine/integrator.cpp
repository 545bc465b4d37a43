#include "engine/integrator.h"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "engine/camera.h"
#include "engine/lights.h"

namespace cc {
namespace {

struct RayCounts {
    std::uint64_t primary = 0, shadow = 0, reflection = 0;
};

// Per-light data computed once per render, not per pixel.
struct PreparedLight {
    const Light* light;
    std::vector<ShadowSample> area_samples;  // grid area lights only
};

class Tracer {
  public:
    Tracer(const Scene& scene, const EmbreeScene& geometry, const RenderOptions& options)
        : scene_(scene), geometry_(geometry), terms_(options.terms), fault_(options.fault) {
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            if (!options.lights.empty() && !(i < options.lights.size() && options.lights[i])) {
                continue;
            }
            PreparedLight p{&scene.lights[i], {}};
            if (const auto* a = std::get_if<GridAreaLight>(&scene.lights[i].kind)) {
                p.area_samples = grid_area_samples(*a);
            }
            lights_.push_back(std::move(p));
        }
        if (scene.ambient_light && (terms_ & kTermAmbient)) ambient_light_ = *scene.ambient_light;
        if (terms_ & kTermBackground) background_ = scene.background.value_or(Rgb{});
    }

    Rgb trace(const Ray& ray, int level, RayCounts& counts) const {
        const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
        if (!hit) return background_;
        const Material& m = scene_.materials[scene_.objects[hit->object].material];
        const Vec3& D = ray.direction;
        // Shade with the normal facing the viewer (POV-Ray flips it when N·D > 0).
        const Vec3 N = dot(hit->normal, D) > 0 ? -hit->normal : hit->normal;
        const Vec3& p = hit->point;

        Rgb c;
        if (m.ambient && ambient_light_) c += *m.ambient * *ambient_light_;  // ρa·Ia
        if (m.diffuse || m.highlight) {
            for (const PreparedLight& pl : lights_) c += direct(m, pl, p, N, D, counts);
        }
        if (m.mirror && (terms_ & kTermMirror) && level < scene_.max_trace_level) {
            // Perfect mirror, no Fresnel: ρm·I(R), R = D − 2(D·N)N from the hit point itself
            // (conventions §2, ComputeReflection); a ray at the trace limit returns black.
            const Ray reflected{p, normalize(D - N * (2 * dot(D, N)))};
            ++counts.reflection;
            c += *m.mirror * trace(reflected, level + 1, counts);
        }
        return c;
    }

  private:
    Rgb direct(const Material& m, const PreparedLight& pl, const Vec3& p, const Vec3& N,
               const Vec3& D, RayCounts& counts) const {
        const Light& light = *pl.light;
        const auto arrival = light_arrival(light, p);
        if (!arrival) return {};
        if (dot(N, arrival->to_light) < kFrontSideThreshold) {
            if (fault_.kind == FaultInjection::Kind::kUnclampedNdotL && m.diffuse &&
                (terms_ & kTermDiffuse)) {
                return *m.diffuse * arrival->intensity * dot(N, arrival->to_light);
            }
            return {};
        }
        double visibility = 1;
        if (light.shadows) visibility = this->visibility(pl, p, *arrival, counts);
        if (visibility == 0) return {};
        if (fault_.kind == FaultInjection::Kind::kScaleTerm &&
            (fault_.light.empty() || fault_.light == pl.light->name)) {
            return faulty_direct(m, N, D, *arrival) * visibility;
        }
        return direct_light(m, N, D, arrival->to_light, arrival->intensity, terms_) * visibility;
    }

    Rgb faulty_direct(const Material& m, const Vec3& N, const Vec3& D,
                      const LightArrival& a) const {
        Rgb c;
        for (unsigned term : {unsigned{kTermDiffuse}, unsigned{kTermHighlight}}) {
            if (!(terms_ & term)) continue;
            const double f = (fault_.term & term) ? fault_.factor : 1.0;
            c += direct_light(m, N, D, a.to_light, a.intensity, term) * f;
        }
        return c;
    }

    // POV-Ray's shadow rule (conventions §3): the ray starts at the point itself and an opaque
    // hit blocks only if ε < t < d − ε with ε = 1e-3. Far from the origin Embree's float ray and
    // triangles are coarser than 1e-3, so ε grows with the coordinates (1e-6 of the largest),
    // which changes nothing within ±1000 units of the origin: no self-shadowing at any scale.
    bool blocked(const Vec3& p, const Vec3& dir, double distance, RayCounts& counts) const {
        ++counts.shadow;
        const double magnitude = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        const double epsilon = std::max(kShadowTolerance, 1e-6 * magnitude);
        return geometry_.occluded({p, dir}, epsilon, distance - epsilon);
    }

    double visibility(const PreparedLight& pl, const Vec3& p, const LightArrival& a,
                      RayCounts& counts) const {
        if (pl.area_samples.empty()) return blocked(p, a.to_light, a.distance, counts) ? 0 : 1;
        double v = 0;
        for (const ShadowSample& s : pl.area_samples) {
            const Vec3 to = s.position - p;
            const double d = length(to);
            if (d > 0 && !blocked(p, to / d, d, counts)) v += s.weight;
        }
        return v;
    }

    const Scene& scene_;
    const EmbreeScene& geometry_;
    unsigned terms_;
    FaultInjection fault_;
    std::vector<PreparedLight> lights_;
    std::optional<Rgb> ambient_light_;
    Rgb background_;
};

}  // namespace

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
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
    const Tracer tracer(scene, geometry, options);
    Image image(W, H);
    tbb::combinable<RayCounts> counts;

    constexpr int kTile = 16;
    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range2d<int>(0, H, kTile, 0, W, kTile),
            [&](const tbb::blocked_range2d<int>& r) {
                RayCounts& local = counts.local();
                for (int y = r.rows().begin(); y < r.rows().end(); ++y) {
                    for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
                        // N×N sub-pixel centres (k + 0.5)/N, equal weights.
                        Rgb sum;
                        for (int sy = 0; sy < N; ++sy) {
                            for (int sx = 0; sx < N; ++sx) {
                                const Ray ray =
                                    camera.primary(x + (sx + 0.5) / N, y + (sy + 0.5) / N);
                                ++local.primary;
                                sum += tracer.trace(ray, 1, local);
                            }
                        }
                        image.set(x, y, sum * (1.0 / (N * N)));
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
        });
    }
    return image;
}

}  // namespace cc
