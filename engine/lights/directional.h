// A directional light: L = −direction everywhere, I unattenuated, its shadow ray unbounded.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "engine/lights/arrival.h"
#include "scene/scene.h"

namespace cc::lights {

class Directional : public WithoutKnobs<DirectionalLight> {
  public:
    using Kind = DirectionalLight;
    static constexpr bool kSampled = false;

    Directional(const Light& light, const DirectionalLight& kind) : light_(&light), kind_(&kind) {}
    const Light& light() const { return *light_; }

    std::optional<LightArrival> arrival(const Vec3&) const {
        return LightArrival{-kind_->direction, std::numeric_limits<double>::infinity(),
                            light_->intensity};
    }
    void arrivals(const PointLanes& points, ArrivalLanes& out) const {
        for (int i = 0; i < kLanes; ++i) {
            out.to_light.set(i, -kind_->direction);
            out.distance[i] = std::numeric_limits<double>::infinity();
            out.r[i] = light_->intensity.r;
            out.g[i] = light_->intensity.g;
            out.b[i] = light_->intensity.b;
        }
        out.reaches = points.present;
    }
    std::span<const ShadowSample> shadow_samples() const { return {}; }

  private:
    const Light* light_;
    const DirectionalLight* kind_;
};

template <>
struct EngineLight<DirectionalLight> {
    using type = Directional;
};

}  // namespace cc::lights
