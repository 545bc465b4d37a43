#include "engine/path_tracer.h"

#include <algorithm>
#include <numbers>

#include "engine/sampling.h"
#include "engine/shading.h"

namespace cc {

PathTracer::PathTracer(const Scene& scene, const EmbreeScene& geometry,
                       const RenderOptions& options)
    : scene_(scene),
      geometry_(geometry),
      terms_(options.terms),
      lighting_(options.terms, options.fault),
      gi_(*scene.global_illumination) {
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
    if (scene.environment) environment_.emplace(*scene.environment);
    if (terms_ & kTermBackground) background_ = scene.background.value_or(Rgb{});
    const bool emitters = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [](const Material& m) { return m.emission.has_value(); });
    last_hit_adds_ =
        emitters || environment_ || background_.r > 0 || background_.g > 0 || background_.b > 0;
}

bool PathTracer::blocked(const SurfaceHit& from, const Vec3& direction, double distance,
                         RayCounts& counts) const {
    ++counts.shadow;
    const RayInterval range = shadow_interval(from.point, distance);
    return geometry_.occluded({from.point, direction}, range.t_min, range.t_max, from.object);
}

Rgb PathTracer::fixed_lights(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                             RayCounts& counts) const {
    const Vec3& p = hit.point;
    Rgb sum;
    for (const PreparedLight& pl : lights_) {
        const Light& light = *pl.light;
        if (std::holds_alternative<RectAreaLight>(light.kind) ||
            std::holds_alternative<LightFieldLight>(light.kind))
            continue;
        const std::optional<LightArrival> a = light_arrival(light, p);
        if (!a) continue;
        sum += lighting_.arrival_light(m, light, N, D, *a, [&](const LightArrival& arrival) {
            if (pl.area_samples.empty()) {
                return blocked(hit, arrival.to_light, arrival.distance, counts) ? 0.0 : 1.0;
            }
            double visibility =
                0;  // grid area: the hierarchical weights of the unblocked sub-lights
            for (const ShadowSample& s : pl.area_samples) {
                const Vec3 to = s.position - p;
                const double d = length(to);
                if (d > 0 && !blocked(hit, to / d, d, counts)) visibility += s.weight;
            }
            return visibility;
        });
    }
    return sum;
}

Rgb PathTracer::rect_lights(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                            std::uint64_t path, RayCounts& counts) const {
    Rgb sum;
    for (const PreparedLight& pl : lights_) {
        const Light& light = *pl.light;
        // Each stratum is a point light with its own shadow ray, added to sum.
        const auto add = [&](const LightArrival& a) {
            sum += lighting_.arrival_light(m, light, N, D, a, [&](const LightArrival& stratum) {
                return blocked(hit, stratum.to_light, stratum.distance, counts) ? 0.0 : 1.0;
            });
        };
        const auto key = [&](const RectAreaLight& r) {
            return mix_key(point_key(r.seed, hit.point), path);
        };
        if (const auto* rect = std::get_if<RectAreaLight>(&light.kind)) {
            for_each_rectangle_stratum(*rect, hit.point, key(*rect), RectAreaEmission{light}, add);
        } else if (const auto* field = std::get_if<LightFieldLight>(&light.kind)) {
            const int cells = field->table.u_cells * field->table.v_cells;
            for (int c = 0; c < cells; ++c) {
                const RectAreaLight cell = light_field_cell(*field, c);
                for_each_rectangle_stratum(cell, hit.point, key(cell),
                                           LightFieldEmission(light, *field, c), add);
            }
        }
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
    const double cos = dot(N, s->direction);
    if (!(cos >= kFrontSideThreshold) || blocked(hit, s->direction, INFINITY, counts)) return {};
    return direct_light(m, N, D, s->direction, s->radiance * (1 / std::numbers::pi), terms_) *
           power_weight_over_pdf(s->pdf, cos / std::numbers::pi);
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
            fixed_lights(m, *hit, N, D, counts) + rect_lights(m, *hit, N, D, path, counts) +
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
    radiance += fixed_lights(m, *hit, N, D, counts);
    const std::uint64_t key = point_key(point_key(gi_.seed, ray.origin), ray.direction);
    const Uniform2 light_shift{hash_uniform(4 * key + 2), hash_uniform(4 * key + 3)};
    const Uniform2 bsdf_shift{hash_uniform(4 * key), hash_uniform(4 * key + 1)};
    const auto n = static_cast<std::uint32_t>(gi_.samples);
    Rgb paths;
    for (std::uint32_t i = 0; i < n; ++i) {
        paths += rect_lights(m, *hit, N, D, i, counts) +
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
