#include "scene/ray_budget.h"

#include <cstdio>
#include <type_traits>
#include <variant>

#include "scene/scene_error.h"

namespace cc {
namespace {

double shadow_samples(const Light& light) {
    return std::visit(
        [](const auto& k) -> double {
            using K = std::decay_t<decltype(k)>;
            if constexpr (std::is_same_v<K, GridAreaLight>) {
                return static_cast<double>(k.n1) * k.n2;
            } else if constexpr (std::is_same_v<K, RectAreaLight>) {
                return static_cast<double>(k.samples) * k.samples;
            } else if constexpr (std::is_same_v<K, LightFieldLight>) {
                return static_cast<double>(k.table.u_cells) * k.table.v_cells * k.samples *
                       k.samples;
            } else {
                return 1;
            }
        },
        light.kind);
}

bool reflects_or_transmits(const Scene& scene) {
    for (const Material& m : scene.materials) {
        if (m.mirror || m.fresnel_mirror || m.transmission) return true;
    }
    return false;
}

std::string format_count(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

}  // namespace

RayEstimate estimate_rays(const Scene& scene, int supersampling) {
    RayEstimate e;
    for (const Light& light : scene.lights) e.per_shading_point += shadow_samples(light);
    if (scene.environment) e.per_shading_point += 2.0 * scene.environment->samples;
    if (const auto& gi = scene.global_illumination) {
        e.per_camera_sample =
            static_cast<double>(gi->samples) * (gi->bounces + 1) * (1 + e.per_shading_point);
    } else {
        const double levels = reflects_or_transmits(scene) ? scene.max_trace_level : 1;
        e.per_camera_sample = levels * (1 + e.per_shading_point);
    }
    const double samples =
        static_cast<double>(scene.image.width) * scene.image.height * supersampling * supersampling;
    e.total = samples * e.per_camera_sample;
    return e;
}

void require_within_ray_budget(const Scene& scene, int supersampling) {
    const RayEstimate e = estimate_rays(scene, supersampling);
    if (e.total <= kMaxEstimatedRays) return;
    throw SceneError(
        scene.source.string(), "/image",
        "a render of about " + format_count(e.total) + " rays (" +
            std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
            " pixels x " + std::to_string(supersampling * supersampling) + " samples x " +
            format_count(e.per_camera_sample) + " rays per sample, of which " +
            format_count(e.per_shading_point) +
            " light samples per shading point), expected at most " +
            format_count(kMaxEstimatedRays) + " (docs/scene-format.md, \"Cost bound\")");
}

}  // namespace cc
