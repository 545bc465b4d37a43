// Micro-facet glossy lobes exactly as Cycles 3.4 evaluates them for its Glossy and Anisotropic
// BSDF nodes (docs/cycles-facts.md §1.2; blender/cycles v3.4.0
// src/kernel/closure/bsdf_microfacet.h and bsdf_ashikhmin_shirley.h). No Fresnel (F = 1).
//
// Every function returns Cycles' `eval`, which already contains cos θi: f_r(V, L)·⟨N·L⟩.
// N is the shading normal facing the viewer, V the unit vector to the viewer, L the unit vector
// to the light; zero unless N·V > 0 and N·L > 0. Frame for anisotropic lobes: Y = normalize(N×T),
// X = Y×N (make_orthonormals_tangent); m = normalize(V + L), and for a vector v, its local
// coordinates are (v·X, v·Y, v·N).
#pragma once

#include "scene/scene.h"

namespace cc {

struct TangentFrame {
    Vec3 X, Y, N;
};

// Cycles' make_orthonormals_tangent(N, T): Y = normalize(N × T), X = Y × N.
TangentFrame tangent_frame(const Vec3& N, const Vec3& T);

// The frame of isotropic lobes, whose value does not depend on it: tangent_frame(N, T) with
// T = +x, or +y where |N.x| ≥ 0.9.
TangentFrame isotropic_frame(const Vec3& N);

// GGX (Walter et al. 2007, eqs. 33–34; Cycles bsdf_microfacet_ggx_eval_reflect):
//   isotropic   D = α²/(π cos⁴θm (α² + tan²θm)²)
//   anisotropic D = 1/(π αx αy cos⁴θm (1 + (mx/(mz αx))² + (my/(mz αy))²)²)
//   G1(v) = 2/(1 + √(1 + α_v² tan²θv)),  α_v² = (vx² αx² + vy² αy²)/(vx² + vy²)
//   eval = D·G1(V)·G1(L)/(4 cos θo);  0 when αx·αy ≤ 1e-7 (Cycles treats it as a delta lobe).
double ggx_eval(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                const Vec3& L);

// Beckmann (Walter et al. 2007, eqs. 25–27; Cycles bsdf_microfacet_beckmann_eval_reflect):
//   D = exp(−((mx/αx)² + (my/αy)²)/mz²)/(π αx αy cos⁴θm)
//   G1: a = 1/(α_v tan θv); G1 = 1 if a ≥ 1.6, else (3.535a + 2.181a²)/(1 + 2.276a + 2.577a²)
//   eval = D·G1(V)·G1(L)/(4 cos θo);  0 when αx·αy ≤ 1e-7.
double beckmann_eval(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                     const Vec3& L);

// Ashikhmin–Shirley (Ashikhmin & Shirley 2000, eq. 4 without Fresnel; Cycles
// bsdf_ashikhmin_shirley_eval_reflect): α clamped to [1e-4, 1], n = 2/α² − 2,
//   isotropic   eval = cos θi·(n+1)/(8π)·(N·m)ⁿ/((m·V)·max(cos θi, cos θo))
//   anisotropic exponent (nx (m·X)² + ny (m·Y)²)/(1 − (m·N)²), norm √((nx+1)(ny+1))/(8π)
// with Cycles' guards: cos θi, cos θo, m·V, N·m at least 1e-6; 0 when max(αx, αy) ≤ 1e-4.
double ashikhmin_shirley_eval(double alpha_x, double alpha_y, const TangentFrame& f, const Vec3& V,
                              const Vec3& L);

// The lobe's eval (f_r·⟨N·L⟩) for the material's model, including Ward (engine/ward.h).
double glossy_eval(const Glossy& g, const Vec3& N, const Vec3& V, const Vec3& L);

// The frame glossy_eval evaluates the lobe in at N: tangent_frame(N, its tangent), or
// isotropic_frame(N) without one.
TangentFrame glossy_frame(const Glossy& g, const Vec3& N);
// glossy_eval in that frame (f = glossy_frame(g, N)), for callers that evaluate one normal's
// lobe many times (engine/merl_tabulation.cpp): the same value, bit for bit.
double glossy_eval(const Glossy& g, const TangentFrame& f, const Vec3& V, const Vec3& L);

}  // namespace cc
