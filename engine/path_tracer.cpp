#include "engine/path_tracer.h"

#include <numbers>

#include "engine/sampling.h"
#include "engine/shading.h"

namespace cc {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

PathTracer::PathTracer(const Scene& scene, const EmbreeScene& geometry,
                       const RenderOptions& options)
    : scene_(scene), geometry_(geometry), terms_(options.terms), gi_(*scene.global_illumination) {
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
}

bool PathTracer::blocked(const SurfaceHit& from, const Vec3& direction, double distance,
                         RayCounts& counts) const {
    ++counts.shadow;
    const RayInterval range = shadow_interval(from.point, distance);
    return geometry_.occluded({from.point, direction}, range.t_min, range.t_max, from.object);
}

Rgb PathTracer::next_event(const Material& m, const SurfaceHit& hit, const Vec3& N, const Vec3& D,
                           std::uint64_t key, RayCounts& counts) const {
    const Vec3& p = hit.point;
    Rgb sum;
    for (const PreparedLight& pl : lights_) {
        const Light& light = *pl.light;
        // Each stratum of a sampled light is a point light with its own shadow ray, added to sum.
        const auto strata = [&](const std::vector<LightArrival>& arrivals) {
            for (const LightArrival& a : arrivals) {
                if (dot(N, a.to_light) < kFrontSideThreshold) continue;
                if (light.shadows && blocked(hit, a.to_light, a.distance, counts)) continue;
                sum += direct_light(m, N, D, a.to_light, a.intensity, terms_);
            }
        };
        if (const auto* rect = std::get_if<RectAreaLight>(&light.kind)) {
            strata(rect_area_arrivals(light, *rect, p));
            continue;
        }
        if (const auto* field = std::get_if<LightFieldLight>(&light.kind)) {
            const int cells = field->table.u_cells * field->table.v_cells;
            for (int c = 0; c < cells; ++c) strata(light_field_arrivals(light, *field, c, p));
            continue;
        }
        const std::optional<LightArrival> a = light_arrival(light, p);
        if (!a || dot(N, a->to_light) < kFrontSideThreshold) continue;
        double visibility = 1;
        if (light.shadows && pl.area_samples.empty()) {
            visibility = blocked(hit, a->to_light, a->distance, counts) ? 0 : 1;
        } else if (light.shadows) {
            visibility = 0;  // grid area: the hierarchical weights of the unblocked sub-lights
            for (const ShadowSample& s : pl.area_samples) {
                const Vec3 to = s.position - p;
                const double d = length(to);
                if (d > 0 && !blocked(hit, to / d, d, counts)) visibility += s.weight;
            }
        }
        if (visibility > 0)
            sum += direct_light(m, N, D, a->to_light, a->intensity, terms_) * visibility;
    }
    if (environment_ && environment_->environment().sampling == EnvironmentSampling::kImportance) {
        // One importance sample of the map, weighted against the BSDF direction (whose miss adds
        // the other half of the power heuristic in path()).
        if (const auto s =
                environment_->sample(hash_uniform(4 * key + 2), hash_uniform(4 * key + 3))) {
            const double cos = dot(N, s->direction);
            if (cos >= kFrontSideThreshold && !blocked(hit, s->direction, INFINITY, counts)) {
                const Rgb L = environment_->radiance(s->direction) * (1 / kPi);
                sum += direct_light(m, N, D, s->direction, L, terms_) *
                       power_weight_over_pdf(s->pdf, cos / kPi);
            }
        }
    }
    return sum;
}

Rgb PathTracer::path(const Ray& camera_ray, std::uint64_t key, RayCounts& counts) const {
    Rgb radiance, throughput{1, 1, 1};
    Ray ray = camera_ray;
    double bsdf_pdf = 0;  // the density of the direction that reached the current hit
    for (int k = 0; k <= gi_.bounces + 1; ++k) {
        const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
        if (!hit) {
            if (k == 0 && environment_ && environment_->environment().visible_to_camera &&
                (terms_ & kTermBackground)) {
                radiance += environment_->radiance(ray.direction);
            } else if (k > 0 && environment_) {
                const bool weighted =
                    environment_->environment().sampling == EnvironmentSampling::kImportance;
                const double w =
                    weighted ? power_weight_over_pdf(bsdf_pdf, environment_->pdf(ray.direction)) *
                                   bsdf_pdf
                             : 1;
                radiance += throughput * environment_->radiance(ray.direction) * w;
            } else {
                radiance += throughput * background_;
            }
            break;
        }
        const Vec3 D = ray.direction;
        const Vec3 N = dot(hit->normal, D) > 0 ? -hit->normal : hit->normal;
        const Material& m = scene_.materials[scene_.objects[hit->object].material];
        if (m.emission) radiance += throughput * *m.emission;
        if (k == gi_.bounces + 1) break;
        const std::uint64_t vertex = mix_key(key, static_cast<std::uint64_t>(k));
        radiance += throughput * next_event(m, *hit, N, D, vertex, counts);
        const Vec3 w = cosine_direction(N, hash_uniform(4 * vertex), hash_uniform(4 * vertex + 1));
        const double cos = dot(N, w);
        if (!(cos >= kFrontSideThreshold)) break;
        throughput = throughput * direct_light(m, N, D, w, {1, 1, 1}, terms_) * (1 / cos);
        if (!(throughput.r > 0 || throughput.g > 0 || throughput.b > 0)) break;
        bsdf_pdf = cos / kPi;
        ray = {hit->point, w};
        ++counts.reflection;
    }
    return radiance;
}

Rgb PathTracer::trace_primary(const Ray& ray, RayCounts& counts) const {
    const std::uint64_t key = point_key(point_key(gi_.seed, ray.origin), ray.direction);
    Rgb sum;
    for (int i = 0; i < gi_.samples; ++i) {
        sum += path(ray, mix_key(key, static_cast<std::uint64_t>(i) + 0x5bd1e995ULL), counts);
    }
    return sum * (1.0 / gi_.samples);
}

}  // namespace cc
