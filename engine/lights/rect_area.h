// A rectangular area light (scene.h RectAreaLight), sampled per shading point: its arrivals at p
// are its strata, each a point light with its own shadow ray.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/lanes.h"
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
// The geometry of up to kLanes strata at p as lanes (engine/lanes.h): stratum s of a chunk has
// a[s] = i + ξ1, b[s] = j + ξ2, and gets its direction L, distance d, cos_light = −n_l·L and its
// intensity's factor cos_light·inv/d² (inv = 1/n²), each by the operations of the one-stratum
// form above, in its order, so the same bits; x/n is x·(1/n) where n is a power of two (1/n
// exact, so the product is the quotient). A stratum with d = 0 has NaN in L, which no caller
// reads.
struct StratumLanes {
    alignas(64) double a[kLanes], b[kLanes];
    alignas(64) double lx[kLanes], ly[kLanes], lz[kLanes];
    alignas(64) double d[kLanes], cos_light[kLanes], scale[kLanes];
};
void rect_strata_lanes(const RectAreaLight& rect, const Vec3& normal, const Vec3& p, int count,
                       StratumLanes& io);

template <class Jitter, class Emitted, class F>
void for_each_jittered_stratum(const RectAreaLight& rect, const Vec3& normal, const Vec3& p,
                               const Jitter& jitter, const Emitted& emitted, F&& f) {
    const int n = rect.samples;
    const int strata = n * n;
    StratumLanes lanes;
    // The strata in chunks of kLanes, in order: their numbers, their geometry as lanes, then
    // f for each that faces p.
    for (int first = 0; first < strata; first += kLanes) {
        const int count = std::min(kLanes, strata - first);
        for (int s = 0; s < count; ++s) {
            const int i = (first + s) % n, j = (first + s) / n;
            const Uniform2 xi = jitter(i, j);
            lanes.a[s] = i + xi.x1;
            lanes.b[s] = j + xi.x2;
        }
        rect_strata_lanes(rect, normal, p, count, lanes);
        for (int s = 0; s < count; ++s) {
            if (!(lanes.d[s] > 0)) continue;
            if (!(lanes.cos_light[s] > 0)) continue;
            const Vec3 L{lanes.lx[s], lanes.ly[s], lanes.lz[s]};
            Rgb intensity;
            if (!emitted(L, intensity)) continue;
            f(LightArrival{L, lanes.d[s], intensity * lanes.scale[s]});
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
