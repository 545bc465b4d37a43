// The variant scenes of error attribution (harness/attribution/attribution.h): each keeps one part
// of the image and is a valid scene of the same model, rendered by the renderer under test and by
// the reference renderer alike.
//
//   by light: each light alone (shadows as stated); the ambient, the background and the
//     environment alone, where used;
//   by term: the ambient, diffuse, highlight and background terms alone, of the scene without
//     its mirrors (mirror, fresnel_mirror) and without its transmission;
//   shadows: each light alone with its `shadows` flipped, where the reference renderer can
//     reproduce that variant;
//   mirror: what the mirrors add, (the scene without transmission) − (that without its mirrors);
//   transmission: what transmission adds, the scene − the scene without transmission.
// The terms, the mirror and the transmission add up to the whole image, as the lights do.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace cc {

struct AttributionPart {
    bool by_light = false;
    std::string name;  // "light 'key'", "ambient", "background", "the environment", "diffuse", …
    Scene variant;
};

// Light `light`'s variant with its shadows flipped: parts[part] with the opposite `shadows`.
struct ShadowToggle {
    std::size_t part = 0;
    Scene variant;
};

struct AttributionVariants {
    std::vector<AttributionPart> parts;
    std::vector<ShadowToggle> shadows;
    bool mirrors = false, transmission = false;
    std::optional<Scene> full;                    // with mirrors or transmission: the scene
    std::optional<Scene> opaque;                  // with transmission: the scene without it
    std::optional<Scene> opaque_without_mirrors;  // with mirrors: opaque (or the scene) without
};

// Whether the reference renderer reproduces a variant exactly (its kind's require_exact); a
// shadow toggle it cannot reproduce is left out. Empty: every one.
using Reproducible = std::function<bool(const Scene&)>;

AttributionVariants attribution_variants(const Scene& scene, const Reproducible& reproducible = {});

// Every variant scene, in the order they are rendered: the parts, the shadow toggles, then full,
// opaque and opaque_without_mirrors where present.
std::vector<const Scene*> variant_scenes(const AttributionVariants& variants);

}  // namespace cc
