// The rect_area strata computed as lanes (rect_strata_lanes, engine/lights/rect_area.h) against
// the one-stratum form written out here, bit for bit, for grids of 1 to 7 strata a side (a
// power of two divides as a multiplication, the others as a division; over 16 strata they come
// in chunks) and points all around the rectangle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/lights/rect_area.h"

namespace cc {
namespace {

struct OneStratum {
    Vec3 L;
    double d = 0, cos_light = 0, scale = 0;
};

OneStratum one_stratum(const RectAreaLight& rect, const Vec3& normal, const Vec3& p, int i, int j,
                       const Uniform2& xi) {
    const int n = rect.samples;
    const double u = (i + xi.x1) / n - 0.5;
    const double v = (j + xi.x2) / n - 0.5;
    const Vec3 to = rect.center + rect.axis1 * u + rect.axis2 * v - p;
    OneStratum s;
    s.d = length(to);
    s.L = to / s.d;
    s.cos_light = -dot(normal, s.L);
    s.scale = s.cos_light * (1.0 / (static_cast<double>(n) * n)) / (s.d * s.d);
    return s;
}

TEST(RectStrataLanes, AreTheOneStratumFormToTheBit) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0, 1), coordinate(-3, 3);
    int compared = 0;
    for (int n = 1; n <= 7; ++n) {
        const RectAreaLight rect{{0.3, 1.9, -0.2}, {0.7, 0, 0.1}, {0, 0.05, 0.45}, n, 1};
        const Vec3 normal = rect_area_normal(rect);
        for (int point = 0; point < 200; ++point) {
            const Vec3 p{coordinate(rng), coordinate(rng), coordinate(rng)};
            std::vector<Uniform2> xi(static_cast<std::size_t>(n * n));
            for (Uniform2& x : xi) x = {unit(rng), unit(rng)};
            std::vector<OneStratum> lanes;
            StratumLanes io;
            for (int first = 0; first < n * n; first += kLanes) {
                const int count = std::min(kLanes, n * n - first);
                for (int s = 0; s < count; ++s) {
                    const int i = (first + s) % n, j = (first + s) / n;
                    io.a[s] = i + xi[static_cast<std::size_t>(first + s)].x1;
                    io.b[s] = j + xi[static_cast<std::size_t>(first + s)].x2;
                }
                rect_strata_lanes(rect, normal, p, count, io);
                for (int s = 0; s < count; ++s) {
                    lanes.push_back(
                        {{io.lx[s], io.ly[s], io.lz[s]}, io.d[s], io.cos_light[s], io.scale[s]});
                }
            }
            for (int s = 0; s < n * n; ++s) {
                const OneStratum want =
                    one_stratum(rect, normal, p, s % n, s / n, xi[static_cast<std::size_t>(s)]);
                const OneStratum& got = lanes[static_cast<std::size_t>(s)];
                ASSERT_EQ(got.d, want.d) << "n " << n << ", stratum " << s;
                ASSERT_EQ(got.L.x, want.L.x);
                ASSERT_EQ(got.L.y, want.L.y);
                ASSERT_EQ(got.L.z, want.L.z);
                ASSERT_EQ(got.cos_light, want.cos_light);
                ASSERT_EQ(got.scale, want.scale);
                ++compared;
            }
        }
    }
    EXPECT_EQ(compared, 200 * (1 + 4 + 9 + 16 + 25 + 36 + 49));
}

}  // namespace
}  // namespace cc
