#include "harness/compare/scene_check.h"

#include <stdexcept>

namespace cc {

CompareThresholds thresholds_for(const Tolerance& tolerance, const Reference& reference) {
    if (!reference.provenance.contains("encoding_step")) {
        throw std::runtime_error("reference provenance has no encoding_step");
    }
    const double step = reference.provenance["encoding_step"].get<double>();
    CompareThresholds t;
    t.fail = tolerance.fail_steps * step;
    t.fail_percent = tolerance.fail_percent;
    t.hard_fail = tolerance.hard_fail * max_value(reference.image);
    t.warn = t.fail / 2;
    t.warn_percent = tolerance.fail_percent;
    return t;
}

DifferenceBound known_bound(const Scene& scene, const std::string& renderer,
                            const RenderOptions& engine) {
    if (renderer != "povray") return {};
    return [&scene, engine] {
        return ComputedBound{shadow_cache_bound(scene, engine), false, "the shadow-cache bound"};
    };
}

SceneCheck check_against(const Scene& scene, const Image& engine, const Reference& reference,
                         const DifferenceBound& bound) {
    if (!scene.meta.tolerance) {
        throw std::runtime_error(scene.source.string() +
                                 ": the scene states no meta.tolerance to compare under");
    }
    if (engine.width != reference.image.width || engine.height != reference.image.height) {
        throw std::runtime_error(
            scene.source.string() + ": the reference is " + std::to_string(reference.image.width) +
            "x" + std::to_string(reference.image.height) + ", the scene " +
            std::to_string(engine.width) + "x" + std::to_string(engine.height) + "; regenerate it");
    }
    SceneCheck c;
    c.thresholds = thresholds_for(*scene.meta.tolerance, reference);
    c.result = compare_images(engine, reference.image, c.thresholds);
    if (c.result.n_fail > 0 && bound) {
        const Image excused =
            excuse_explained(engine, reference.image, bound(), c.thresholds.fail, c.explained);
        if (c.explained.pixels > 0) c.result = compare_images(engine, excused, c.thresholds);
    }
    c.reference_max = max_value(reference.image);
    c.encoding_step = reference.provenance["encoding_step"].get<double>();
    return c;
}

}  // namespace cc
