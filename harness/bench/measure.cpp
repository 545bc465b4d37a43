#include "harness/bench/measure.h"

#include <cmath>
#include <stdexcept>

namespace cc {

Timing summarize_seconds(std::vector<double> t) {
    if (t.empty()) throw std::logic_error("summarize_seconds: no runs");
    std::sort(t.begin(), t.end());
    return {t[t.size() / 2], t.front(), t.back()};
}

double rms_error(const Image& a, const Image& b, double* max_error) {
    if (a.pixels.size() != b.pixels.size()) throw std::logic_error("rms_error: sizes differ");
    double s = 0, m = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const double d = double(a.pixels[i]) - double(b.pixels[i]);
        s += d * d;
        m = std::max(m, std::abs(d));
    }
    if (max_error) *max_error = m;
    return std::sqrt(s / double(a.pixels.size()));
}

BenchPoint measured_point(const std::string& scene, const std::string& method,
                          const std::string& config, const std::string& reference_label, int runs,
                          const Timing& timing, const Image& image, const Image& reference) {
    BenchPoint b;
    b.scene = scene;
    b.method = method;
    b.config = config;
    b.reference = reference_label;
    b.runs = runs;
    b.median_seconds = timing.median;
    b.min_seconds = timing.min;
    b.max_seconds = timing.max;
    b.rms_error = rms_error(image, reference, &b.max_error);
    return b;
}

}  // namespace cc
