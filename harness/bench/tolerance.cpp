#include "harness/bench/tolerance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "harness/compare/scene_check.h"
#include "harness/references/suite.h"
#include "harness/store/reference_store.h"

namespace cc {
namespace {

std::string number(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// The RMS of a variance image's standard errors: √(mean over pixels and channels).
double rms_standard_error(const Image& variance) {
    double s = 0;
    for (const float v : variance.pixels) s += std::max(0.0, double(v));
    return variance.pixels.empty() ? 0 : std::sqrt(s / double(variance.pixels.size()));
}

}  // namespace

std::string criterion_name(BenchCriterion criterion) {
    switch (criterion) {
        case BenchCriterion::kPerPixel:
            return "per pixel";
        case BenchCriterion::kNoise:
            return "noise";
        case BenchCriterion::kNone:
            break;
    }
    return "none";
}

BenchTolerance bench_tolerance(const Scene& scene, const Image& converged,
                               const std::filesystem::path& references,
                               const std::string& preferred) {
    BenchTolerance t;
    const std::string name = scene_name(scene.source);
    if (!scene.meta.tolerance) {
        t.description = "the scene states no tolerance (meta.tolerance)";
        return t;
    }
    std::vector<std::string> order;
    if (std::find(scene.meta.references.begin(), scene.meta.references.end(), preferred) !=
        scene.meta.references.end()) {
        order.push_back(preferred);
    }
    for (const auto& r : scene.meta.references) {
        if (r != preferred) order.push_back(r);
    }
    std::string deterministic;
    nlohmann::json deterministic_provenance;
    try {
        for (const auto& renderer : order) {
            const ReferencePaths paths = reference_paths(references, renderer, name);
            const auto provenance = read_provenance(paths);
            if (!provenance) continue;
            if (provenance->value("statistical", false)) {
                t.criterion = BenchCriterion::kNoise;
                t.line_rms = rms_standard_error(read_variance(paths, *provenance));
                t.description = "noise: RMS error at most the " + renderer +
                                " reference's own standard error, RMS " +
                                number("%.3g", t.line_rms) + " (the scale of its z-test)";
                return t;
            }
            if (deterministic.empty()) {
                deterministic = renderer;
                deterministic_provenance = *provenance;
            }
        }
        if (deterministic.empty()) {
            t.description = "no committed reference under " + references.string();
            return t;
        }
        const Tolerance& tol = *scene.meta.tolerance;
        t.thresholds = thresholds_for(tol, Reference{converged, deterministic_provenance});
        const double p = tol.fail_percent / 100;
        t.line_rms = std::sqrt((1 - p) * t.thresholds.fail * t.thresholds.fail +
                               p * t.thresholds.hard_fail * t.thresholds.hard_fail);
        t.criterion = BenchCriterion::kPerPixel;
        t.description = "per pixel: " + number("%g", tol.fail_steps) + " steps of the " +
                        deterministic + " reference's encoding (" +
                        number("%.3g", t.thresholds.fail) + "), at most " +
                        number("%g", tol.fail_percent) + " % of the pixels over it, none over " +
                        number("%.3g", t.thresholds.hard_fail) + "; above RMS " +
                        number("%.3g", t.line_rms) + " no image passes";
    } catch (const std::exception& e) {
        t = {};
        t.description = std::string("the committed reference cannot be read: ") + e.what();
    }
    return t;
}

bool meets_tolerance(const BenchTolerance& t, const Image& image, const Image& converged,
                     double rms) {
    switch (t.criterion) {
        case BenchCriterion::kPerPixel:
            return compare_images(image, converged, t.thresholds).verdict != Verdict::kFail;
        case BenchCriterion::kNoise:
            return rms <= t.line_rms;
        case BenchCriterion::kNone:
            break;
    }
    return false;
}

}  // namespace cc
