// Measured isotropic BRDFs in MERL's layout (scene/merl_table.h), indexed by Rusinkiewicz's
// half/difference coordinates (S. Rusinkiewicz, "A New Change of Variables for Efficient BRDF
// Representation", Eurographics Rendering Workshop 1998, §3):
//   H = normalize(V + L),  θ_h = acos(N·H);
//   the difference frame t2 = normalize(N × H), t1 = t2 × H (L rotated by −φ_h about N, then by
//   −θ_h about the binormal, has coordinates (L·t1, L·t2, L·H)); where H = N, t1 and t2 are X and
//   Y of isotropic_frame(N) (engine/microfacet.h);
//   θ_d = acos(L·H),  φ_d = atan2(L·t2, L·t1), folded into [0, π) by φ_d → φ_d + π, the
//   symmetry of an isotropic reciprocal BRDF (V and L swapped: φ_d + π).
// Index coordinates, MERL's BRDFRead.cpp index formulas before their truncation:
//   u = 90·√(θ_h/(π/2)),  v = 90·θ_d/(π/2),  w = 180·φ_d/π
// so entry (i, j, k) sits at θ_h = (i/90)²·π/2, θ_d = j·π/180, φ_d = k·π/180. The cell of a query
// is i = min(⌊u⌋, 89), j = min(⌊v⌋, 89), k = min(⌊w⌋, 179), with fractions
// t = (u − i, v − j, w − k), each clamped to [0, 1]; an entry e reads as stored·scale_c when
// stored ≥ 0 and as 0 when unmeasured (stored < 0).
//   nearest    f_r = e(i, j, k)                                   (MERL's reference lookup)
//   trilinear  f_r = Σ_{a,b,c ∈ {0,1}} W_a(t_u) W_b(t_v) W_c(t_w) e(i+a, j+b, k+c),
//              W_0(t) = 1 − t, W_1(t) = t; i+1 and j+1 stay at 89 past the last entry (constant
//              beyond the θ edges), k+1 wraps to 0 (φ_d = π is φ_d = 0 by the symmetry above).
#pragma once

#include <cmath>

#include "engine/microfacet.h"
#include "scene/scene.h"

namespace cc {

struct MerlCoordinates {
    double theta_half = 0, theta_diff = 0, phi_diff = 0;
};

struct MerlIndex {
    double u = 0, v = 0, w = 0;
};

// Unit V and L with N·V > 0 and N·L > 0.
MerlCoordinates merl_coordinates(const Vec3& N, const Vec3& V, const Vec3& L);

// The inverse in the frame N = +z with φ_h = 0: H = (sin θ_h, 0, cos θ_h), t1 = (cos θ_h, 0,
// −sin θ_h), t2 = +y, L = sin θ_d cos φ_d·t1 + sin θ_d sin φ_d·t2 + cos θ_d·H, V = 2(L·H)H − L.
struct MerlDirections {
    Vec3 V, L;
};
MerlDirections merl_directions(const MerlCoordinates& c);

// The same from the angles' sines and cosines, for lattices of coordinates, whose trigonometry
// is separable by axis (engine/merl_tabulation.cpp).
struct SinCos {
    double s = 0, c = 1;
};
inline MerlDirections merl_directions(SinCos h, SinCos d, SinCos p) {
    const Vec3 H{h.s, 0, h.c}, t1{h.c, 0, -h.s}, t2{0, 1, 0};
    const Vec3 L = t1 * (d.s * p.c) + t2 * (d.s * p.s) + H * d.c;
    return {H * (2 * dot(L, H)) - L, L};
}
inline SinCos sin_cos(double angle) {
    return {std::sin(angle), std::cos(angle)};
}

MerlIndex merl_index(const MerlCoordinates& c);
MerlCoordinates merl_angles(const MerlIndex& x);  // the inverse of merl_index

// The entries a lookup reads in cell (i, j, k), f_r per channel: the cell's own for the nearest
// lookup; for trilinear its 8 corners, corner[4a + 2b + c] at (i + a, j + b, k + c), θ clamped at
// the table's last entry and φ_d wrapping.
struct MerlCellEntries {
    MeasuredLookup lookup = MeasuredLookup::kNearest;
    Rgb corner[8];
};
MerlCellEntries merl_cell_entries(const MerlTable& table, MeasuredLookup lookup, int i, int j,
                                  int k);

// f_r per channel inside a cell at fractions t ∈ [0, 1]³ (the closure of the cell: the
// tabulation bound reads each cell up to its far faces).
Rgb merl_cell_value(const MerlCellEntries& cell, double tu, double tv, double tw);

// f_r per channel at a query's index coordinates.
Rgb merl_lookup(const MerlTable& table, MeasuredLookup lookup, const MerlIndex& x);

// f_r(V, L)·⟨N·L⟩ per channel, zero unless N·V > 0 and N·L > 0; the term a light adds is
// weight ⊙ π·measured_eval·I (engine/shading.h).
Rgb measured_eval(const Measured& m, const Vec3& N, const Vec3& V, const Vec3& L);

}  // namespace cc
