// Writes a scene as an equivalent POV-Ray 3.7 scene (docs/povray-mapping.md), or refuses with
// a message naming the feature and the object it cannot reproduce exactly.
//
// Equivalence rules:
// - `#version 3.7;` first and `assumed_gamma 1.0`: colours are linear, as written.
// - Every finish term is written, so none of POV-Ray's defaults (ambient 0.1, diffuse 0.6, …)
//   applies; `ambient_light`, `background`, `max_trace_level` and `adc_bailout 0` are explicit.
// - Right-handed +y-up coordinates become POV-Ray's left-handed ones by z → −z.
// - Pigment P = ρd with `diffuse 1` and `ambient ρa/ρd` (POV-Ray multiplies ambient and diffuse
//   by the pigment, highlights not).
// - Inverse-square falloff has no POV-Ray equivalent: it is approximated by a fade and the
//   relative error bound over the scene's distances is returned (see PovrayExport).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "exporters/unsupported_feature.h"
#include "scene/scene.h"

namespace cc {

inline constexpr const char* kPovrayExporterVersion = "1";

struct PovrayExportOptions {
    // Every light intensity, the ambient light and the background are multiplied by this. The
    // model is linear in them, so the image scales exactly; used to bring bright images into
    // the range of a 16-bit PNG.
    double light_scale = 1.0;
};

struct Approximation {
    std::string what;       // which feature is approximated, and how
    double relative_bound;  // bound on |POV-Ray − model| / model for every lit point
};

struct PovrayExport {
    std::string text;
    std::vector<Approximation> approximations;
};

PovrayExport export_povray(const Scene& scene, const PovrayExportOptions& options = {});

}  // namespace cc
