#include "engine/transparency.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "engine/shading.h"
#include "scene/scene_error.h"

namespace cc {

WhittedTracer::WhittedTracer(const Scene& scene, const EmbreeScene& geometry,
                             const RenderOptions& options)
    : scene_(scene),
      geometry_(geometry),
      terms_(options.terms),
      lighting_(options.terms, options.fault) {
    for (ActiveLight& light : active_lights(scene, options.lights)) {
        const Light& l = *light.light;
        if (light.sampled() || !light.shadow_samples().empty()) {
            throw std::invalid_argument("light '" + l.name +
                                        "': area lights are not modelled with transparency");
        }
        lights_.push_back(std::move(light));
    }
    if (scene.ambient_light && (terms_ & kTermAmbient)) ambient_light_ = *scene.ambient_light;
    if (terms_ & kTermBackground) background_ = scene.background.value_or(Rgb{});
    for (Material m : scene.materials) {
        if (m.transmission) {
            const double att = opacity(*m.transmission);
            if (m.ambient) m.ambient = *m.ambient * att;
            if (m.diffuse) m.diffuse = *m.diffuse * att;
        }
        lit_.push_back(std::move(m));
    }
}

double WhittedTracer::ior(int object) const {
    const auto& interior = scene_.objects[object].interior;
    return interior ? interior->ior : 1.0;
}

const std::optional<InteriorFade>& WhittedTracer::fade(int object) const {
    static const std::optional<InteriorFade> kNone;
    const auto& interior = scene_.objects[object].interior;
    return interior ? interior->fade : kNone;
}

std::optional<Rgb> WhittedTracer::reflectance(const Material& m, const InteriorList& inside,
                                              int object, double c) const {
    // Constant, or Fresnel of the relative index (docs/povray-facts.md §9).
    if (!m.fresnel_mirror) return m.mirror;
    const double n = fresnel_relative_ior(inside, object, [&](int o) { return ior(o); });
    return fresnel_reflectance(*m.fresnel_mirror, n, c);
}

Rgb WhittedTracer::trace_primary(const Ray& ray, RayCounts& counts) const {
    InteriorList inside;
    camera_interiors(ray.origin, inside);
    // This sample's rays on their own, held to the budget as they are traced.
    RayCounts sample;
    const Rgb c = trace(ray, 0, false, inside, sample, 0);
    counts += sample;
    return c;
}

void WhittedTracer::camera_interiors(const Vec3& origin, InteriorList& inside) const {
    // In scene order (tracepixel.cpp InitRayContainerState).
    inside.clear();
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
        if (inside_object(scene_.objects[i], origin)) inside.push_back(static_cast<int>(i));
    }
}

void WhittedTracer::require_within_budget(const RayCounts& sample) const {
    if (within_budget(sample)) return;
    throw SceneError(scene_.source.string(), "/max_trace_level",
                     "one camera sample traced more than " +
                         std::to_string(kMaxRaysPerCameraSample) + " rays (max_trace_level " +
                         std::to_string(scene_.max_trace_level) +
                         "; a surface that reflects and transmits doubles the rays at every "
                         "level, and a shadow ray restarts at every transparent surface it "
                         "crosses), expected at most that (docs/scene-format.md, \"Cost "
                         "bound\")");
}

Rgb WhittedTracer::trace(const Ray& ray, int level, bool continued, const InteriorList& inside,
                         RayCounts& counts, int depth) const {
    if (level >= scene_.max_trace_level) return {};
    require_within_budget(counts);
    if (depth > kMaxRayDepth) {
        // A continued ray (between surfaces of equal index) keeps its level: the nesting of
        // rays, and the stack it takes, is bounded here rather than by max_trace_level.
        throw SceneError(scene_.source.string(), "/max_trace_level",
                         "one camera sample's rays nested more than " +
                             std::to_string(kMaxRayDepth) +
                             " deep (a ray between surfaces of equal index of refraction "
                             "continues at its trace level), expected at most that "
                             "(docs/scene-format.md, \"Cost bound\")");
    }
    const auto hit = geometry_.intersect(ray, kMinHitDistance, kMaxDistance);
    if (!hit) return background_;
    return shade(*hit, ray.direction, continued ? level : level + 1, inside, counts, depth);
}

