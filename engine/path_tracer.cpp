#include "engine/path_tracer.h"

#include <algorithm>
#include <numbers>

#include "engine/sampling.h"
#include "engine/shading.h"
#include "engine/visibility.h"

namespace cc {

PathTracer::PathTracer(const Scene& scene, const EmbreeScene& geometry,
                       const RenderOptions& options)
    : scene_(scene),
      geometry_(geometry),
      terms_(options.terms),
      lighting_(options.terms, options.fault),
      gi_(*scene.global_illumination) {
    lights_ = active_lights(scene, options.lights);
    if (scene.environment) environment_.emplace(*scene.environment);
    if (terms_ & kTermBackground) background_ = scene.background.value_or(Rgb{});
    const bool emitters = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [](const Material& m) { return m.emission.has_value(); });
    last_hit_adds_ =
        emitters || environment_ || background_.r > 0 || background_.g > 0 || background_.b > 0;
}

Rgb PathTracer::direct_unsampled(const Material& m, const SurfaceHit& hit, const Vec3& N,
                                 const Vec3& D, RayCounts& counts) const {
    Rgb sum;
    for (const ActiveLight& active : lights_) {
        std::visit(
            [&](const auto& source) {
                if constexpr (!std::decay_t<decltype(source)>::kSampled) {
                    const std::optional<LightArrival> a = source.arrival(hit.point);
                    if (!a) return;
                    sum += lighting_.arrival_light(
                        m, *active.light, N, D, *a, [&](const LightArrival& arrival) {
                            return RayVisibility::seen(geometry_, hit, arrival,
                                                       source.shadow_samples(), counts);
                        });
                }
            },
            active.source);
    }
    return sum;
}

Rgb PathTracer::direct_sampled(const Material& m, const SurfaceHit& hit, const Vec3& N,
                               const Vec3& D, std::uint64_t path, RayCounts& counts) const {
    Rgb sum;
    for (const ActiveLight& active : lights_) {
        std::visit(
            [&](const auto& source) {
                if constexpr (std::decay_t<decltype(source)>::kSampled) {
                    // Each stratum is a point light with its own shadow ray, added to sum.
                    for (int c = 0; c < source.cells(); ++c) {
                        source.for_each_arrival(c, hit.point, path, [&](const LightArrival& a) {
                            sum += lighting_.arrival_light(
                                m, *active.light, N, D, a, [&](const LightArrival& stratum) {
                                    return RayVisibility::seen(geometry_, hit, stratum, {}, counts);
                                });
                        });
                    }
                }
            },
            active.source);
    }
    return sum;
}

Rgb PathTracer::environment_sample(const Material& m, const SurfaceHit& hit, const Vec3& N,
                                   const Vec3& D, const Uniform2& xi, RayCounts& counts) const {
    if (!environment_ || environment_->environment().sampling != EnvironmentSampling::kImportance)
        return {};
    // One importance sample of the map, weighted against the BSDF direction (whose miss adds the
    // other half of the power heuristic in continue_path()).
    const auto s = environment_->sample(xi.x1, xi.x2);
    if (!s) return {};
    const double weight = power_weight_over_pdf(s->pdf, dot(N, s->direction) / std::numbers::pi);
    return lighting_.environment_arrival(
        m, N, D, {s->direction, INFINITY, s->radiance * (1 / std::numbers::pi)},
        [&](const LightArrival& a) {
            return shadow_ray_blocked(geometry_, hit, a.to_light, INFINITY, counts) ? 0.0 : weight;
        });
}

Rgb PathTracer::missed(const Vec3& direction, double bsdf_pdf) const {
    if (!environment_) return background_;
    if (environment_->environment().sampling != EnvironmentSampling::kImportance)
        return environment_->radiance(direction);
    const EnvironmentLight::Lookup at = environment_->lookup(direction);
    return at.radiance * (power_weight_over_pdf(bsdf_pdf, at.pdf) * bsdf_pdf);
}

