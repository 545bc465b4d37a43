#include "harness/attribution/variants.h"

#include <algorithm>

#include "engine/integrator.h"  // kTerm*

namespace cc {
namespace {

// Each keeps one part of the image.
Scene only_light(const Scene& s, std::size_t light) {
    Scene v = s;
    v.lights = {s.lights[light]};
    v.ambient_light.reset();
    v.background.reset();
    v.environment.reset();
    for (auto& m : v.materials) m.ambient.reset();
    return v;
}

Scene only_ambient(const Scene& s, bool keep_mirror) {
    Scene v = s;
    v.lights.clear();
    v.background.reset();
    v.environment.reset();
    for (auto& m : v.materials) {
        m.diffuse.reset();
        m.highlight.reset();
        m.glossy.reset();
        m.measured.reset();
        if (!keep_mirror) m.mirror.reset();
    }
    return v;
}

Scene only_background(const Scene& s, bool keep_mirror) {
    Scene v = only_ambient(s, keep_mirror);
    v.ambient_light.reset();
    for (auto& m : v.materials) m.ambient.reset();
    v.background = s.background;
    return v;
}

Scene only_environment(const Scene& s) {
    Scene v = s;
    v.lights.clear();
    v.ambient_light.reset();
    v.background.reset();
    for (auto& m : v.materials) m.ambient.reset();
    return v;
}

Scene without_mirrors(const Scene& s) {
    Scene v = s;
    for (auto& m : v.materials) {
        m.mirror.reset();
        m.fresnel_mirror.reset();
    }
    return v;
}

Scene without_transmission(const Scene& s) {
    Scene v = s;
    for (auto& m : v.materials) m.transmission.reset();
    return v;
}

Scene only_term(const Scene& s, unsigned term) {
    Scene v = without_mirrors(without_transmission(s));
    v.background.reset();
    for (auto& m : v.materials) {
        if (!(term & kTermAmbient)) m.ambient.reset();
        if (!(term & kTermDiffuse)) m.diffuse.reset();
        if (!(term & kTermGlossy)) {
            m.highlight.reset();
            m.glossy.reset();
            m.measured.reset();
        }
    }
    if (!(term & kTermAmbient)) v.ambient_light.reset();
    return v;
}

bool any(const Scene& s, auto member) {
    return std::any_of(s.materials.begin(), s.materials.end(),
                       [&](const Material& m) { return (m.*member).has_value(); });
}

}  // namespace

AttributionVariants attribution_variants(const Scene& scene, const Reproducible& reproducible) {
    AttributionVariants v;
    auto& parts = v.parts;
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        parts.push_back({true, "light '" + scene.lights[l].name + "'", only_light(scene, l)});
    }
    if (scene.ambient_light && any(scene, &Material::ambient)) {
        parts.push_back({true, "ambient", only_ambient(scene, true)});
        parts.push_back({false, "ambient", only_term(scene, kTermAmbient)});
    }
    if (scene.background) {
        parts.push_back({true, "background", only_background(scene, true)});
        parts.push_back({false, "background", only_background(scene, false)});
    }
    if (scene.environment) parts.push_back({true, "the environment", only_environment(scene)});
    if (any(scene, &Material::diffuse)) {
        parts.push_back({false, "diffuse", only_term(scene, kTermDiffuse)});
    }
    if (any(scene, &Material::highlight) || any(scene, &Material::glossy) ||
        any(scene, &Material::measured)) {
        parts.push_back({false, "highlight", only_term(scene, kTermGlossy)});
    }
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        Scene toggled = parts[l].variant;
        toggled.lights[0].shadows = !toggled.lights[0].shadows;
        if (!reproducible || reproducible(toggled)) v.shadows.push_back({l, std::move(toggled)});
    }
    v.mirrors = any(scene, &Material::mirror) || any(scene, &Material::fresnel_mirror);
    v.transmission = any(scene, &Material::transmission);
    if (v.mirrors || v.transmission) v.full = scene;
    if (v.transmission) v.opaque = without_transmission(scene);
    if (v.mirrors) v.opaque_without_mirrors = without_mirrors(without_transmission(scene));
    return v;
}

std::vector<const Scene*> variant_scenes(const AttributionVariants& v) {
    std::vector<const Scene*> out;
    for (const auto& p : v.parts) out.push_back(&p.variant);
    for (const auto& t : v.shadows) out.push_back(&t.variant);
    for (const auto* s : {&v.full, &v.opaque, &v.opaque_without_mirrors}) {
        if (*s) out.push_back(&**s);
    }
    return out;
}

}  // namespace cc