Rgb WhittedTracer::filtered_light(Rgb light, const Vec3& p, const Vec3& L, double distance,
                                  const InteriorList& inside, RayCounts& counts) const {
    // Straight to the light, never refracted; every crossing with ε < t < remaining − ε
    // counts, and the ray restarts at each hit (docs/povray-facts.md §10,
    // TracePointLightShadowRay). An opaque
    // object stops the light; a transparent one multiplies it by filCol, and by its fade when
    // the ray is inside its interior (depth: the distance from the previous hit). The list
    // starts as the shaded ray's and toggles at every hit while the light is not black in all
    // channels (ComputeShadowMedia).
    // The list is the shaded ray's until a crossing changes it, then a copy of its own: a
    // shadow ray that meets no transparent surface copies nothing.
    std::optional<InteriorList> own;
    Vec3 o = p;
    double remaining = distance;
    while (true) {
        ++counts.shadow;
        require_within_budget(counts);
        const RayInterval range = shadow_interval(o, remaining);
        if (!(range.t_min < range.t_max)) return light;
        const auto hit = geometry_.intersect({o, L}, range.t_min, range.t_max);
        if (!hit) return light;
        const Material& m = scene_.materials[scene_.objects[hit->object].material];
        if (!m.transmission) return {};
        Rgb k = filter_colour(*m.transmission);
        const auto& f = fade(hit->object);
        const bool in_it = contains(own ? *own : inside, hit->object);
        if (f && in_it) k = k * fade_factor(*f, hit->t);
        light = light * k;
        if (!(light.r < 1e-10 && light.g < 1e-10 && light.b < 1e-10)) {
            if (!own) own = inside;
            if (in_it) {
                own->erase(std::find(own->begin(), own->end(), hit->object));
            } else {
                own->push_back(hit->object);
            }
        }
        o = hit->point;
        remaining -= hit->t;
    }
}

Rgb WhittedTracer::shade(const SurfaceHit& hit, const Vec3& D, int level,
                         const InteriorList& inside, RayCounts& counts, int depth) const {
    const int object = hit.object;
    const Material& m = scene_.materials[scene_.objects[object].material];
    const Material& lit = lit_[scene_.objects[object].material];
    // The normal facing the viewer: POV-Ray flips it when N·D > 0.
    const Vec3 N = dot(hit.normal, D) > 0 ? -hit.normal : hit.normal;
    const Vec3& p = hit.point;
    const double c = -dot(D, N);
    Rgb color;
    if (lit.ambient && ambient_light_) color += *lit.ambient * *ambient_light_;  // att·ρa·Ia
    if (m.diffuse || m.highlight || m.glossy || m.measured) {
        for (const ActiveLight& light : lights_) {
            const auto a = light.arrival(p);
            if (!a) continue;
            color +=
                lighting_.arrival_light(lit, *light.light, N, D, *a, [&](const LightArrival& s) {
                    return filtered_light(s.intensity, p, s.to_light, s.distance, inside, counts);
                });
        }
    }
    const std::optional<Rgb> refl = reflectance(m, inside, object, c);
    const Vec3 mirrored = normalize(D - N * (2 * dot(D, N)));
    bool total_internal_reflection = false;
    if (m.transmission) {
        const Rgb fil = transmitted_filter(*m.transmission, refl);
        if (spawns_transmitted(fil)) {
            const Passage pass = pass_surface(inside, object, [&](int o) { return ior(o); });
            Rgb seen;
            ++counts.transmitted;
            if (is_continuation(pass.eta)) {
                seen = trace({p, D}, level, true, pass.after, counts, depth + 1);
            } else if (const auto T = refract(D, N, pass.eta)) {
                seen = trace({p, *T}, level, false, pass.after, counts, depth + 1);
            } else {
                // Total internal reflection: the mirror ray with the incoming ray's interiors,
                // added without filCol; the surface's reflection is then skipped
                // (docs/povray-facts.md §8.3).
                total_internal_reflection = true;
                seen = trace({p, mirrored}, level, false, inside, counts, depth + 1);
            }
            // Fade only where the ray leaves the object's own interior, over this segment
            // (docs/povray-facts.md §11).
            const auto& f = fade(object);
            if (f && contains(inside, object)) seen = seen * fade_factor(*f, hit.t);
            color += total_internal_reflection ? seen : fil * seen;
        }
    }
    if (!total_internal_reflection && refl && !refl->is_black() && (terms_ & kTermMirror)) {
        // ρm·I(R), R = D − 2(D·N)N from the hit point (docs/povray-facts.md §3.4,
        // ComputeReflection).
        ++counts.reflection;
        color += *refl * trace({p, mirrored}, level, false, inside, counts, depth + 1);
    }
    return color;
}

}  // namespace cc
