// Statistical comparison of a sampled render with a sampled reference, after Mitsuba 3's render
// tests (src/render/tests/test_renders.py): a per-pixel, per-channel Z-test with a Šidák
// correction, plus a global Z-test on the image sum that catches a bias too small to show in any
// single pixel.
//
//   per value:  z = |a − b| / √(σa² + σb²),  p = 2(1 − Φ(z)) = erfc(z/√2)
//   σ² are variances of the two means, each pooled over the 3×3 neighbourhood (a 9× better
//   variance estimate than one pixel's few runs; the noise varies slowly across the image),
//   floored at (variance_floor_relative · max)² so exact zeros stay comparable.
//   Šidák: α_value = 1 − (1 − α/2)^(1/values); a value fails when p ≤ α_value.
//   Pass (per pixel): at least min_pass_fraction (Mitsuba: 99.75 %) of the pixels have no
//   failing channel.
//   Global: Z = Σ_pixels Σ_c (a − b) / √(Σ_pixels (Σ_c σ_c)²), σ_c² = σa² + σb² per channel
//   (a pixel's channels come from the same samples, so their sum's variance is bounded by
//   (Σ_c σ_c)²; pixels are independent), p = erfc(|Z|/√2) > 1 − (1 − α)^(1/2) (the two tests
//   share α by Šidák). The global variance also carries a systematic term
//   (systematic_relative · Σ b)²: a reference renderer's deterministic error that no sample
//   count removes (Cycles computes in float32; its delta-light scenes deviate from the exact
//   models by up to ~3e-5 of the maximum, docs/blender-mapping.md §4). Without it the global test
//   would, with enough samples, reject any reference for its float rounding.
#pragma once

#include <string>

#include "engine/integrator.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct ZTestOptions {
    double alpha = 0.01;
    double min_pass_fraction = 0.9975;
    double variance_floor_relative = 1e-5;
    int pool_radius = 1;
    double systematic_relative = 1e-4;  // of the reference's image sum, global test only
};

struct ZTestResult {
    long long pixels = 0;
    long long failing_pixels = 0;
    double alpha_value = 0;
    double min_p = 1;
    int worst_x = 0, worst_y = 0;
    double global_z = 0, global_p = 1, alpha_global = 0;
    bool pixels_pass = true, global_pass = true;
    bool pass() const { return pixels_pass && global_pass; }
    std::string summary() const;
};

// a, b: the two means; var_a, var_b: the variances of those means (same sizes).
ZTestResult z_test(const Image& a, const Image& var_a, const Image& b, const Image& var_b,
                   const ZTestOptions& options = {});

// Mean and variance of the mean of several renders (sample variance / count).
struct MeanVariance {
    Image mean, variance;
};
MeanVariance mean_and_variance(const std::vector<Image>& renders);

// One image of a renderer that takes no seed, as one draw whose per-pixel variance is that of
// one of the reference's runs: the variance of the reference's mean × its number of runs. An
// assumption, stated with the verdict: a renderer noisier than one reference run fails it more
// often than α, a deterministic one less often.
MeanVariance one_draw_estimate(const Image& image, const Image& reference_variance,
                               int reference_runs);

// The scene with the seeds of each rect_area and light_field light, the environment and the
// paths + `offset`: run `offset` of a seeded estimate.
Scene with_seed_offset(const Scene& scene, unsigned offset);

// The engine's side of a comparison with a sampled reference: the scene rendered kEngineSeeds
// times, with_seed_offset 0, 1, …, kEngineSeeds − 1, and the mean and variance of the mean of
// those renders. `first_run`, when given, is the render of offset 0 (the scene's own seeds, with
// `options`), made by the caller: it is used in place of rendering it again. Not fewer: at 4,
// two of the tests' 1 % changes (a glossy lobe's weight) pass (docs/performance.md §9.4).
inline constexpr int kEngineSeeds = 8;
MeanVariance seeded_engine_estimate(const Scene& scene, const RenderOptions& options = {},
                                    const Image* first_run = nullptr);

}  // namespace cc
