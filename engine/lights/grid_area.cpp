#include "engine/lights/grid_area.h"

namespace cc {
namespace {

void accumulate(int u1, int v1, int u2, int v2, double weight, std::vector<double>& w, int n1) {
    if (u2 - u1 > 1 || v2 - v1 > 1) {
        const int um0 = (u1 + u2) / 2, um1 = (u1 + u2 + 1) / 2;  // ⌊m⌋ and ⌈m⌉
        const int vm0 = (v1 + v2) / 2, vm1 = (v1 + v2 + 1) / 2;
        const double q = weight / 4;
        accumulate(u1, v1, um0, vm0, q, w, n1);
        accumulate(um1, v1, u2, vm0, q, w, n1);
        accumulate(u1, vm1, um0, v2, q, w, n1);
        accumulate(um1, vm1, u2, v2, q, w, n1);
        return;
    }
    const double q = weight / 4;
    w[v1 * n1 + u1] += q;
    w[v1 * n1 + u2] += q;
    w[v2 * n1 + u1] += q;
    w[v2 * n1 + u2] += q;
}

}  // namespace

std::vector<ShadowSample> grid_area_samples(const GridAreaLight& light) {
    std::vector<double> weights(static_cast<std::size_t>(light.n1) * light.n2, 0.0);
    accumulate(0, 0, light.n1 - 1, light.n2 - 1, 1.0, weights, light.n1);
    std::vector<ShadowSample> samples;
    samples.reserve(weights.size());
    for (int v = 0; v < light.n2; ++v) {
        for (int u = 0; u < light.n1; ++u) {
            const double fu = light.n1 > 1 ? static_cast<double>(u) / (light.n1 - 1) - 0.5 : 0.0;
            const double fv = light.n2 > 1 ? static_cast<double>(v) / (light.n2 - 1) - 0.5 : 0.0;
            const double w = weights[static_cast<std::size_t>(v) * light.n1 + u];
            if (w > 0) samples.push_back({light.center + light.axis1 * fu + light.axis2 * fv, w});
        }
    }
    return samples;
}

}  // namespace cc
