// POV-Ray's grid area light: shaded as a point light at its centre, its visibility the weighted
// verdicts of its n1 × n2 sub-lights (docs/povray-facts.md §4.5).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/lights/positional.h"
#include "scene/scene.h"

namespace cc {

// POV-Ray's grid area light samples: C + (u/(n1−1) − ½)·A1 + (v/(n2−1) − ½)·A2, with the
// weights of its hierarchical averaging at the default `adaptive 100` (always fully subdivided):
// rec(u1,v1,u2,v2) averages its 4 corners, or, while either side spans more than one cell, the 4
// sub-rectangles [u1,⌊m⌋], [⌈m⌉,u2] (same in v). The weights sum to 1.
std::vector<ShadowSample> grid_area_samples(const GridAreaLight& light);

}  // namespace cc

namespace cc::lights {

class GridArea {
  public:
    using Kind = GridAreaLight;
    static constexpr bool kSampled = false;

    GridArea(const Light& light, const GridAreaLight& kind)
        : light_(&light), kind_(&kind), samples_(grid_area_samples(kind)) {}
    const Light& light() const { return *light_; }

    std::optional<LightArrival> arrival(const Vec3& p) const {
        return positional_arrival(light_->intensity, kind_->center, kind_->falloff, p);
    }
    void arrivals(const PointLanes& points, ArrivalLanes& out) const {
        positional_arrivals(light_->intensity, kind_->center, kind_->falloff, points, out);
    }
    // The sub-lights, weighted.
    std::span<const ShadowSample> shadow_samples() const { return samples_; }

    // The sample count: n × n sub-lights.
    static bool has_sample_count() { return true; }
    static void set_sample_count(GridAreaLight& kind, int n) { kind.n1 = kind.n2 = n; }
    static void offset_seed(GridAreaLight&, std::uint64_t) {}

  private:
    const Light* light_;
    const GridAreaLight* kind_;
    std::vector<ShadowSample> samples_;
};

template <>
struct EngineLight<GridAreaLight> {
    using type = GridArea;
};

}  // namespace cc::lights
