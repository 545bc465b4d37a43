#include "engine/lights/light_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cc {

const Rgb& light_field_radiance(const LightFieldLight& field, int cell, const Vec3& omega) {
    const LightFieldTable& t = field.table;
    int itheta = 0, iphi = 0;
    if (t.theta_cells > 1) {
        const Vec3 n = normalize(cross(field.axis1, field.axis2));
        const double theta = std::acos(std::clamp(dot(omega, n), -1.0, 1.0));
        itheta = std::min(static_cast<int>(theta * t.theta_cells / (std::numbers::pi / 2)),
                          t.theta_cells - 1);
    }
    if (t.phi_cells > 1) {
        double phi =
            std::atan2(dot(omega, normalize(field.axis2)), dot(omega, normalize(field.axis1)));
        if (phi < 0) phi += 2 * std::numbers::pi;
        iphi = static_cast<int>(phi * t.phi_cells / (2 * std::numbers::pi));
        if (iphi >= t.phi_cells) iphi = 0;
    }
    return t.at(cell % t.u_cells, cell / t.u_cells, itheta, iphi);
}

LightFieldEmission::LightFieldEmission(const Light& light, const LightFieldLight& f, int c)
    : field(f), cell(c), cell_intensity(light_field_cell_intensity(light.intensity, f)) {}

bool LightFieldEmission::operator()(const Vec3& L, Rgb& intensity) const {
    const Rgb& T = light_field_radiance(field, cell, -L);
    if (T.r == 0 && T.g == 0 && T.b == 0) return false;
    intensity = cell_intensity * T;
    return true;
}

std::vector<LightArrival> light_field_arrivals(const Light& light, const LightFieldLight& field,
                                               int cell, const Vec3& p) {
    const RectAreaLight rect = light_field_cell(field, cell);
    std::vector<LightArrival> out;
    out.reserve(static_cast<std::size_t>(rect.samples) * static_cast<std::size_t>(rect.samples));
    for_each_stratum_arrival(rect, p, point_key(rect.seed, p),
                             LightFieldEmission(light, field, cell),
                             [&](const LightArrival& a) { out.push_back(a); });
    return out;
}

}  // namespace cc
