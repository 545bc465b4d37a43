// A point light: L towards its position, I·falloff(d) (the lecture's light-source table).
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "engine/lights/positional.h"
#include "scene/scene.h"

namespace cc::lights {

class Point : public WithoutKnobs<PointLight> {
  public:
    using Kind = PointLight;
    static constexpr bool kSampled = false;  // one arrival per point (engine/lights/light.h)

    Point(const Light& light, const PointLight& kind) : light_(&light), kind_(&kind) {}
    const Light& light() const { return *light_; }

    std::optional<LightArrival> arrival(const Vec3& p) const {
        return positional_arrival(light_->intensity, kind_->position, kind_->falloff, p);
    }
    void arrivals(const PointLanes& points, ArrivalLanes& out) const {
        positional_arrivals(light_->intensity, kind_->position, kind_->falloff, points, out);
    }
    std::span<const ShadowSample> shadow_samples() const { return {}; }

  private:
    const Light* light_;
    const PointLight* kind_;
};

template <>
struct EngineLight<PointLight> {
    using type = Point;
};

}  // namespace cc::lights
