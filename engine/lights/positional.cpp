#include "engine/lights/positional.h"

#include <variant>

namespace cc {

double falloff_factor(const Falloff& falloff, double d) {
    return std::visit([d](const auto& f) { return falloff_factor(f, d); }, falloff);
}

std::optional<LightArrival> positional_arrival(const Rgb& intensity, const Vec3& position,
                                               const Falloff& falloff, const Vec3& p) {
    return std::visit([&](const auto& f) { return positional_arrival(intensity, position, f, p); },
                      falloff);
}

namespace {

// positional_arrival() on every lane: the same operations in the same order, so the same bits.
// The light's numbers are copied into locals, so the compiler need not reload them after each
// store to `out` (which they might alias), and the flags have a loop of their own: a loop that
// mixes bytes and doubles is not vectorized.
template <typename F>
CROSSCHECK_LANE_CLONES void positional_lanes(const Vec3& position, const Rgb& intensity,
                                             const F& falloff, const PointLanes& points,
                                             ArrivalLanes& out) {
    const double cx = position.x, cy = position.y, cz = position.z;
    const double ir = intensity.r, ig = intensity.g, ib = intensity.b;
    const F fall = falloff;
    const Vec3Lanes& p = points.p;
    for (int k = 0; k < kLanes; ++k) {
        const double x = cx - p.x[k], y = cy - p.y[k], z = cz - p.z[k];
        const double d = std::sqrt(x * x + y * y + z * z);
        out.to_light.x[k] = x / d;
        out.to_light.y[k] = y / d;
        out.to_light.z[k] = z / d;
        out.distance[k] = d;
        const double f = falloff_factor(fall, d);
        out.r[k] = ir * f;
        out.g[k] = ig * f;
        out.b[k] = ib * f;
    }
    for (int k = 0; k < kLanes; ++k) out.reaches[k] = points.present[k] && out.distance[k] > 0;
}

}  // namespace

void positional_arrivals(const Rgb& intensity, const Vec3& position, const Falloff& falloff,
                         const PointLanes& points, ArrivalLanes& out) {
    std::visit([&](const auto& f) { positional_lanes(position, intensity, f, points, out); },
               falloff);
}

}  // namespace cc
