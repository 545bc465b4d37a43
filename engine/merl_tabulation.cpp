#include "engine/merl_tabulation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cc {

namespace {

// The frame every entry is evaluated in: N = +z, the lobe's tangent or the isotropic one. Made
// once per table rather than once per entry (glossy_eval(g, N, …) makes it each call): the same
// frame, so the same bits.
TangentFrame table_frame(const Glossy& g) {
    if (g.alpha_x != g.alpha_y) {
        throw std::invalid_argument("a MERL table holds isotropic lobes only");
    }
    return glossy_frame(g, {0, 0, 1});
}

double brdf_in(const Glossy& g, const TangentFrame& f, const Vec3& V, const Vec3& L) {
    if (!(V.z > 0 && L.z > 0)) return 0;
    return glossy_eval(g, f, V, L) / L.z;
}

// The sines and cosines of the entries' angles along each axis (theta_half_at(i), …): the
// lattice's trigonometry is separable by axis.
template <typename Angle>
std::vector<SinCos> axis_sin_cos(int n, const Angle& angle) {
    std::vector<SinCos> t(n);
    for (int i = 0; i < n; ++i) t[i] = sin_cos(angle(double(i)));
    return t;
}

double theta_half_at(double u) {
    return merl_angles({u, 0, 0}).theta_half;
}
double theta_diff_at(double v) {
    return merl_angles({0, v, 0}).theta_diff;
}
double phi_diff_at(double w) {
    return merl_angles({0, 0, w}).phi_diff;
}

}  // namespace

double isotropic_brdf(const Glossy& g, const Vec3& V, const Vec3& L) {
    return brdf_in(g, table_frame(g), V, L);
}

MerlTable tabulate(const Glossy& g) {
    const TangentFrame frame = table_frame(g);
    const std::vector<SinCos> h = axis_sin_cos(kMerlThetaHalf, theta_half_at);
    const std::vector<SinCos> d = axis_sin_cos(kMerlThetaDiff, theta_diff_at);
    const std::vector<SinCos> p = axis_sin_cos(kMerlPhiDiff, phi_diff_at);
    MerlTable table;
    // Slabs of fixed i in parallel: each entry is computed alone, so the table is the same
    // whatever the threads.
    tbb::parallel_for(0, kMerlThetaHalf, [&](int i) {
        for (int j = 0; j < kMerlThetaDiff; ++j) {
            double* out = &table.stored[3 * merl_cell(i, j, 0)];
            for (int k = 0; k < kMerlPhiDiff; ++k) {
                const MerlDirections dir = merl_directions(h[i], d[j], p[k]);
                const double f = brdf_in(g, frame, dir.V, dir.L);
                for (int c = 0; c < 3; ++c) out[3 * k + c] = f / kMerlScale[c];
            }
        }
    });
    return table;
}

