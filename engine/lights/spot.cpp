#include "engine/lights/spot.h"

#include <cmath>
#include <numbers>

namespace cc {

double spot_factor(const SpotProfile& profile, const Vec3& axis, const Vec3& to_light) {
    const double c = -dot(to_light, axis);
    if (const auto* b = std::get_if<BlenderSpotProfile>(&profile)) {
        // Cycles 3.4 kernel/light/common.h spot_light_attenuation, times its cos α (light.h).
        const double c0 = std::cos(b->spot_size_degrees * std::numbers::pi / 360);
        if (c <= c0) return 0;
        const double t = c - c0, w = (1 - c0) * b->blend;
        if (t < w) {
            const double x = t / w;
            return c * x * x * (3 - 2 * x);
        }
        return c;
    }
    const auto& p = std::get<PovraySpotProfile>(profile);
    if (c <= 0) return 0;
    double f = p.tightness == 0 ? 1.0 : std::pow(c, p.tightness);
    const double cos_radius = std::cos(p.radius_degrees * std::numbers::pi / 180);
    const double cos_falloff = std::cos(p.falloff_degrees * std::numbers::pi / 180);
    if (cos_radius > 0 && c < cos_radius) {
        if (c < cos_falloff) return 0;
        // radius == falloff leaves no transition band: the cone edge is a step.
        const double t = (c - cos_falloff) / (cos_radius - cos_falloff);
        f *= (3 - 2 * t) * t * t;
    }
    return f;
}

namespace lights {

Spot::Spot(const Light& light, const SpotLight& kind)
    : light_(&light), kind_(&kind), axis_(normalize(kind.point_at - kind.position)) {}

std::optional<LightArrival> Spot::arrival(const Vec3& p) const {
    auto a = positional_arrival(light_->intensity, kind_->position, kind_->falloff, p);
    if (!a) return a;
    const double f = spot_factor(kind_->profile, axis_, a->to_light);
    if (f == 0) return std::nullopt;
    a->intensity = a->intensity * f;
    return a;
}

void Spot::arrivals(const PointLanes& points, ArrivalLanes& out) const {
    positional_arrivals(light_->intensity, kind_->position, kind_->falloff, points, out);
    for (int i = 0; i < kLanes; ++i) {
        if (!out.reaches[i]) continue;
        const double f = spot_factor(kind_->profile, axis_, out.to_light.at(i));
        if (f == 0) {
            out.reaches[i] = false;
            continue;
        }
        out.r[i] *= f;
        out.g[i] *= f;
        out.b[i] *= f;
    }
}

}  // namespace lights
}  // namespace cc
