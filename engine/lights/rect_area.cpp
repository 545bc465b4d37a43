#include "engine/lights/rect_area.h"

namespace cc {

std::vector<LightArrival> rect_area_arrivals(const Light& light, const RectAreaLight& rect,
                                             const Vec3& p) {
    std::vector<LightArrival> out;
    out.reserve(static_cast<std::size_t>(rect.samples) * static_cast<std::size_t>(rect.samples));
    for_each_stratum_arrival(rect, p, point_key(rect.seed, p), RectAreaEmission{light},
                             [&](const LightArrival& a) { out.push_back(a); });
    return out;
}

}  // namespace cc
