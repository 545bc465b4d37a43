#include "engine/measured.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cc {
namespace {

// An entry's f_r: stored·scale_c, or 0 where it was not measured.
double entry(const MerlTable& table, int i, int j, int k, int channel) {
    const double v = table.value(merl_cell(i, j, k), channel);
    return v >= 0 ? v * kMerlScale[channel] : 0;
}

}  // namespace

MerlCoordinates merl_coordinates(const Vec3& N, const Vec3& V, const Vec3& L) {
    const Vec3 H = normalize(V + L);
    MerlCoordinates c;
    c.theta_half = std::acos(std::clamp(dot(N, H), -1.0, 1.0));
    c.theta_diff = std::acos(std::clamp(dot(L, H), -1.0, 1.0));
    Vec3 t2 = cross(N, H), t1;
    const double s = length(t2);
    if (s > 0) {
        t2 = t2 / s;
        t1 = cross(t2, H);
    } else {
        const TangentFrame f = isotropic_frame(N);
        t1 = f.X;
        t2 = f.Y;
    }
    double phi = std::atan2(dot(L, t2), dot(L, t1));
    if (phi < 0) phi += std::numbers::pi;
    if (phi >= std::numbers::pi) phi -= std::numbers::pi;
    c.phi_diff = phi;
    return c;
}

MerlDirections merl_directions(const MerlCoordinates& c) {
    return merl_directions(sin_cos(c.theta_half), sin_cos(c.theta_diff), sin_cos(c.phi_diff));
}

MerlIndex merl_index(const MerlCoordinates& c) {
    return {kMerlThetaHalf * std::sqrt(c.theta_half / (std::numbers::pi / 2)),
            kMerlThetaDiff * c.theta_diff / (std::numbers::pi / 2),
            kMerlPhiDiff * c.phi_diff / std::numbers::pi};
}

MerlCoordinates merl_angles(const MerlIndex& x) {
    const double h = x.u / kMerlThetaHalf;
    return {h * h * (std::numbers::pi / 2), x.v / kMerlThetaDiff * (std::numbers::pi / 2),
            x.w / kMerlPhiDiff * std::numbers::pi};
}

MerlCellEntries merl_cell_entries(const MerlTable& table, MeasuredLookup lookup, int i, int j,
                                  int k) {
    MerlCellEntries cell;
    cell.lookup = lookup;
    const auto read = [&](int ci, int cj, int ck) -> Rgb {
        return {entry(table, ci, cj, ck, 0), entry(table, ci, cj, ck, 1),
                entry(table, ci, cj, ck, 2)};
    };
    if (lookup == MeasuredLookup::kNearest) {
        cell.corner[0] = read(i, j, k);
        return cell;
    }
    const int i1 = std::min(i + 1, kMerlThetaHalf - 1), j1 = std::min(j + 1, kMerlThetaDiff - 1);
    const int k1 = (k + 1) % kMerlPhiDiff;
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
            for (int c = 0; c < 2; ++c)
                cell.corner[4 * a + 2 * b + c] = read(a ? i1 : i, b ? j1 : j, c ? k1 : k);
        }
    }
    return cell;
}

Rgb merl_cell_value(const MerlCellEntries& cell, double tu, double tv, double tw) {
    if (cell.lookup == MeasuredLookup::kNearest) return cell.corner[0];
    double f[3] = {0, 0, 0};
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
            for (int c = 0; c < 2; ++c) {
                const double w = (a ? tu : 1 - tu) * (b ? tv : 1 - tv) * (c ? tw : 1 - tw);
                const Rgb& e = cell.corner[4 * a + 2 * b + c];
                f[0] += w * e.r;
                f[1] += w * e.g;
                f[2] += w * e.b;
            }
        }
    }
    return {f[0], f[1], f[2]};
}

Rgb merl_lookup(const MerlTable& table, MeasuredLookup lookup, const MerlIndex& x) {
    const int i = std::min(static_cast<int>(x.u), kMerlThetaHalf - 1);
    const int j = std::min(static_cast<int>(x.v), kMerlThetaDiff - 1);
    const int k = std::min(static_cast<int>(x.w), kMerlPhiDiff - 1);
    return merl_cell_value(merl_cell_entries(table, lookup, i, j, k), std::min(x.u - i, 1.0),
                           std::min(x.v - j, 1.0), std::min(x.w - k, 1.0));
}

Rgb measured_eval(const Measured& m, const Vec3& N, const Vec3& V, const Vec3& L) {
    const double cos_i = dot(N, L), cos_o = dot(N, V);
    if (!(cos_i > 0 && cos_o > 0)) return {};
    return merl_lookup(*m.table, m.lookup, merl_index(merl_coordinates(N, V, L))) * cos_i;
}

}  // namespace cc
