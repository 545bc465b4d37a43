// A spotlight: a point light times the spot profile's factor (docs/povray-facts.md §4.2; scene.h
// BlenderSpotProfile for Cycles' profile).
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "engine/lights/positional.h"
#include "scene/scene.h"

namespace cc {

// POV-Ray spotlight (docs/povray-facts.md §4.2), c = −L·a with a = normalize(point_at − position):
//   c ≤ 0 → 0; f = c^tightness; if cos(radius) > 0 and c < cos(radius):
//   f *= smooth(cos(falloff), cos(radius), c), smooth = (3 − 2t)t², t = (c − lo)/(hi − lo).
// Blender spot (scene.h BlenderSpotProfile; Cycles 3.4 spot_light_attenuation): c = −L·a,
//   c ≤ c0 = cos(size/2) → 0; x = (c − c0)/((1 − c0)·blend), f = c·(3x² − 2x³) for x < 1, else c.
double spot_factor(const SpotProfile& profile, const Vec3& axis, const Vec3& to_light);

}  // namespace cc

namespace cc::lights {

class Spot : public WithoutKnobs<SpotLight> {
  public:
    using Kind = SpotLight;
    static constexpr bool kSampled = false;

    Spot(const Light& light, const SpotLight& kind);
    const Light& light() const { return *light_; }

    // Nothing outside the cone.
    std::optional<LightArrival> arrival(const Vec3& p) const;
    void arrivals(const PointLanes& points, ArrivalLanes& out) const;
    std::span<const ShadowSample> shadow_samples() const { return {}; }

  private:
    const Light* light_;
    const SpotLight* kind_;
    Vec3 axis_;  // normalize(point_at − position)
};

template <>
struct EngineLight<SpotLight> {
    using type = Spot;
};

}  // namespace cc::lights