namespace {

// A cell the horizon crosses (a sub-grid point has V or L below it): its entries below the
// horizon are 0 while the lobe beside them is not, so the difference is not sampled; the bound
// is sup |f_r| + sup |lookup| over the cell's points above the horizon on a sub-grid of
// kHorizonSubdivisions³ intervals (|f_r − lookup| ≤ |f_r| + |lookup|).
constexpr int kHorizonSubdivisions = 4;

// The sines and cosines of one angle at index coordinates i + a/n, a = 0…n, for each cell i of
// an axis (n + 1 per cell): a lattice's trigonometry is separable by axis.
template <typename Angle>
std::vector<SinCos> cell_lattice(int cells, int n, const Angle& angle) {
    std::vector<SinCos> t;
    t.reserve(std::size_t(cells) * (n + 1));
    for (int i = 0; i < cells; ++i) {
        for (int a = 0; a <= n; ++a) t.push_back(sin_cos(angle(i + double(a) / n)));
    }
    return t;
}

// The horizon sub-grid of every cell, by axis.
struct HorizonLattice {
    static constexpr int n = kHorizonSubdivisions;
    std::vector<SinCos> h = cell_lattice(kMerlThetaHalf, n, theta_half_at);
    std::vector<SinCos> d = cell_lattice(kMerlThetaDiff, n, theta_diff_at);
    std::vector<SinCos> p = cell_lattice(kMerlPhiDiff, n, phi_diff_at);
};

void horizon_cell_bound(const Glossy& g, const TangentFrame& frame, const MerlTable& table,
                        MeasuredLookup lookup, const HorizonLattice& lattice, int i, int j, int k,
                        double worst[3]) {
    const int D = HorizonLattice::n;
    const SinCos* h = &lattice.h[std::size_t(i) * (D + 1)];
    const SinCos* d = &lattice.d[std::size_t(j) * (D + 1)];
    const SinCos* p = &lattice.p[std::size_t(k) * (D + 1)];
    const MerlCellEntries cell = merl_cell_entries(table, lookup, i, j, k);
    double lobe = 0, read[3] = {0, 0, 0};
    for (int a = 0; a <= D; ++a) {
        for (int b = 0; b <= D; ++b) {
            for (int c = 0; c <= D; ++c) {
                const MerlDirections dir = merl_directions(h[a], d[b], p[c]);
                if (!(dir.V.z > 0 && dir.L.z > 0)) continue;
                lobe = std::max(lobe, std::abs(brdf_in(g, frame, dir.V, dir.L)));
                const Rgb t = merl_cell_value(cell, double(a) / D, double(b) / D, double(c) / D);
                for (int ch = 0; ch < 3; ++ch) read[ch] = std::max(read[ch], std::abs(t[ch]));
            }
        }
    }
    for (int ch = 0; ch < 3; ++ch) worst[ch] = lobe + read[ch];
}

// What the error e = f_r − lookup may add between the sub-grid's points, spacing δ = 1/S:
// inside each sub-cube, |e| ≤ max |e| at its 8 corners + (δ²/8)·(M_u + M_v + M_w), M_x a bound
// of |∂²e/∂x²| (the error of trilinear interpolation of e; Ciarlet & Raviart 1972), and
// ∂²e/∂x² = ∂²f_r/∂x² for both lookups (linear or constant along each axis in a cell).
// δ²·M_x is estimated by the largest second difference |f(x − δ) − 2f(x) + f(x + δ)| along x on
// the cell's sub-grid.
template <typename F>
double between_samples(int S, const F& f) {
    double m[3] = {0, 0, 0};
    for (int a = 0; a <= S; ++a) {
        for (int b = 0; b <= S; ++b) {
            for (int c = 0; c <= S; ++c) {
                if (a > 0 && a < S) {
                    m[0] =
                        std::max(m[0], std::abs(f(a - 1, b, c) - 2 * f(a, b, c) + f(a + 1, b, c)));
                }
                if (b > 0 && b < S) {
                    m[1] =
                        std::max(m[1], std::abs(f(a, b - 1, c) - 2 * f(a, b, c) + f(a, b + 1, c)));
                }
                if (c > 0 && c < S) {
                    m[2] =
                        std::max(m[2], std::abs(f(a, b, c - 1) - 2 * f(a, b, c) + f(a, b, c + 1)));
                }
            }
        }
    }
    return (m[0] + m[1] + m[2]) / 8;
}

// Whether a point of the cell's sub-grid (lobe(a, b, c), a, b, c ∈ {0..S}) is below the horizon
// (NaN).
template <typename F>
bool any_below_horizon(int S, const F& lobe) {
    for (int a = 0; a <= S; ++a) {
        for (int b = 0; b <= S; ++b) {
            for (int c = 0; c <= S; ++c) {
                if (std::isnan(lobe(a, b, c))) return true;
            }
        }
    }
    return false;
}

// A cell above the horizon at every sub-grid point: the largest |f_r − lookup| there, plus what
// the error may add between them (between_samples).
template <typename F>
void inside_cell_bound(const MerlCellEntries& cell, int S, const F& lobe, double worst[3]) {
    for (int a = 0; a <= S; ++a) {
        for (int b = 0; b <= S; ++b) {
            for (int c = 0; c <= S; ++c) {
                const Rgb t = merl_cell_value(cell, double(a) / S, double(b) / S, double(c) / S);
                for (int ch = 0; ch < 3; ++ch) {
                    worst[ch] = std::max(worst[ch], std::abs(lobe(a, b, c) - t[ch]));
                }
            }
        }
    }
    const double r = between_samples(S, lobe);
    for (int ch = 0; ch < 3; ++ch) worst[ch] += r;
}

}  // namespace

