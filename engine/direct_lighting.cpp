#include "engine/direct_lighting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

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
                                const Vec3& D, const SampleNumbers& xi, RayCounts& counts) const {
    const Environment& env = light.environment();
    const bool importance = env.sampling == EnvironmentSampling::kImportance;
    // f(ω)/p: the integrand over a density, where ω of radiance L reaches the front side
    // unshadowed; the direction's weight over its density is the weight its shadow ray carries.
    auto term = [&](const Vec3& w, const Rgb& L, double weight_over_pdf) -> Rgb {
        const LightArrival a{w, INFINITY, L * (1 / std::numbers::pi)};
        return environment_arrival(m, N, D, a, [&](const LightArrival& arrival) {
            return RayVisibility::seen(geometry, hit, arrival, {}, counts) > 0 ? weight_over_pdf
                                                                               : 0.0;
        });
    };
    const auto n = static_cast<std::uint32_t>(env.samples);
    // By chunks of samples: their directions, densities and texels first, then their terms in
    // the samples' order. A direction's table and texel reads do not wait for the previous
    // sample's shadow ray, so their cache misses overlap (the importance map's tables are a few
    // MB); the sums are the same, in the same order.
    struct Drawn {
        Vec3 wb;
        double pb = 0;
        EnvironmentLight::Lookup at;
        std::optional<EnvironmentLight::Sample> s;
        double pbl = 0;
    };
    constexpr std::uint32_t kChunk = 16;
    std::array<Drawn, kChunk> drawn;
    Rgb sum;
    // The chunk's pairs as lanes (engine/sobol.h): the BSDF's, then the map's.
    static_assert(kChunk == kLanes);
    SobolLanes bsdf_pairs{}, light_pairs{};
    for (std::uint32_t first = 0; first < n; first += kChunk) {
        const std::uint32_t count = std::min(kChunk, n - first);
        for (std::uint32_t k = 0; k < count; ++k) {
            const auto lane = static_cast<int>(k);
            xi.sequence.set_lane(bsdf_pairs, lane, xi.index + first + k, xi.first_pair);
            if (importance)
                xi.sequence.set_lane(light_pairs, lane, xi.index + first + k, xi.first_pair + 1);
        }
        scrambled_sobol_lanes(bsdf_pairs);
        std::array<std::optional<EnvironmentLight::Sample>, kChunk> samples;
        if (importance) {
            scrambled_sobol_lanes(light_pairs);
            light.sample_lanes(light_pairs.x, light_pairs.y, static_cast<int>(count),
                               samples.data());
        }
        for (std::uint32_t k = 0; k < count; ++k) {
            Drawn& d = drawn[k];
            const Uniform2 xb{bsdf_pairs.x[k], bsdf_pairs.y[k]};
            d.wb = cosine_direction(N, xb.x1, xb.x2);
            d.pb = std::max(0.0, dot(N, d.wb)) / std::numbers::pi;
            if (!importance) {
                if (d.pb > 0) d.at.radiance = light.radiance(d.wb);
                continue;
            }
            if (d.pb > 0) d.at = light.lookup(d.wb);
            d.s = samples[k];
            if (d.s) d.pbl = std::max(0.0, dot(N, d.s->direction)) / std::numbers::pi;
        }
        for (std::uint32_t k = 0; k < count; ++k) {
            const Drawn& d = drawn[k];
            if (!importance) {
                if (d.pb > 0) sum += term(d.wb, d.at.radiance, 1 / d.pb);
                continue;
            }
            if (d.pb > 0) sum += term(d.wb, d.at.radiance, power_weight_over_pdf(d.pb, d.at.pdf));
            if (d.s)
                sum += term(d.s->direction, d.s->radiance, power_weight_over_pdf(d.s->pdf, d.pbl));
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
