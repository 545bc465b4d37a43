#include "engine/lights/rect_area.h"

#include <cmath>

namespace cc {

namespace {

// rect_strata_lanes for the strata [0, count) with u = a/n − ½ and v = b/n − ½ from `scaled`.
// Inlined in each clone, one loop per form of the division: a branch in the loop would keep the
// compiler from vectorising it (a division it cannot if-convert).
template <class Scaled>
inline void strata_geometry(const RectAreaLight& rect, const Vec3& normal, const Vec3& p, int count,
                            double inv, const Scaled& scaled, StratumLanes& io) {
    const Vec3 c = rect.center, e1 = rect.axis1, e2 = rect.axis2;
    for (int s = 0; s < count; ++s) {
        // to = C + u·A1 + v·A2 − p; d = |to|; L = to/d.
        const double u = scaled(io.a[s]) - 0.5;
        const double v = scaled(io.b[s]) - 0.5;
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

}  // namespace

CROSSCHECK_LANE_CLONES void rect_strata_lanes(const RectAreaLight& rect, const Vec3& normal,
                                              const Vec3& p, int count, StratumLanes& io) {
    const int n = rect.samples;
    const double inv = 1.0 / (static_cast<double>(n) * n);
    if ((n & (n - 1)) == 0) {
        const double inv_n = 1.0 / n;  // exact: x/n = x·(1/n)
        strata_geometry(
            rect, normal, p, count, inv, [inv_n](double x) { return x * inv_n; }, io);
    } else {
        const double n_d = n;
        strata_geometry(
            rect, normal, p, count, inv, [n_d](double x) { return x / n_d; }, io);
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
