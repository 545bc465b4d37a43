#include "engine/lights/environment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <tuple>

namespace cc {
namespace {

// The index i with cdf[i] ≤ x < cdf[i + 1] among entries of non-zero width, and where x lies
// within it, in [0, 1). The search runs within [first, last] (a guide's bounds on the answer of
// std::upper_bound over the whole table, so the answer is the same).
std::pair<int, double> invert(const double* cdf, int n, double x, int first, int last) {
    const double* it = std::upper_bound(cdf + first, cdf + last + 1, x);
    int i = static_cast<int>(it - cdf) - 1;
    i = std::clamp(i, 0, n - 1);
    while (i > 0 && !(cdf[i + 1] > cdf[i])) --i;  // x at the very top: the last non-empty entry
    const double width = cdf[i + 1] - cdf[i];
    return {i, width > 0 ? std::clamp((x - cdf[i]) / width, 0.0, std::nextafter(1.0, 0.0)) : 0};
}

// A guide to a CDF of n entries (n + 1 values from 0 to cdf[n]): for cell k of n equal parts of
// [0, cdf[n]], guide[k] is upper_bound's answer at the cell's lower end, so that the answer for
// any x in the cell lies in [guide[k], guide[k + 1]] (guide[n] = n + 1, the table's end). The
// search then takes a step or two where a whole-table search takes log₂ n (Chen and Asau 1974,
// "On generating random variates from an empirical distribution").
void build_guide(const double* cdf, int n, int* guide) {
    int i = 0;
    for (int k = 0; k < n; ++k) {
        const double x = cdf[n] * k / n;
        while (i <= n && !(cdf[i] > x)) ++i;
        guide[k] = i;
    }
    guide[n] = n + 1;
}

// The guide's bounds [first, last] on invert()'s answer at x: the cell of x, widened by one on
// each side (x may round into the cell above or below the one whose lower end bounds it).
struct GuideBounds {
    int first, last;
};
GuideBounds guide_bounds(const double* cdf, const int* guide, int n, double x) {
    const int k = std::clamp(static_cast<int>(x / cdf[n] * n), 0, n - 1);
    return {std::max(guide[std::max(k - 1, 0)] - 1, 0),
            std::min(guide[std::min(k + 2, n)], n + 1) - 1};
}

// invert() through the guide: the cell of x, its bounds on the answer, then the search in them.
std::pair<int, double> guided_invert(const double* cdf, const int* guide, int n, double x) {
    const GuideBounds b = guide_bounds(cdf, guide, n, x);
    return invert(cdf, n, x, b.first, b.last);
}

}  // namespace

EnvironmentLight::EnvironmentLight(const Environment& environment)
    : env_(environment),
      width_(environment.map.width),
      height_(environment.map.height),
      cos_g_(std::cos(environment.rotation_degrees * std::numbers::pi / 180)),
      sin_g_(std::sin(environment.rotation_degrees * std::numbers::pi / 180)) {
    // The tables are written entry by entry, none read before it is written: allocated without
    // a zero fill, which would be most of their set-up (every render of the scene repeats it).
    const std::size_t row_entries = static_cast<std::size_t>(width_) + 1;
    row_cdf_ = std::make_unique_for_overwrite<double[]>(static_cast<std::size_t>(height_) + 1);
    column_cdf_ = std::make_unique_for_overwrite<double[]>(height_ * row_entries);
    sin_rows_ = std::make_unique_for_overwrite<double[]>(static_cast<std::size_t>(height_));
    row_cdf_[0] = 0;
    for (int r = 0; r < height_; ++r) {
        sin_rows_[r] = std::sin(std::numbers::pi * (r + 0.5) / height_);
        double* cdf = column_cdf_.get() + r * row_entries;
        cdf[0] = 0;
        for (int c = 0; c < width_; ++c) cdf[c + 1] = cdf[c] + weight(c, r);
        row_cdf_[r + 1] = row_cdf_[r] + cdf[width_];
    }
    total_ = row_cdf_[height_];
    row_guide_ = std::make_unique_for_overwrite<int[]>(static_cast<std::size_t>(height_) + 1);
    build_guide(row_cdf_.get(), height_, row_guide_.get());
    column_guide_ = std::make_unique_for_overwrite<int[]>(height_ * row_entries);
    for (int r = 0; r < height_; ++r) {
        const double* cdf = column_cdf_.get() + r * row_entries;
        int* guide = column_guide_.get() + r * row_entries;
        // A row of zero weight is never drawn (invert() steps down to a row of some weight).
        if (cdf[width_] > 0) {
            build_guide(cdf, width_, guide);
        } else {
            std::fill(guide, guide + row_entries, 0);
        }
    }
}

// f = mean(R, G, B)·sin θ_r of the texel, computed where it is needed rather than stored: its
// texel is read anyway for the radiance.
double EnvironmentLight::weight(int column, int row) const {
    const Rgb t = env_.map.at(column, row);
    return (t.r + t.g + t.b) / 3 * sin_rows_[row];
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
    const auto [row, eta] = guided_invert(row_cdf_.get(), row_guide_.get(), height_, xi1 * total_);
    const std::size_t at = static_cast<std::size_t>(row) * (width_ + 1);
    const double* cdf = column_cdf_.get() + at;
    const auto [column, zeta] =
        guided_invert(cdf, column_guide_.get() + at, width_, xi2 * cdf[width_]);
    return sample_at(row, eta, column, zeta);
}

void EnvironmentLight::sample_lanes(const double* xi1, const double* xi2, int count,
                                    std::optional<Sample>* out) const {
    if (!(total_ > 0)) {
        for (int k = 0; k < count; ++k) out[k].reset();
        return;
    }
    struct Draw {
        int row;
        double eta;
        const double* cdf;  // the row's column CDF and guide
        const int* guide;
        double x;
        GuideBounds bounds;
    };
    std::array<Draw, 16> draws;
    const std::size_t row_entries = static_cast<std::size_t>(width_) + 1;
    // The rows (their tables are small), and a prefetch of what the columns' bounds read: the
    // row's sum and the guide around the cell of ξ2 (x / cdf[n] · n is ξ2 · n up to rounding).
    for (int k = 0; k < count; ++k) {
        Draw& d = draws[static_cast<std::size_t>(k)];
        std::tie(d.row, d.eta) =
            guided_invert(row_cdf_.get(), row_guide_.get(), height_, xi1[k] * total_);
        const std::size_t at = static_cast<std::size_t>(d.row) * row_entries;
        d.cdf = column_cdf_.get() + at;
        d.guide = column_guide_.get() + at;
        const int cell = std::clamp(static_cast<int>(xi2[k] * width_), 0, width_ - 1);
        __builtin_prefetch(d.cdf + width_);
        __builtin_prefetch(d.guide + std::max(cell - 1, 0));
        __builtin_prefetch(d.guide + std::min(cell + 2, width_));
    }
    // The columns' bounds, and a prefetch of the CDF entries the search reads.
    for (int k = 0; k < count; ++k) {
        Draw& d = draws[static_cast<std::size_t>(k)];
        d.x = xi2[k] * d.cdf[width_];
        d.bounds = guide_bounds(d.cdf, d.guide, width_, d.x);
        __builtin_prefetch(d.cdf + d.bounds.first);
        __builtin_prefetch(d.cdf + d.bounds.last + 1);
    }
    for (int k = 0; k < count; ++k) {
        const Draw& d = draws[static_cast<std::size_t>(k)];
        const auto [column, zeta] = invert(d.cdf, width_, d.x, d.bounds.first, d.bounds.last);
        out[k] = sample_at(d.row, d.eta, column, zeta);
    }
}

std::optional<EnvironmentLight::Sample> EnvironmentLight::sample_at(int row, double eta, int column,
                                                                    double zeta) const {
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
