#include "harness/bench/tolerance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "harness/bench/measure.h"
#include "harness/references/suite.h"

namespace cc {
namespace {

std::string number(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// The reference with every pixel a one-sided bound could explain replaced by the image's: those
// whose reference is nowhere brighter than the image by more than `fail` (explained.h). The
// image's comparison with it is the best any one-sided bound can make of it.
Image explain_every_candidate(const Image& image, const Image& reference, double fail) {
    Image out = reference;
    for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
        bool candidate = true;
        for (std::size_t c = i; c < i + 3; ++c) {
            candidate = candidate && reference.pixels[c] <= image.pixels[c] + fail;
        }
        if (candidate)
            std::copy_n(image.pixels.begin() + std::ptrdiff_t(i), 3,
                        out.pixels.begin() + std::ptrdiff_t(i));
    }
    return out;
}

}  // namespace

std::string criterion_name(BenchCriterion criterion) {
    switch (criterion) {
        case BenchCriterion::kPerPixel:
            return "per pixel";
        case BenchCriterion::kZTest:
            return "z-test";
        case BenchCriterion::kNone:
            break;
    }
    return "none";
}

BenchTolerance bench_tolerance(const Scene& scene, const std::filesystem::path& references,
                               const std::string& preferred) {
    BenchTolerance t;
    const std::string name = scene_name(scene.source);
    if (!scene.meta.tolerance) {
        t.description = "the scene states no tolerance (meta.tolerance)";
        return t;
    }
    std::vector<std::string> order;
    const auto& named = scene.meta.references;
    if (std::find(named.begin(), named.end(), preferred) != named.end()) order.push_back(preferred);
    for (const auto& r : named) {
        if (r != preferred) order.push_back(r);
    }
    try {
        for (const auto& renderer : order) {
            const ReferencePaths paths = reference_paths(references, renderer, name);
            auto reference = read_reference(paths);
            if (!reference) continue;
            if (reference->image.width != scene.image.width ||
                reference->image.height != scene.image.height) {
                t.description = "the committed " + renderer + " reference is not the scene's size";
                return t;
            }
            t.renderer = renderer;
            t.reference = std::move(*reference);
            if (t.reference.provenance.value("statistical", false)) {
                t.criterion = BenchCriterion::kZTest;
                t.variance = read_variance(paths, t.reference.provenance);
                t.description = "z-test against the committed " + renderer + " reference (" +
                                std::to_string(kEngineSeeds) +
                                " seeded runs, the report's thresholds), RMS error against it at "
                                "most the stated setting's";
                return t;
            }
            const Tolerance& tol = *scene.meta.tolerance;
            t.thresholds = thresholds_for(tol, t.reference);
            const double p = tol.fail_percent / 100;
            t.line_rms = std::sqrt((1 - p) * t.thresholds.fail * t.thresholds.fail +
                                   p * t.thresholds.hard_fail * t.thresholds.hard_fail);
            t.criterion = BenchCriterion::kPerPixel;
            t.description =
                "per pixel against the committed " + renderer + " reference, as " +
                "check: " + number("%g", tol.fail_steps) + " steps of its encoding (" +
                number("%.3g", t.thresholds.fail) + "), at most " + number("%g", tol.fail_percent) +
                " % of the pixels over it, none over " + number("%.3g", t.thresholds.hard_fail) +
                "; above RMS " + number("%.3g", t.line_rms) + " no image passes";
            return t;
        }
        t.description = "no committed reference under " + references.string();
    } catch (const std::exception& e) {
        t = {};
        t.description = std::string("the committed reference cannot be read: ") + e.what();
    }
    return t;
}

ToleranceTest per_pixel_test(const BenchTolerance& t, const Scene& scene, const Image& image,
                             const DifferenceBound& bound) {
    ToleranceTest r;
    const Image& ref = t.reference.image;
    r.rms = rms_error(image, ref, nullptr);
    SceneCheck c = check_against(scene, image, t.reference, {});
    if (c.result.verdict == Verdict::kFail && bound &&
        compare_images(image, explain_every_candidate(image, ref, t.thresholds.fail), t.thresholds)
                .verdict != Verdict::kFail) {
        const ComputedBound computed = bound();
        c = check_against(scene, image, t.reference, [&] { return computed; });
        if (c.explained.pixels > 0) {
            // As `check`, the explained pixels are left out of the figures: the RMS error is
            // against the reference with them replaced by the image's.
            Explained again;
            r.rms = rms_error(
                image, excuse_explained(image, ref, computed, t.thresholds.fail, again), nullptr);
            r.note = std::to_string(c.explained.pixels) + " pixels explained by " + c.explained.by;
        }
    }
    r.pass = c.result.verdict != Verdict::kFail;
    const std::string over = std::to_string(c.result.n_fail) + " pixels over " +
                             number("%.3g", c.thresholds.fail) + ", largest error " +
                             number("%.3g", c.result.max_error);
    r.note = r.note.empty() ? over : r.note + "; " + over;
    return r;
}

ToleranceTest z_test_of_runs(const BenchTolerance& t, const std::vector<Image>& runs) {
    ToleranceTest r;
    r.rms = rms_error(runs.at(0), t.reference.image, nullptr);
    const MeanVariance m = mean_and_variance(runs);
    const ZTestResult z = z_test(m.mean, m.variance, t.reference.image, t.variance, t.z);
    r.pass = z.pass();
    r.note = std::to_string(runs.size()) + " seeded runs; z-test " + (r.pass ? "PASS" : "FAIL") +
             ": " + std::to_string(z.failing_pixels) + " of " + std::to_string(z.pixels) +
             " pixels fail, global p " + number("%.3g", z.global_p);
    return r;
}

bool within_z_tolerance(const ToleranceTest& test, double stated_rms) {
    return test.pass && test.rms >= 0 && test.rms <= stated_rms;
}

}  // namespace cc
