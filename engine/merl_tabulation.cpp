#include "engine/merl_tabulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <tbb/parallel_for.h>

namespace cc {

double isotropic_brdf(const Glossy& g, const Vec3& V, const Vec3& L) {
    if (g.alpha_x != g.alpha_y) {
        throw std::invalid_argument("a MERL table holds isotropic lobes only");
    }
    if (!(V.z > 0 && L.z > 0)) return 0;
    return glossy_eval(g, {0, 0, 1}, V, L) / L.z;
}

MerlTable tabulate(const Glossy& g) {
    MerlTable table;
    for (int i = 0; i < kMerlThetaHalf; ++i) {
        for (int j = 0; j < kMerlThetaDiff; ++j) {
            for (int k = 0; k < kMerlPhiDiff; ++k) {
                const MerlDirections d =
                    merl_directions(merl_angles({double(i), double(j), double(k)}));
                const double f = isotropic_brdf(g, d.V, d.L);
                for (int c = 0; c < 3; ++c)
                    table.stored[3 * merl_cell(i, j, k) + c] = f / kMerlScale[c];
            }
        }
    }
    return table;
}

namespace {

// A cell the horizon crosses (a sub-grid point has V or L below it): its entries below the
// horizon are 0 while the lobe beside them is not, so the difference is not sampled; the bound
// is sup |f_r| + sup |lookup| over the cell's points above the horizon on a sub-grid of
// kHorizonSubdivisions³ intervals (|f_r − lookup| ≤ |f_r| + |lookup|).
constexpr int kHorizonSubdivisions = 4;

// The sines and cosines of θ_h, θ_d and φ_d at index coordinates i + a/S, j + b/S, k + c/S for
// a, b, c = 0…n: a lattice's trigonometry, separable by axis.
struct LatticeTrig {
    std::vector<SinCos> h, d, p;
    LatticeTrig(int i, int j, int k, int S, int nh, int nd, int np) {
        for (int a = 0; a < nh; ++a) {
            h.push_back(sin_cos(merl_angles({i + double(a) / S, 0, 0}).theta_half));
        }
        for (int b = 0; b < nd; ++b) {
            d.push_back(sin_cos(merl_angles({0, j + double(b) / S, 0}).theta_diff));
        }
        for (int c = 0; c < np; ++c) {
            p.push_back(sin_cos(merl_angles({0, 0, k + double(c) / S}).phi_diff));
        }
    }
    MerlDirections directions(int a, int b, int c) const {
        return merl_directions(h[a], d[b], p[c]);
    }
};

void horizon_cell_bound(const Glossy& g, const MerlTable& table, MeasuredLookup lookup, int i,
                        int j, int k, double worst[3]) {
    const int D = kHorizonSubdivisions;
    const LatticeTrig trig(i, j, k, D, D + 1, D + 1, D + 1);
    double lobe = 0, read[3] = {0, 0, 0};
    for (int a = 0; a <= D; ++a) {
        for (int b = 0; b <= D; ++b) {
            for (int c = 0; c <= D; ++c) {
                const double tu = double(a) / D, tv = double(b) / D, tw = double(c) / D;
                const MerlDirections d = trig.directions(a, b, c);
                if (!(d.V.z > 0 && d.L.z > 0)) continue;
                lobe = std::max(lobe, std::abs(isotropic_brdf(g, d.V, d.L)));
                const Rgb t = merl_cell_value(table, lookup, i, j, k, tu, tv, tw);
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

}  // namespace

MerlTable tabulation_bound(const Glossy& g, const MerlTable& table, MeasuredLookup lookup,
                           int subdivisions) {
    if (subdivisions < 1) throw std::invalid_argument("subdivisions must be at least 1");
    const int S = subdivisions;
    const int nv = kMerlThetaDiff * S + 1, nw = kMerlPhiDiff * S;  // w wraps: nw·(1/S) = 180 ≡ 0
    MerlTable bound;
    // One slab of cells (fixed i) per task: the lobe at its (S + 1) sub-grid rows of u, NaN below
    // the horizon; slabs write disjoint cells.
    tbb::parallel_for(0, kMerlThetaHalf, [&](int i) {
        std::vector<double> f(std::size_t(S + 1) * nv * nw);
        const auto at = [&](int a, int b, int c) -> double& {
            return f[(std::size_t(a) * nv + b) * nw + c];
        };
        const LatticeTrig trig(i, 0, 0, S, S + 1, nv, nw);
        for (int a = 0; a <= S; ++a) {
            for (int b = 0; b < nv; ++b) {
                for (int c = 0; c < nw; ++c) {
                    const MerlDirections d = trig.directions(a, b, c);
                    at(a, b, c) = d.V.z > 0 && d.L.z > 0 ? isotropic_brdf(g, d.V, d.L) : NAN;
                }
            }
        }
        for (int j = 0; j < kMerlThetaDiff; ++j) {
            for (int k = 0; k < kMerlPhiDiff; ++k) {
                double worst[3] = {0, 0, 0};
                bool straddles = false;
                for (int a = 0; a <= S && !straddles; ++a) {
                    for (int b = 0; b <= S; ++b) {
                        for (int c = 0; c <= S; ++c) {
                            const double exact = at(a, j * S + b, (k * S + c) % nw);
                            if (std::isnan(exact)) {
                                straddles = true;
                                continue;
                            }
                            const Rgb t = merl_cell_value(table, lookup, i, j, k, double(a) / S,
                                                          double(b) / S, double(c) / S);
                            for (int ch = 0; ch < 3; ++ch) {
                                worst[ch] = std::max(worst[ch], std::abs(exact - t[ch]));
                            }
                        }
                    }
                }
                if (straddles) {
                    horizon_cell_bound(g, table, lookup, i, j, k, worst);
                } else {
                    const double r = between_samples(
                        S, [&](int a, int b, int c) { return at(a, j * S + b, (k * S + c) % nw); });
                    for (double& w : worst) w += r;
                }
                for (int ch = 0; ch < 3; ++ch) {
                    bound.stored[3 * merl_cell(i, j, k) + ch] = worst[ch] / kMerlScale[ch];
                }
            }
        }
    });
    return bound;
}

}  // namespace cc
