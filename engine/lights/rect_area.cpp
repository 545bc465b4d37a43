#include "engine/lights/rect_area.h"

#include <cmath>

namespace cc {

CROSSCHECK_LANE_CLONES void rect_strata_lanes(const RectAreaLight& rect, const Vec3& normal,
                                              const Vec3& p, int count, StratumLanes& io) {
    const int n = rect.samples;
    const double inv = 1.0 / (static_cast<double>(n) * n);
    const bool power_of_two = (n & (n - 1)) == 0;
    const double inv_n = 1.0 / n, n_d = n;
    const Vec3 c = rect.center, e1 = rect.axis1, e2 = rect.axis2;
    for (int s = 0; s < count; ++s) {
        // u = a/n − ½, v = b/n − ½; to = C + u·A1 + v·A2 − p; d = |to|; L = to/d.
        const double u = (power_of_two ? io.a[s] * inv_n : io.a[s] / n_d) - 0.5;
        const double v = (power_of_two ? io.b[s] * inv_n : io.b[s] / n_d) - 0.5;
        const double tx = c.x + e1.x * u + e2.x * v - p.x;
        const double ty = c.y + e1.y * u + e2.y * v - p.y;
        const double tz = c.z + e1.z * u + e2.z * v - p.z;
        const double d = std::sqrt(tx * tx + ty * ty + tz * tz);
        const double lx = tx / d, ly = ty / d, lz = tz / d;
        const double cos_light = -(normal.x * lx + normal.y * ly + normal.z * lz);
        io.lx[s] = lx;
        io.ly[s] = ly;
        io.lz[s] = lz;
        io.d[s] = d;
        io.cos_light[s] = cos_light;
        io.scale[s] = cos_light * inv / (d * d);
    }
}

std::vector<LightArrival> rect_area_arrivals(const Light& light, const RectAreaLight& rect,
                                             const Vec3& p) {
    std::vector<LightArrival> out;
    out.reserve(static_cast<std::size_t>(rect.samples) * static_cast<std::size_t>(rect.samples));
    for_each_stratum_arrival(rect, p, point_key(rect.seed, p), RectAreaEmission{light},
                             [&](const LightArrival& a) { out.push_back(a); });
    return out;
}

}  // namespace cc