MerlTable tabulation_bound(const Glossy& g, const MerlTable& table, MeasuredLookup lookup,
                           int subdivisions) {
    if (subdivisions < 1) throw std::invalid_argument("subdivisions must be at least 1");
    const int S = subdivisions;
    const TangentFrame frame = table_frame(g);
    const int nv = kMerlThetaDiff * S + 1, nw = kMerlPhiDiff * S;  // w wraps: nw·(1/S) = 180 ≡ 0
    // The sub-grid's rows along v and w: v = b/S, w = c/S.
    std::vector<SinCos> dv(nv), pw(nw);
    for (int b = 0; b < nv; ++b) dv[b] = sin_cos(theta_diff_at(double(b) / S));
    for (int c = 0; c < nw; ++c) pw[c] = sin_cos(phi_diff_at(double(c) / S));
    const HorizonLattice horizon;
    MerlTable bound;
    // A few slabs of cells (fixed i) per task: the lobe at their sub-grid rows u = i + a/S, NaN
    // below the horizon. The row between two slabs is computed once (i + S/S and (i + 1) + 0/S
    // are the same number); tasks write disjoint cells.
    constexpr int kSlabsPerTask = 5;
    tbb::parallel_for(
        tbb::blocked_range<int>(0, kMerlThetaHalf, kSlabsPerTask),
        [&](const tbb::blocked_range<int>& slabs) {
            const int first = slabs.begin(), rows = (slabs.end() - first) * S + 1;
            // Every entry is written before it is read: not cleared.
            const auto f = std::make_unique_for_overwrite<double[]>(std::size_t(rows) * nv * nw);
            for (int r = 0; r < rows; ++r) {
                const int i = first + r / S, a = r % S;
                const SinCos h = sin_cos(theta_half_at(i + double(a) / S));
                for (int b = 0; b < nv; ++b) {
                    for (int c = 0; c < nw; ++c) {
                        const MerlDirections d = merl_directions(h, dv[b], pw[c]);
                        f[(std::size_t(r) * nv + b) * nw + c] =
                            d.V.z > 0 && d.L.z > 0 ? brdf_in(g, frame, d.V, d.L) : NAN;
                    }
                }
            }
            for (int i = slabs.begin(); i < slabs.end(); ++i) {
                const auto at = [&](int a, int b, int c) {
                    return f[(std::size_t((i - first) * S + a) * nv + b) * nw + c];
                };
                for (int j = 0; j < kMerlThetaDiff; ++j) {
                    for (int k = 0; k < kMerlPhiDiff; ++k) {
                        const auto lobe = [&](int a, int b, int c) {
                            return at(a, j * S + b, (k * S + c) % nw);
                        };
                        double worst[3] = {0, 0, 0};
                        if (any_below_horizon(S, lobe)) {
                            horizon_cell_bound(g, frame, table, lookup, horizon, i, j, k, worst);
                        } else {
                            inside_cell_bound(merl_cell_entries(table, lookup, i, j, k), S, lobe,
                                              worst);
                        }
                        for (int ch = 0; ch < 3; ++ch) {
                            bound.stored[3 * merl_cell(i, j, k) + ch] = worst[ch] / kMerlScale[ch];
                        }
                    }
                }
            }
        },
        tbb::simple_partitioner());
    return bound;
}

}  // namespace cc
