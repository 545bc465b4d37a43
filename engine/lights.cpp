#include "engine/lights.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <type_traits>

namespace cc {

namespace {

// One falloff rule per type, so a batch dispatches on the falloff once, not per point.
double factor(const NoFalloff&, double) {
    return 1.0;
}
double factor(const InverseSquareFalloff&, double d) {
    return 1.0 / (d * d);
}
double factor(const PovrayFade& fade, double d) {
    return 2.0 / (1.0 + std::pow(d / fade.distance, fade.power));
}

}  // namespace

double falloff_factor(const Falloff& falloff, double d) {
    return std::visit([d](const auto& f) { return factor(f, d); }, falloff);
}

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

namespace {

// The arrival from a light at `position` with falloff F: L = (y − p)/|y − p|.
template <typename F>
std::optional<LightArrival> positional(const Light& light, const Vec3& position, const F& falloff,
                                       const Vec3& p) {
    const Vec3 to = position - p;
    const double d = length(to);
    if (!(d > 0)) return std::nullopt;
    return LightArrival{to / d, d, light.intensity * factor(falloff, d)};
}

// Where a positional light shades from: a grid area light from its centre.
template <typename T>
const Vec3& shading_position(const T& k) {
    if constexpr (std::is_same_v<T, GridAreaLight>) {
        return k.center;
    } else {
        return k.position;
    }
}

}  // namespace

std::optional<LightArrival> light_arrival(const Light& light, const Vec3& p) {
    return std::visit(
        [&](const auto& k) -> std::optional<LightArrival> {
            using T = std::decay_t<decltype(k)>;
            if constexpr (std::is_same_v<T, RectAreaLight> || std::is_same_v<T, LightFieldLight>) {
                return std::nullopt;  // sampled by rect_area_arrivals, light_field_arrivals
            } else if constexpr (std::is_same_v<T, DirectionalLight>) {
                return LightArrival{-k.direction, std::numeric_limits<double>::infinity(),
                                    light.intensity};
            } else {
                auto a = std::visit(
                    [&](const auto& falloff) {
                        return positional(light, shading_position(k), falloff, p);
                    },
                    k.falloff);
                if constexpr (std::is_same_v<T, SpotLight>) {
                    if (!a) return a;
                    const double f =
                        spot_factor(k.profile, normalize(k.point_at - k.position), a->to_light);
                    if (f == 0) return std::nullopt;
                    a->intensity = a->intensity * f;
                }
                return a;
            }
        },
        light.kind);
}

namespace {

// positional() on every lane: the same operations in the same order, so the same bits. The
// light's numbers are copied into locals, so the compiler need not reload them after each store
// to `out` (which they might alias), and the flags have a loop of their own: a loop that mixes
// bytes and doubles is not vectorized.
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
        const double f = factor(fall, d);
        out.r[k] = ir * f;
        out.g[k] = ig * f;
        out.b[k] = ib * f;
    }
    for (int k = 0; k < kLanes; ++k) out.reaches[k] = points.present[k] && out.distance[k] > 0;
}

}  // namespace

void light_arrivals(const Light& light, const PointLanes& points, ArrivalLanes& out) {
    std::visit(
        [&](const auto& k) {
            using T = std::decay_t<decltype(k)>;
            if constexpr (std::is_same_v<T, RectAreaLight> || std::is_same_v<T, LightFieldLight>) {
                out.reaches.fill(false);  // sampled by rect_area_arrivals, light_field_arrivals
            } else if constexpr (std::is_same_v<T, DirectionalLight>) {
                for (int i = 0; i < kLanes; ++i) {
                    out.to_light.set(i, -k.direction);
                    out.distance[i] = std::numeric_limits<double>::infinity();
                    out.r[i] = light.intensity.r;
                    out.g[i] = light.intensity.g;
                    out.b[i] = light.intensity.b;
                }
                out.reaches = points.present;
            } else {
                std::visit(
                    [&](const auto& falloff) {
                        positional_lanes(shading_position(k), light.intensity, falloff, points,
                                         out);
                    },
                    k.falloff);
                if constexpr (std::is_same_v<T, SpotLight>) {
                    const Vec3 axis = normalize(k.point_at - k.position);
                    for (int i = 0; i < kLanes; ++i) {
                        if (!out.reaches[i]) continue;
                        const double f = spot_factor(k.profile, axis, out.to_light.at(i));
                        if (f == 0) {
                            out.reaches[i] = false;
                            continue;
                        }
                        out.r[i] *= f;
                        out.g[i] *= f;
                        out.b[i] *= f;
                    }
                }
            }
        },
        light.kind);
}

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

double hash_uniform(std::uint64_t key) {
    std::uint64_t z = key + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
}

namespace {

std::uint64_t bits(double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    return u;
}

}  // namespace

std::uint64_t mix_key(std::uint64_t h, std::uint64_t v) {
    return (h ^ v) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL;
}

std::uint64_t point_key(std::uint64_t seed, const Vec3& p) {
    return mix_key(mix_key(mix_key(seed, bits(p.x)), bits(p.y)), bits(p.z));
}

namespace {

// The strata of rect_area_arrivals. emitted(L, I) sets the intensity I of the stratum seen along
// L, or returns false when it sends nothing.
template <typename Emitted>
std::vector<LightArrival> rectangle_strata(const RectAreaLight& rect, const Vec3& p,
                                           const Emitted& emitted) {
    std::vector<LightArrival> out;
    out.reserve(static_cast<std::size_t>(rect.samples) * static_cast<std::size_t>(rect.samples));
    for_each_rectangle_stratum(rect, p, point_key(rect.seed, p), emitted,
                               [&](const LightArrival& a) { out.push_back(a); });
    return out;
}

}  // namespace

std::vector<LightArrival> rect_area_arrivals(const Light& light, const RectAreaLight& rect,
                                             const Vec3& p) {
    return rectangle_strata(rect, p, RectAreaEmission{light});
}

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
    return rectangle_strata(light_field_cell(field, cell), p,
                            LightFieldEmission(light, field, cell));
}

}  // namespace cc
