#include "engine/lights/environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cc {
namespace {

// The index i with cdf[i] ≤ x < cdf[i + 1] among entries of non-zero width, and where x lies
// within it, in [0, 1).
std::pair<int, double> invert(const double* cdf, int n, double x) {
    const double* it = std::upper_bound(cdf, cdf + n + 1, x);
    int i = static_cast<int>(it - cdf) - 1;
    i = std::clamp(i, 0, n - 1);
    while (i > 0 && !(cdf[i + 1] > cdf[i])) --i;  // x at the very top: the last non-empty entry
    const double width = cdf[i + 1] - cdf[i];
    return {i, width > 0 ? std::clamp((x - cdf[i]) / width, 0.0, std::nextafter(1.0, 0.0)) : 0};
}

}  // namespace

EnvironmentLight::EnvironmentLight(const Environment& environment)
    : env_(environment),
      width_(environment.map.width),
      height_(environment.map.height),
      cos_g_(std::cos(environment.rotation_degrees * std::numbers::pi / 180)),
      sin_g_(std::sin(environment.rotation_degrees * std::numbers::pi / 180)) {
    row_cdf_.assign(static_cast<std::size_t>(height_) + 1, 0.0);
    column_cdf_.assign(static_cast<std::size_t>(height_) * (width_ + 1), 0.0);
    for (int r = 0; r < height_; ++r) {
        double* cdf = column_cdf_.data() + static_cast<std::size_t>(r) * (width_ + 1);
        for (int c = 0; c < width_; ++c) cdf[c + 1] = cdf[c] + weight(c, r);
        row_cdf_[r + 1] = row_cdf_[r] + cdf[width_];
    }
    total_ = row_cdf_[height_];
}

double EnvironmentLight::weight(int column, int row) const {
    const Rgb t = env_.map.at(column, row);
    return (t.r + t.g + t.b) / 3 * std::sin(std::numbers::pi * (row + 0.5) / height_);
}

double EnvironmentLight::density(int column, int row, double sin_theta) const {
    return weight(column, row) * width_ * height_ /
           (total_ * 2 * std::numbers::pi * std::numbers::pi * sin_theta);
}

EnvironmentLight::Texel EnvironmentLight::texel_of(const Vec3& d) const {
    // d_r = R_y(−γ)·d, then Blender's frame b = (x, −z, y).
    const Vec3 r{d.x * cos_g_ - d.z * sin_g_, d.y, d.x * sin_g_ + d.z * cos_g_};
    const double bx = r.x, by = -r.z, bz = r.y;
    const double u = 0.5 - std::atan2(by, bx) / (2 * std::numbers::pi);
    const double theta = std::acos(std::clamp(bz, -1.0, 1.0));
    const double v = 1 - theta / std::numbers::pi;
    const auto wrap = [](long long i, int n) { return static_cast<int>(((i % n) + n) % n); };
    Texel t;
    t.column = wrap(static_cast<long long>(std::floor(u * width_)), width_);
    t.row = height_ - 1 - wrap(static_cast<long long>(std::floor(v * height_)), height_);
    t.sin_theta = std::sin(theta);
    return t;
}

Rgb EnvironmentLight::radiance(const Vec3& d) const {
    const Texel t = texel_of(d);
    return env_.map.at(t.column, t.row) * env_.strength;
}

double EnvironmentLight::pdf(const Vec3& d) const {
    return lookup(d).pdf;
}

EnvironmentLight::Lookup EnvironmentLight::lookup(const Vec3& d) const {
    const Texel t = texel_of(d);
    const double p = total_ > 0 && t.sin_theta > 0 ? density(t.column, t.row, t.sin_theta) : 0;
    return {env_.map.at(t.column, t.row) * env_.strength, p};
}

std::optional<EnvironmentLight::Sample> EnvironmentLight::sample(double xi1, double xi2) const {
    if (!(total_ > 0)) return std::nullopt;
    const auto [row, eta] = invert(row_cdf_.data(), height_, xi1 * total_);
    const double* cdf = column_cdf_.data() + static_cast<std::size_t>(row) * (width_ + 1);
    const auto [column, zeta] = invert(cdf, width_, xi2 * cdf[width_]);
    // File row r spans θ ∈ [rπ/H, (r+1)π/H]; column c spans u ∈ [c/W, (c+1)/W), φ = π − 2πu.
    const double theta = std::numbers::pi * (row + eta) / height_;
    const double phi = std::numbers::pi - 2 * std::numbers::pi * (column + zeta) / width_;
    const double st = std::sin(theta);
    const Vec3 b{st * std::cos(phi), st * std::sin(phi), std::cos(theta)};
    const Vec3 r{b.x, b.z, -b.y};  // back from Blender's frame
    const Vec3 d{r.x * cos_g_ + r.z * sin_g_, r.y, -r.x * sin_g_ + r.z * cos_g_};  // R_y(γ)
    if (!(st > 0)) return std::nullopt;
    return Sample{d, density(column, row, st), env_.map.at(column, row) * env_.strength};
}

}  // namespace cc
