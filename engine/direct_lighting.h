// What one light's arrival adds at a hit, for every integrator (local, Whitted, path): the one
// place that applies the front-side test, the injected fault (engine/fault_injection.h) and the
// light's visibility, for the scene's lights and the environment (Environment::kLightName). An
// integrator keeps its recursion and chooses the visibility policy: what its shadow rays see of the
// arrival (engine/visibility.h).
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/embree_scene.h"
#include "engine/fault_injection.h"
#include "engine/lights/environment.h"
#include "engine/lights/light.h"
#include "engine/ray_counts.h"
#include "engine/shading.h"
#include "scene/scene.h"

namespace cc {

// A light a render uses: the scene's light and its engine light (engine/lights/light.h).
struct ActiveLight {
    const Light* light;
    PreparedLight source;

    bool sampled() const {
        return std::visit([](const auto& s) { return std::decay_t<decltype(s)>::kSampled; },
                          source);
    }
    // The arrival at p of a light with one arrival per point; nullopt for a sampled light.
    std::optional<LightArrival> arrival(const Vec3& p) const {
        return std::visit(
            [&](const auto& s) -> std::optional<LightArrival> {
                if constexpr (std::decay_t<decltype(s)>::kSampled) {
                    return std::nullopt;
                } else {
                    return s.arrival(p);
                }
            },
            source);
    }
    // Where its shadow rays aim (empty: one ray along the arrival, and for a sampled light).
    std::span<const ShadowSample> shadow_samples() const {
        return std::visit(
            [](const auto& s) -> std::span<const ShadowSample> {
                if constexpr (std::decay_t<decltype(s)>::kSampled) {
                    return {};
                } else {
                    return s.shadow_samples();
                }
            },
            source);
    }
};

// The light mask: the scene's lights a render enables, in scene order, prepared. `mask` empty:
// every light; else mask[i] enables light i (RenderOptions::lights).
std::vector<ActiveLight> active_lights(const Scene& scene, const std::vector<bool>& mask);

class DirectLighting {
  public:
    DirectLighting(unsigned terms, const FaultInjection& fault) : terms_(terms), fault_(fault) {}

    unsigned terms() const { return terms_; }
    // Whether a fault is injected at all (MaterialSet::kPlain is compiled without faults).
    bool faults() const { return fault_.kind != FaultInjection::Kind::kNone; }

    // Light `light`'s arrival `a` at a hit with the viewer-facing normal N, seen along D:
    //   behind the surface (N·L < 1e-10): nothing (ρd·(N·L)·I under kUnclampedNdotL);
    //   else direct_light(m, N, D, L, I), `term` scaled under kScaleTerm for this light, and
    //   seen by the light's visibility policy `seen(a)` when the light casts shadows:
    //   - a double V, the weight of the shadow samples that see the light: direct_light·V
    //     (nothing where V = 0, no shading at all);
    //   - an Rgb S, the light's intensity after the surfaces its shadow ray crosses: direct_light
    //     with I = S (nothing where |S| ≤ 1e-10 in every channel, POV-Ray trace.cpp).
    // With kSet = kPlain no fault is injected (the caller's materials and options say so).
    template <MaterialSet kSet = MaterialSet::kAny, typename Seen>
    Rgb arrival_light(const Material& m, const Light& light, const Vec3& N, const Vec3& D,
                      const LightArrival& a, const Seen& seen) const {
        return lit<kSet>(m, light.name, light.shadows, N, D, a, seen);
    }

    // The same for one direction of the environment (it always casts shadows), a light named
    // Environment::kLightName for kScaleTerm. kUnclampedNdotL is the scene's lights' fault: a
    // direction behind the surface adds nothing (seen(a) carries the estimate's weight, which the
    // unclamped term behind the surface would not be given).
    template <typename Seen>
    Rgb environment_arrival(const Material& m, const Vec3& N, const Vec3& D, const LightArrival& a,
                            const Seen& seen) const {
        if (!(dot(N, a.to_light) >= kFrontSideThreshold)) return {};
        return lit<MaterialSet::kAny>(m, Environment::kLightName, true, N, D, a, seen);
    }

    // The environment's direct light at a hit, the lecture's local model with the map as a
    // continuum of directional lights: a solid angle dω of radiance L is a directional light of
    // intensity L·dω/π (under it a Lambert surface gives ρd·L·cos θ·dω/π, Cycles'
    // (ρd/π)·L·cos θ·dω):
    //   E = ∫ environment_arrival(m, N, D, {ω, ∞, L(ω)/π}, V) dω,
    // V(ω) the shadow ray along ω (RayVisibility: t > ε, no far end, as a directional light's).
    // Estimated with n = `samples` directions per strategy, each strategy's n numbers a rotated
    // Hammersley set (engine/sampling.h) whose shift is a hash of (seed, p):
    //   bsdf:        E ≈ (1/n) Σ f(ω_b)/p_b(ω_b),  ω_b cosine-weighted about N, p_b = cos θ/π
    //   importance:  E ≈ (1/n) Σ [f(ω_l)·w_l/p_l(ω_l) + f(ω_b)·w_b/p_b(ω_b)],
    //                w_l = p_l²/(p_l² + p_b²), w_b = p_b²/(p_b² + p_l²)
    //                (power heuristic, docs/cycles-facts.md §5.2)
    // Directions behind N contribute nothing. Each shadow ray is counted in counts.shadow.
    Rgb environment(const EnvironmentLight& light, const EmbreeScene& geometry, const Material& m,
                    const SurfaceHit& hit, const Vec3& N, const Vec3& D, RayCounts& counts) const;

  private:
    // arrival_light for the light named `name`, which casts shadows when `shadows`.
    template <MaterialSet kSet, typename Seen>
    Rgb lit(const Material& m, std::string_view name, bool shadows, const Vec3& N, const Vec3& D,
            const LightArrival& a, const Seen& seen) const {
        if (!(dot(N, a.to_light) >= kFrontSideThreshold)) {
            if constexpr (kSet == MaterialSet::kAny) return behind(m, N, a);
            return {};
        }
        using Visibility = std::decay_t<decltype(seen(a))>;
        if constexpr (std::is_same_v<Visibility, Rgb>) {
            const Rgb S = shadows ? seen(a) : a.intensity;
            if (!(std::abs(S.r) > 1e-10 || std::abs(S.g) > 1e-10 || std::abs(S.b) > 1e-10)) {
                return {};
            }
            if (kSet == MaterialSet::kAny && scales(name)) return scaled(m, N, D, a.to_light, S);
            return direct_light<kSet>(m, N, D, a.to_light, S, terms_);
        } else {
            const double visibility = shadows ? seen(a) : 1.0;
            if (visibility == 0) return {};
            if (kSet == MaterialSet::kAny && scales(name)) {
                return scaled(m, N, D, a.to_light, a.intensity) * visibility;
            }
            return direct_light<kSet>(m, N, D, a.to_light, a.intensity, terms_) * visibility;
        }
    }
    // kScaleTerm applies to the light named `name`.
    bool scales(std::string_view name) const {
        return fault_.kind == FaultInjection::Kind::kScaleTerm &&
               (fault_.light.empty() || fault_.light == name);
    }
    // The lit terms with `term` times `factor`.
    Rgb scaled(const Material& m, const Vec3& N, const Vec3& D, const Vec3& L, const Rgb& I) const;
    // kUnclampedNdotL: ρd·(N·L)·I from a light behind the surface; else nothing.
    Rgb behind(const Material& m, const Vec3& N, const LightArrival& a) const;

    unsigned terms_;
    FaultInjection fault_;
};

}  // namespace cc
