#include "harness/compare/statistical.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "engine/lights/light.h"
#include "harness/compare/compare.h"

namespace cc {
namespace {

std::vector<double> pooled(const Image& v, int radius) {
    std::vector<double> out(v.pixels.size(), 0.0);
    for (int y = 0; y < v.height; ++y) {
        for (int x = 0; x < v.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                double sum = 0;
                int count = 0;
                for (int j = std::max(0, y - radius); j <= std::min(v.height - 1, y + radius);
                     ++j) {
                    for (int i = std::max(0, x - radius); i <= std::min(v.width - 1, x + radius);
                         ++i) {
                        sum += v.pixels[v.index(i, j) + static_cast<std::size_t>(c)];
                        ++count;
                    }
                }
                out[v.index(x, y) + static_cast<std::size_t>(c)] = sum / count;
            }
        }
    }
    return out;
}

}  // namespace

std::string ZTestResult::summary() const {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "z-test: %lld of %lld pixels fail (p <= %.3g, Sidak), smallest p %.3g at (%d, "
                  "%d); global Z = %.3g, p = %.3g (alpha %.3g): %s",
                  failing_pixels, pixels, alpha_value, min_p, worst_x, worst_y, global_z, global_p,
                  alpha_global, pass() ? "PASS" : "FAIL");
    return buf;
}

ZTestResult z_test(const Image& a, const Image& var_a, const Image& b, const Image& var_b,
                   const ZTestOptions& o) {
    for (const Image* i : {&var_a, &b, &var_b}) {
        if (i->width != a.width || i->height != a.height) {
            throw std::runtime_error("z_test: images of different sizes");
        }
    }
    const auto va = pooled(var_a, o.pool_radius), vb = pooled(var_b, o.pool_radius);
    const double floor = std::pow(o.variance_floor_relative * max_value(b), 2);
    ZTestResult r;
    r.pixels = static_cast<long long>(a.width) * a.height;
    const double values = static_cast<double>(r.pixels) * 3;
    r.alpha_global = 1 - std::pow(1 - o.alpha, 0.5);
    r.alpha_value = 1 - std::pow(1 - o.alpha / 2, 1 / values);
    double sum_diff = 0, sum_var = 0, sum_b = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            bool fails = false;
            double pixel_diff = 0, pixel_sd = 0;
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = a.index(x, y) + static_cast<std::size_t>(c);
                const double d = static_cast<double>(a.pixels[i]) - b.pixels[i];
                const double var = std::max(va[i] + vb[i], floor);
                pixel_diff += d;
                sum_b += b.pixels[i];
                pixel_sd += std::sqrt(var);
                const double p = std::erfc(std::abs(d) / std::sqrt(2 * var));
                if (p < r.min_p) {
                    r.min_p = p;
                    r.worst_x = x;
                    r.worst_y = y;
                }
                fails |= p <= r.alpha_value;
            }
            // A pixel's channels share their samples: the variance of their sum is bounded by
            // (σr + σg + σb)² (Cauchy–Schwarz), used as is; pixels are independent.
            sum_diff += pixel_diff;
            sum_var += pixel_sd * pixel_sd;
            r.failing_pixels += fails;
        }
    }
    r.pixels_pass = static_cast<double>(r.pixels - r.failing_pixels) >=
                    o.min_pass_fraction * static_cast<double>(r.pixels);
    sum_var += std::pow(o.systematic_relative * sum_b, 2);
    r.global_z = sum_var > 0 ? sum_diff / std::sqrt(sum_var) : 0;
    r.global_p = std::erfc(std::abs(r.global_z) / std::sqrt(2.0));
    r.global_pass = r.global_p > r.alpha_global;
    return r;
}

MeanVariance mean_and_variance(const std::vector<Image>& renders) {
    if (renders.size() < 2) throw std::runtime_error("mean_and_variance: needs 2 renders or more");
    const Image& first = renders.front();
    MeanVariance out{Image(first.width, first.height), Image(first.width, first.height)};
    const double k = static_cast<double>(renders.size());
    for (std::size_t i = 0; i < first.pixels.size(); ++i) {
        double s = 0, s2 = 0;
        for (const Image& r : renders) {
            s += r.pixels[i];
            s2 += static_cast<double>(r.pixels[i]) * r.pixels[i];
        }
        const double m = s / k;
        out.mean.pixels[i] = static_cast<float>(m);
        out.variance.pixels[i] = static_cast<float>(std::max(0.0, (s2 - k * m * m) / (k - 1)) / k);
    }
    return out;
}

MeanVariance one_draw_estimate(const Image& image, const Image& reference_variance,
                               int reference_runs) {
    if (reference_variance.width != image.width || reference_variance.height != image.height) {
        throw std::runtime_error("one_draw_estimate: images of different sizes");
    }
    MeanVariance out{image, reference_variance};
    for (float& v : out.variance.pixels) v *= static_cast<float>(reference_runs);
    return out;
}

Scene with_seed_offset(const Scene& scene, unsigned offset) {
    Scene s = scene;
    for (Light& l : s.lights) offset_seed(l, offset);
    if (s.environment) s.environment->seed += offset;
    if (s.global_illumination) s.global_illumination->seed += offset;
    return s;
}

MeanVariance seeded_engine_estimate(const Scene& scene, const RenderOptions& options,
                                    const Image* first_run) {
    std::vector<Image> renders;
    for (unsigned run = 0; run < kEngineSeeds; ++run) {
        if (run == 0 && first_run) {
            renders.push_back(*first_run);
            continue;
        }
        renders.push_back(render(with_seed_offset(scene, run), options));
    }
    return mean_and_variance(renders);
}

}  // namespace cc
