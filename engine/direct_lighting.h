// What one light's arrival adds at a hit, for every integrator (local, Whitted, path): the one
// place that applies the front-side test, the injected fault (engine/fault_injection.h) and the
// light's visibility. An integrator keeps its recursion and chooses the visibility policy: what
// its shadow rays see of the arrival (engine/visibility.h).
#pragma once

#include <type_traits>

#include "engine/fault_injection.h"
#include "engine/lights.h"
#include "engine/shading.h"
#include "scene/scene.h"

namespace cc {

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
        if (!(dot(N, a.to_light) >= kFrontSideThreshold)) {
            if constexpr (kSet == MaterialSet::kAny) return behind(m, N, a);
            return {};
        }
        using Visibility = std::decay_t<decltype(seen(a))>;
        if constexpr (std::is_same_v<Visibility, Rgb>) {
            const Rgb S = light.shadows ? seen(a) : a.intensity;
            if (!(std::abs(S.r) > 1e-10 || std::abs(S.g) > 1e-10 || std::abs(S.b) > 1e-10)) {
                return {};
            }
            if (kSet == MaterialSet::kAny && scales(light)) return scaled(m, N, D, a.to_light, S);
            return direct_light<kSet>(m, N, D, a.to_light, S, terms_);
        } else {
            const double visibility = light.shadows ? seen(a) : 1.0;
            if (visibility == 0) return {};
            if (kSet == MaterialSet::kAny && scales(light)) {
                return scaled(m, N, D, a.to_light, a.intensity) * visibility;
            }
            return direct_light<kSet>(m, N, D, a.to_light, a.intensity, terms_) * visibility;
        }
    }

  private:
    // kScaleTerm applies to this light.
    bool scales(const Light& light) const {
        return fault_.kind == FaultInjection::Kind::kScaleTerm &&
               (fault_.light.empty() || fault_.light == light.name);
    }
    // The lit terms with `term` times `factor`.
    Rgb scaled(const Material& m, const Vec3& N, const Vec3& D, const Vec3& L, const Rgb& I) const;
    // kUnclampedNdotL: ρd·(N·L)·I from a light behind the surface; else nothing.
    Rgb behind(const Material& m, const Vec3& N, const LightArrival& a) const;

    unsigned terms_;
    FaultInjection fault_;
};

}  // namespace cc
