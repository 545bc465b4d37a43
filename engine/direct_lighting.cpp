#include "engine/direct_lighting.h"

#include <cmath>
#include <numbers>

#include "engine/sampling.h"
#include "engine/visibility.h"

namespace cc {

std::vector<ActiveLight> active_lights(const Scene& scene, const std::vector<bool>& mask) {
    std::vector<ActiveLight> out;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (mask.empty() || (i < mask.size() && mask[i])) {
            out.push_back({&scene.lights[i], prepare_light(scene.lights[i])});
        }
    }
    return out;
}

Rgb DirectLighting::environment(const EnvironmentLight& light, const EmbreeScene& geometry,
                                const Material& m, const SurfaceHit& hit, const Vec3& N,
                                const Vec3& D, RayCounts& counts) const {
    const Environment& env = light.environment();
    const bool importance = env.sampling == EnvironmentSampling::kImportance;
    const std::uint64_t key = point_key(env.seed, hit.point);
    // f(ω)/p: the integrand over a density, where ω of radiance L reaches the front side
    // unshadowed; the direction's weight over its density is the weight its shadow ray carries.
    auto term = [&](const Vec3& w, const Rgb& L, double weight_over_pdf) -> Rgb {
        const LightArrival a{w, INFINITY, L * (1 / std::numbers::pi)};
        return environment_arrival(m, N, D, a, [&](const LightArrival& arrival) {
            return RayVisibility::seen(geometry, hit, arrival, {}, counts) > 0 ? weight_over_pdf
                                                                               : 0.0;
        });
    };
    // The samples of each strategy are one rotated Hammersley set, its shift drawn per point.
    const Uniform2 bsdf_shift{hash_uniform(4 * key), hash_uniform(4 * key + 1)};
    const Uniform2 light_shift{hash_uniform(4 * key + 2), hash_uniform(4 * key + 3)};
    const auto n = static_cast<std::uint32_t>(env.samples);
    Rgb sum;
    for (std::uint32_t i = 0; i < n; ++i) {
        const Uniform2 xb = rotated_hammersley(i, n, bsdf_shift);
        const Vec3 wb = cosine_direction(N, xb.x1, xb.x2);
        const double pb = std::max(0.0, dot(N, wb)) / std::numbers::pi;
        if (!importance) {
            if (pb > 0) sum += term(wb, light.radiance(wb), 1 / pb);
            continue;
        }
        if (pb > 0) {
            const EnvironmentLight::Lookup at = light.lookup(wb);
            sum += term(wb, at.radiance, power_weight_over_pdf(pb, at.pdf));
        }
        const Uniform2 xl = rotated_hammersley(i, n, light_shift);
        if (const auto s = light.sample(xl.x1, xl.x2)) {
            const double pl = s->pdf;
            const double pbl = std::max(0.0, dot(N, s->direction)) / std::numbers::pi;
            sum += term(s->direction, s->radiance, power_weight_over_pdf(pl, pbl));
        }
    }
    return sum * (1.0 / env.samples);
}

Rgb DirectLighting::scaled(const Material& m, const Vec3& N, const Vec3& D, const Vec3& L,
                           const Rgb& I) const {
    Rgb c;
    for (unsigned term : {unsigned{kTermDiffuse}, unsigned{kTermGlossy}}) {
        if (!(terms_ & term)) continue;
        const double f = (fault_.term & term) ? fault_.factor : 1.0;
        c += direct_light(m, N, D, L, I, term) * f;
    }
    return c;
}

Rgb DirectLighting::behind(const Material& m, const Vec3& N, const LightArrival& a) const {
    if (fault_.kind != FaultInjection::Kind::kUnclampedNdotL || !m.diffuse ||
        !(terms_ & kTermDiffuse)) {
        return {};
    }
    return *m.diffuse * a.intensity * dot(N, a.to_light);
}

}  // namespace cc