std::optional<PathTracer::Continuation> PathTracer::scatter(const Material& m, const Vec3& N,
                                                            const Vec3& D,
                                                            const Uniform2& xi) const {
    const Vec3 w = cosine_direction(N, xi.x1, xi.x2);
    const double cos = dot(N, w);
    if (!(cos >= kFrontSideThreshold)) return std::nullopt;
    const Rgb weight = direct_light(m, N, D, w, {1, 1, 1}, terms_) * (1 / cos);
    if (!(weight.r > 0 || weight.g > 0 || weight.b > 0)) return std::nullopt;
    return Continuation{w, weight, cos / std::numbers::pi};
}

Rgb PathTracer::continue_path(Ray ray, Rgb throughput, double bsdf_pdf, std::uint64_t path,
                              std::uint64_t key, RayCounts& counts) const {
    Rgb radiance;
    for (int k = 1; k <= gi_.bounces + 1; ++k) {
        const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
        if (!hit) return radiance + throughput * missed(ray.direction, bsdf_pdf);
        const Vec3 D = ray.direction;
        const Vec3 N = dot(hit->normal, D) > 0 ? -hit->normal : hit->normal;
        const Material& m = scene_.materials[scene_.objects[hit->object].material];
        if (m.emission) radiance += throughput * *m.emission;
        if (k == gi_.bounces + 1) break;
        const std::uint64_t vertex = mix_key(key, static_cast<std::uint64_t>(k));
        const Rgb direct =
            direct_unsampled(m, *hit, N, D, counts) + direct_sampled(m, *hit, N, D, path, counts) +
            environment_sample(m, *hit, N, D,
                               {hash_uniform(4 * vertex + 2), hash_uniform(4 * vertex + 3)},
                               counts);
        radiance += throughput * direct;
        if (k == gi_.bounces && !last_hit_adds_) break;
        const auto next =
            scatter(m, N, D, {hash_uniform(4 * vertex), hash_uniform(4 * vertex + 1)});
        if (!next) break;
        throughput = throughput * next->weight;
        bsdf_pdf = next->pdf;
        ray = {hit->point, next->direction};
        ++counts.reflection;
    }
    return radiance;
}

Rgb PathTracer::trace_primary(const Ray& ray, RayCounts& counts) const {
    const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
    if (!hit) {
        const bool sees_map = environment_ && environment_->environment().visible_to_camera &&
                              (terms_ & kTermBackground);
        return sees_map ? environment_->radiance(ray.direction) : background_;
    }
    const Vec3 D = ray.direction;
    const Vec3 N = dot(hit->normal, D) > 0 ? -hit->normal : hit->normal;
    const Material& m = scene_.materials[scene_.objects[hit->object].material];
    Rgb radiance = m.emission ? *m.emission : Rgb{};
    // x_0 is the same hit for every path of this ray: the lights without samples (a function of
    // the point) are estimated once; each path jitters the rect_area strata anew, and the
    // environment's light samples and the first directions are each one rotated Hammersley set
    // over the paths.
    radiance += direct_unsampled(m, *hit, N, D, counts);
    const std::uint64_t key = point_key(point_key(gi_.seed, ray.origin), ray.direction);
    const Uniform2 light_shift{hash_uniform(4 * key + 2), hash_uniform(4 * key + 3)};
    const Uniform2 bsdf_shift{hash_uniform(4 * key), hash_uniform(4 * key + 1)};
    const auto n = static_cast<std::uint32_t>(gi_.samples);
    Rgb paths;
    for (std::uint32_t i = 0; i < n; ++i) {
        paths += direct_sampled(m, *hit, N, D, i, counts) +
                 environment_sample(m, *hit, N, D, rotated_hammersley(i, n, light_shift), counts);
        if (gi_.bounces == 0 && !last_hit_adds_) continue;
        const auto next = scatter(m, N, D, rotated_hammersley(i, n, bsdf_shift));
        if (!next) continue;
        ++counts.reflection;
        paths += continue_path({hit->point, next->direction}, next->weight, next->pdf, i,
                               mix_key(key, i + 0x5bd1e995ULL), counts);
    }
    return radiance + paths * (1.0 / n);
}

}  // namespace cc
