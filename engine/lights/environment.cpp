#include "engine/lights/environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/sampling.h"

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

// invert() through the guide: the cell of x, its bounds on the answer, then the search in them.
std::pair<int, double> guided_invert(const double* cdf, const int* guide, int n, double x) {
    const int k = std::clamp(static_cast<int>(x / cdf[n] * n), 0, n - 1);
    // x may round into the cell above or below the one whose lower end bounds it: widen by one.
    const int first = std::max(guide[std::max(k - 1, 0)] - 1, 0);
    const int last = std::min(guide[std::min(k + 2, n)], n + 1) - 1;
    return invert(cdf, n, x, first, last);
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
    weights_.resize(static_cast<std::size_t>(height_) * width_);
    for (int r = 0; r < height_; ++r) {
        const double sin_row = std::sin(std::numbers::pi * (r + 0.5) / height_);
        double* cdf = column_cdf_.data() + static_cast<std::size_t>(r) * (width_ + 1);
        for (int c = 0; c < width_; ++c) {
            const Rgb t = env_.map.at(c, r);
            const double w = (t.r + t.g + t.b) / 3 * sin_row;
            weights_[static_cast<std::size_t>(r) * width_ + c] = w;
            cdf[c + 1] = cdf[c] + w;
        }
        row_cdf_[r + 1] = row_cdf_[r] + cdf[width_];
    }
    total_ = row_cdf_[height_];
    row_guide_.resize(static_cast<std::size_t>(height_) + 1);
    build_guide(row_cdf_.data(), height_, row_guide_.data());
    column_guide_.resize(static_cast<std::size_t>(height_) * (width_ + 1));
    for (int r = 0; r < height_; ++r) {
        const std::size_t at = static_cast<std::size_t>(r) * (width_ + 1);
        if (column_cdf_[at + width_] > 0)
            build_guide(column_cdf_.data() + at, width_, column_guide_.data() + at);
    }
}

double EnvironmentLight::weight(int column, int row) const {
    return weights_[static_cast<std::size_t>(row) * width_ + column];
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
    const auto [row, eta] =
        guided_invert(row_cdf_.data(), row_guide_.data(), height_, xi1 * total_);
    const std::size_t at = static_cast<std::size_t>(row) * (width_ + 1);
    const double* cdf = column_cdf_.data() + at;
    const auto [column, zeta] =
        guided_invert(cdf, column_guide_.data() + at, width_, xi2 * cdf[width_]);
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

Rgb environment_direct(const EnvironmentLight& light, const EmbreeScene& geometry,
                       const Material& material, const SurfaceHit& hit, const Vec3& N,
                       const Vec3& D, unsigned terms, const SampleNumbers& xi, RayCounts& counts) {
    const Environment& env = light.environment();
    const bool importance = env.sampling == EnvironmentSampling::kImportance;
    const Vec3& p = hit.point;
    const double epsilon = shadow_epsilon(p);
    // f(ω)/p: the integrand over a density, where ω of radiance L reaches the front side
    // unshadowed.
    auto term = [&](const Vec3& w, const Rgb& L, double weight_over_pdf) -> Rgb {
        if (!(dot(N, w) >= kFrontSideThreshold)) return {};
        ++counts.shadow;
        if (geometry.occluded({p, w}, epsilon, INFINITY, hit.object)) return {};
        return direct_light(material, N, D, w, L * (1 / std::numbers::pi), terms) * weight_over_pdf;
    };
    const auto n = static_cast<std::uint32_t>(env.samples);
    Rgb sum;
    for (std::uint32_t i = 0; i < n; ++i) {
        const Uniform2 xb = xi.sequence.pair(xi.index + i, xi.first_pair);
        const Vec3 wb = cosine_direction(N, xb.x1, xb.x2);
        const double pb = std::max(0.0, dot(N, wb)) / std::numbers::pi;
        if (!importance) {
            if (pb > 0) sum += term(wb, light.radiance(wb), 1 / pb);
            continue;
        }
        if (pb > 0) {
            const EnvironmentLight::Lookup at = light.lookup(wb);
            sum += term(wb, at.radiance, power_weight_over_pdf(pb, at.pdf));
        }
        const Uniform2 xl = xi.sequence.pair(xi.index + i, xi.first_pair + 1);
        if (const auto s = light.sample(xl.x1, xl.x2)) {
            const double pl = s->pdf;
            const double pbl = std::max(0.0, dot(N, s->direction)) / std::numbers::pi;
            sum += term(s->direction, s->radiance, power_weight_over_pdf(pl, pbl));
        }
    }
    return sum * (1.0 / env.samples);
}

}  // namespace cc
