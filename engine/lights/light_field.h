// A light field (scene.h LightFieldLight), sampled cell by cell of its nu × nv positions, so
// that its strata are aligned to the table's cells: position cell c is the rect_area light
// scene.h light_field_cell(field, c) of intensity light_field_cell_intensity(I, field), each
// stratum's intensity multiplied by the table entry of its emitted direction.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/lights/rect_area.h"
#include "scene/scene.h"

namespace cc {

// The table entry T of position cell c for the unit direction ω emitted from the light (towards
// the shaded point), Closest interpolation, with n_l = normalize(A1 × A2), Â1, Â2 the unit axes:
//   θ = acos(clamp(ω·n_l, −1, 1)),         iθ = min(⌊θ·nθ/(π/2)⌋, nθ − 1)
//   φ = atan2(ω·Â2, ω·Â1), + 2π if < 0,    iφ = ⌊φ·nφ/(2π)⌋, and 0 where that is nφ
// (φ = 2π after rounding is φ = 0). A table with nθ = 1 (nφ = 1) takes no acos (atan2).
const Rgb& light_field_radiance(const LightFieldLight& field, int cell, const Vec3& omega);

// The emitted(L, I) of position cell c (for_each_stratum_arrival): I_c ⊙ T(c, −L), nothing
// where T is 0 in every channel (no shadow ray for what sends nothing).
struct LightFieldEmission {
    LightFieldEmission(const Light& light, const LightFieldLight& field, int cell);
    bool operator()(const Vec3& L, Rgb& intensity) const;
    const LightFieldLight& field;
    int cell;
    Rgb cell_intensity;
};

// Position cell c's arrivals at p: those of rect_area_arrivals for light_field_cell(field, c)
// with intensity I_c, stratum by stratum with the same points, each intensity multiplied by
// T(c, ω), ω = −L its emitted direction:
//   I_c ⊙ T(c, ω) · ⟨n_l·ω⟩/(n²·d²)
// the Monte Carlo estimate of ∫ L(u, v, ω) cos θ' /d² dA over the cell, in the lecture's units
// (L = (π·I/A) ⊙ T). With T ≡ 1 the arrivals are rect_area_arrivals' to the bit. As a list, for
// tests.
std::vector<LightArrival> light_field_arrivals(const Light& light, const LightFieldLight& field,
                                               int cell, const Vec3& p);

}  // namespace cc

namespace cc::lights {

class LightField {
  public:
    using Kind = LightFieldLight;
    static constexpr bool kSampled = true;

    LightField(const Light& light, const LightFieldLight& kind) : light_(&light), kind_(&kind) {}
    const Light& light() const { return *light_; }

    // The position cells, each sampled as a rect_area light.
    int cells() const { return kind_->table.u_cells * kind_->table.v_cells; }
    // f(arrival) for every stratum of position cell c at p, from stratum_key(cell seed, p, path).
    template <class F>
    void for_each_arrival(int c, const Vec3& p, const std::optional<std::uint64_t>& path,
                          F&& f) const {
        const RectAreaLight cell = light_field_cell(*kind_, c);
        for_each_stratum_arrival(cell, p, stratum_key(cell.seed, p, path),
                                 LightFieldEmission(*light_, *kind_, c), f);
    }

    // samples × samples strata per position cell; the seed offset per run.
    static bool has_sample_count() { return true; }
    static void set_sample_count(LightFieldLight& kind, int n) { kind.samples = n; }
    static void offset_seed(LightFieldLight& kind, std::uint64_t by) { kind.seed += by; }

  private:
    const Light* light_;
    const LightFieldLight* kind_;
};

template <>
struct EngineLight<LightFieldLight> {
    using type = LightField;
};

}  // namespace cc::lights
