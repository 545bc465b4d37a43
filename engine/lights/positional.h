// What the lights at a position (point, spot and grid area lights) share: the distance falloff
// and the arrival from a position, one point at a time or on a packet's lanes.
#pragma once

#include <cmath>
#include <optional>

#include "engine/lights/arrival.h"
#include "scene/scene.h"

namespace cc {

// Distance attenuation at distance d:
//   none: 1;  inverse-square (lecture): 1/d²;  POV-Ray fade: 2 / (1 + (d/fade_distance)^power).
// One rule per type, so a batch dispatches on the falloff once, not per point.
inline double falloff_factor(const NoFalloff&, double) {
    return 1.0;
}
inline double falloff_factor(const InverseSquareFalloff&, double d) {
    return 1.0 / (d * d);
}
inline double falloff_factor(const PovrayFade& fade, double d) {
    return 2.0 / (1.0 + std::pow(d / fade.distance, fade.power));
}
double falloff_factor(const Falloff& falloff, double d);

// The arrival at p from a light of intensity I at `position` with falloff F:
// L = (y − p)/|y − p|, nothing at the light itself.
template <typename F>
std::optional<LightArrival> positional_arrival(const Rgb& intensity, const Vec3& position,
                                               const F& falloff, const Vec3& p) {
    const Vec3 to = position - p;
    const double d = length(to);
    if (!(d > 0)) return std::nullopt;
    return LightArrival{to / d, d, intensity * falloff_factor(falloff, d)};
}
std::optional<LightArrival> positional_arrival(const Rgb& intensity, const Vec3& position,
                                               const Falloff& falloff, const Vec3& p);

// positional_arrival on every lane of `points`, bit for bit: one dispatch on the falloff, and
// the arithmetic on all lanes at once.
void positional_arrivals(const Rgb& intensity, const Vec3& position, const Falloff& falloff,
                         const PointLanes& points, ArrivalLanes& out);

}  // namespace cc
