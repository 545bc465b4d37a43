// MERL tables written from the engine's own isotropic lobes (GGX, Beckmann, Ward), and the
// tabulation's error bound: what makes a measured material cross-validatable where no measured
// table can be downloaded. Coordinates and lookups: engine/measured.h.
#pragma once

#include "engine/measured.h"

namespace cc {

// The lobe's f_r(V, L) in the frame N = +z (glossy_eval / cos θi), zero unless V.z > 0 and
// L.z > 0. Throws std::invalid_argument for an anisotropic lobe (αx ≠ αy; with αx = αy the
// tangent does not matter): MERL's
// coordinates hold isotropic BRDFs only.
double isotropic_brdf(const Glossy& g, const Vec3& V, const Vec3& L);

// Entry (i, j, k) = f_r at its coordinates (θ_h = (i/90)²·π/2, θ_d = j·π/180, φ_d = k·π/180,
// merl_directions), stored as f_r/scale_c in every channel; 0 where V or L is below the horizon.
MerlTable tabulate(const Glossy& g);

// Per cell (i, j, k) and channel, a bound of |f_r(x) − lookup(table, x)| over the cell (index
// coordinates x, the lookup read inside that cell: merl_cell_value), from the lobe on the cell's
// sub-grid x = (i + a/S, j + b/S, k + c/S), a, b, c ∈ {0..S}:
//   the largest |f_r − lookup| at the sub-grid's points, plus what the error may add between
//   them, (1/8)·Σ_axes max |second difference of f_r along the axis| (the remainder of
//   trilinear interpolation of the error, whose second derivative along an axis is f_r's);
//   in a cell the horizon crosses (a sub-grid point with V or L below it, where the table holds
//   0 beside a lobe that is not), sup |f_r| + sup |lookup| over the cell's points above the
//   horizon on a finer sub-grid of 4³ intervals.
// Points below the horizon are skipped: no query reaches them. Stored as bound/scale_c, a MERL
// table itself: a scene whose measured lobe reads it with the nearest lookup renders, through the
// same rays, lights and shadows,
//   B = Σ_l weight·π·Δ(cell of the query)·⟨N·L⟩·I_l·V_l ≥ |E_table − E_analytic|
// per pixel and channel (for weights and intensities ≥ 0), up to float rounding. The bound is
// sampled, not proven: its suprema and second derivatives are read on the sub-grid's points.
MerlTable tabulation_bound(const Glossy& g, const MerlTable& table, MeasuredLookup lookup,
                           int subdivisions);

}  // namespace cc
