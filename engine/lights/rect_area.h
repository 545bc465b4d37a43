// A rectangular area light (scene.h RectAreaLight), sampled per shading point: its arrivals at p
// are its strata, each a point light with its own shadow ray.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/lights/arrival.h"
#include "engine/sampling.h"
#include "scene/scene.h"

namespace cc {

// The key of a sampled light's numbers at p: point_key(seed, p), and for the path tracer's path
// number `path` that key mixed with it, so that each of the paths sharing a point jitters the
// strata anew.
inline std::uint64_t stratum_key(std::uint64_t seed, const Vec3& p,
                                 const std::optional<std::uint64_t>& path) {
    return path ? mix_key(point_key(seed, p), *path) : point_key(seed, p);
}

// f(arrival) for each stratum of a rectangle's samples×samples grid at p, in order: stratum
// (i, j) at u = (i + ξ1)/n − ½, v = (j + ξ2)/n − ½, y = C + u·A1 + v·A2, ξ = jitter(i, j). Each is
// a point light at y of intensity I·⟨n_l·(p − y)/|p − y|⟩/(n²·d²) (Lambertian emitter of radiance
// π·I/A, one-sided towards n_l = normalize(A1 × A2)): the Monte Carlo estimate of ∫ L cos θ' /d² dA
// over the rectangle, in the lecture's units. Strata facing away from p are left out. emitted(L, I)
// sets the intensity I of the stratum seen along L, or returns false when it sends nothing.
// `normal`: n_l, which the caller may have computed once for every point.
inline Vec3 rect_area_normal(const RectAreaLight& rect) {
    return normalize(cross(rect.axis1, rect.axis2));
}
template <class Jitter, class Emitted, class F>
void for_each_jittered_stratum(const RectAreaLight& rect, const Vec3& normal, const Vec3& p,
                               const Jitter& jitter, const Emitted& emitted, F&& f) {
    const int n = rect.samples;
    const double inv = 1.0 / (static_cast<double>(n) * n);
    // x/n is x·(1/n) to the bit where n is a power of two (1/n exact, the product exact): the
    // cheaper multiplication then, the division otherwise.
    const bool power_of_two = (n & (n - 1)) == 0;
    const double inv_n = 1.0 / n;
    const auto over_n = [&](double x) { return power_of_two ? x * inv_n : x / n; };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Uniform2 xi = jitter(i, j);
            const double u = over_n(i + xi.x1) - 0.5;
            const double v = over_n(j + xi.x2) - 0.5;
            const Vec3 to = rect.center + rect.axis1 * u + rect.axis2 * v - p;
            const double d = length(to);
            if (!(d > 0)) continue;
            const Vec3 L = to / d;
            const double cos_light = -dot(normal, L);
            if (!(cos_light > 0)) continue;
            Rgb intensity;
            if (!emitted(L, intensity)) continue;
            f(LightArrival{L, d, intensity * (cos_light * inv / (d * d))});
        }
    }
}

template <class Jitter, class Emitted, class F>
void for_each_jittered_stratum(const RectAreaLight& rect, const Vec3& p, const Jitter& jitter,
                               const Emitted& emitted, F&& f) {
    for_each_jittered_stratum(rect, rect_area_normal(rect), p, jitter, emitted, f);
}

// The same with ξ from a hash of (key, i, j).
template <class Emitted, class F>
void for_each_stratum_arrival(const RectAreaLight& rect, const Vec3& p, std::uint64_t key,
                              const Emitted& emitted, F&& f) {
    const auto hashed = [key](int i, int j) {
        const std::uint64_t k =
            mix_key(key, static_cast<std::uint64_t>(j) * 65536u + static_cast<std::uint64_t>(i));
        return Uniform2{hash_uniform(2 * k), hash_uniform(2 * k + 1)};
    };
    for_each_jittered_stratum(rect, p, hashed, emitted, f);
}

// The emitted(L, I) of a rect_area light: its intensity, always.
struct RectAreaEmission {
    const Light& light;
    bool operator()(const Vec3&, Rgb& intensity) const {
        intensity = light.intensity;
        return true;
    }
};

// The strata at p as a list (for tests), their numbers from point_key(seed, p).
std::vector<LightArrival> rect_area_arrivals(const Light& light, const RectAreaLight& rect,
                                             const Vec3& p);

}  // namespace cc

namespace cc::lights {

class RectArea {
  public:
    using Kind = RectAreaLight;
    static constexpr bool kSampled = true;  // arrivals are random strata (engine/lights/light.h)

    RectArea(const Light& light, const RectAreaLight& kind)
        : light_(&light), kind_(&kind), normal_(rect_area_normal(kind)) {}
    const Light& light() const { return *light_; }

    // One cell: the whole rectangle (engine/lights/light.h).
    int cells() const { return 1; }
    // f(arrival) for every stratum at p, from stratum_key(seed, p, path).
    template <class F>
    void for_each_arrival(int, const Vec3& p, const std::optional<std::uint64_t>& path,
                          F&& f) const {
        for_each_stratum_arrival(*kind_, p, stratum_key(kind_->seed, p, path),
                                 RectAreaEmission{*light_}, f);
    }

    // The same with ξ = jitter(i, j) for stratum (i, j) of the grid × grid strata: the path
    // tracer's sequence.
    int grid() const { return kind_->samples; }
    int strata() const { return kind_->samples * kind_->samples; }
    template <class Jitter, class F>
    void for_each_jittered_arrival(const Vec3& p, const Jitter& jitter, F&& f) const {
        for_each_jittered_stratum(*kind_, normal_, p, jitter, RectAreaEmission{*light_}, f);
    }

    // samples × samples strata; the seed offset per run.
    static bool has_sample_count() { return true; }
    static void set_sample_count(RectAreaLight& kind, int n) { kind.samples = n; }
    static void offset_seed(RectAreaLight& kind, std::uint64_t by) { kind.seed += by; }

  private:
    const Light* light_;
    const RectAreaLight* kind_;
    Vec3 normal_;  // n_l, once (the path tracer asks for the strata at every hit)
};

template <>
struct EngineLight<RectAreaLight> {
    using type = RectArea;
};

}  // namespace cc::lights
