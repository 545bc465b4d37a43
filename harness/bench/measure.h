// Timing and error measurement shared by the bench's sweeps.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "harness/bench/point.h"
#include "image/image.h"

namespace cc {

struct Timing {
    double median = 0, min = 0, max = 0;
};

// Median, min and max of the given durations (seconds); at least one.
Timing summarize_seconds(std::vector<double> seconds);

// The wall time of one call of f(), in seconds.
template <typename F>
double time_once(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Calls f() `runs` times and times each call.
template <typename F>
Timing time_runs(int runs, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) t.push_back(time_once(f));
    return summarize_seconds(std::move(t));
}

// RMS over every channel of every pixel of a − b (same size); the largest |a − b| in max_error.
double rms_error(const Image& a, const Image& b, double* max_error);

// A point with its timing, and its error: `image` against `reference`.
BenchPoint measured_point(const std::string& scene, const std::string& method,
                          const std::string& config, const std::string& reference_label, int runs,
                          const Timing& timing, const Image& image, const Image& reference);

}  // namespace cc
