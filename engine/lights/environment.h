// The environment light (scene.h Environment), looked up and sampled as Cycles 3.4 looks up and
// samples its world (docs/cycles-facts.md §5, cited as "facts").
//
// Lookup of a scene direction d, γ the scene's rotation, R_y the right-handed rotation about +y:
//   d_r = R_y(−γ)·d;  b = (d_r.x, −d_r.z, d_r.y)            (Blender's frame, +z up)
//   u = ½ − atan2(b.y, b.x)/(2π),  v = 1 − acos(b.z)/π     (direction_to_equirectangular)
//   Closest: column ⌊u·W⌋ mod W, file row H−1 − (⌊v·H⌋ mod H); radiance = strength·texel.
// So +y is the top row, −y the bottom row, and with γ = 0 the scene's +x is the image's centre
// column and −z (away from a camera on +z) is u = 0.25.
//
// Importance sampling, one cell per texel (Cycles builds a finer map, with the same integral):
// cell weight f = mean(R, G, B)·sin θ_r, θ_r = π(r + ½)/H at the row's centre; a row by the
// marginal CDF, a column by the row's CDF, a point uniform in (u, v) within the texel. Per solid
// angle (dω = 2π² sin θ du dv):
//   p(ω) = f·W·H / (Σf · 2π² sin θ(ω))                      (facts §5.2, background_map_pdf)
// What its directions add at a hit is the direct-lighting module's (DirectLighting::environment,
// engine/direct_lighting.h), where the environment is a light named Environment::kLightName.
#pragma once

#include <memory>
#include <optional>

#include "scene/scene.h"

namespace cc {

class EnvironmentLight {
  public:
    explicit EnvironmentLight(const Environment& environment);

    const Environment& environment() const { return env_; }

    // strength·texel seen along unit d.
    Rgb radiance(const Vec3& d) const;

    struct Sample {
        Vec3 direction;  // unit
        double pdf = 0;  // per solid angle
        Rgb radiance;    // strength·texel of the cell drawn
    };
    // A direction drawn by the importance map from (ξ1, ξ2) ∈ [0, 1)²; nullopt when the map is
    // black everywhere (nothing to sample).
    std::optional<Sample> sample(double xi1, double xi2) const;
    // sample(xi1[k], xi2[k]) into out[k] for k < count ≤ 16, step by step over all k: the rows,
    // then the columns' bounds, then the columns and the rest, each step's table reads
    // prefetched by the step before, so that the lanes' cache misses overlap (a map's column
    // tables are megabytes). The same values as sample().
    void sample_lanes(const double* xi1, const double* xi2, int count,
                      std::optional<Sample>* out) const;
    // The importance map's density at unit d, per solid angle (0 at the poles, where sin θ = 0).
    double pdf(const Vec3& d) const;

    // radiance(d) and pdf(d) from one texel search.
    struct Lookup {
        Rgb radiance;
        double pdf = 0;
    };
    Lookup lookup(const Vec3& d) const;

  private:
    struct Texel {
        int column = 0, row = 0;  // row counted from the top of the file
        double sin_theta = 0;     // at d itself
    };
    Texel texel_of(const Vec3& d) const;
    double weight(int column, int row) const;
    // p(ω) for a direction in texel (column, row) with sin θ(ω) = sin_theta > 0.
    double density(int column, int row, double sin_theta) const;
    // sample()'s direction, density and radiance at (row + η, column + ζ) of the map.
    std::optional<Sample> sample_at(int row, double eta, int column, double zeta) const;

    const Environment& env_;
    int width_, height_;
    double cos_g_, sin_g_;
    std::unique_ptr<double[]> sin_rows_;    // sin θ_r per row
    std::unique_ptr<double[]> row_cdf_;     // height_ + 1 entries, from 0 to total_
    std::unique_ptr<double[]> column_cdf_;  // per row, width_ + 1 entries, from 0 to its sum
    // Guides to the CDFs' inversion (environment.cpp build_guide): height_ + 1 entries, and
    // width_ + 1 per row.
    std::unique_ptr<int[]> row_guide_;
    std::unique_ptr<int[]> column_guide_;
    double total_ = 0;
};

}  // namespace cc
