// Converts a scene into data for Blender 3.4 Cycles (docs/cycles-facts.md), read by
// the one fixed script exporters/blender/render_scene.py: no scene string ever becomes Python
// code. The data is JSON in Blender's frame (+z up: (x, y, z) → (x, −z, y)) and units
// (docs/blender-mapping.md):
//   point and spot power P = 4π²·I, sun strength π·E, rectangle power 4π·I (radiance π·I/A);
//   a light field constant over direction in each position cell → one rectangle per cell
//   (scene.h light_field_cell) of intensity I_c ⊙ T_c;
//   Lambert ρd → Diffuse BSDF ρd; glossy lobe weight w → Glossy / Anisotropic BSDF colour w
//   (the engine's π·f_r·cos θi·I/d² is then Cycles' pixel exactly); mirror ρm → Sharp glossy;
//   the environment → the world: Texture Coordinate (Generated) → Mapping (POINT, rotation z =
//   −γ) → Environment Texture (Closest, Linear colour space) → Background (strength)
//   (docs/cycles-facts.md §5; the engine looks up R_y(−γ)·d, i.e. R_z(−γ)·d_b
//   in Blender's frame, and Mapping rotation α looks up R_z(α)·d_b).
// What Cycles cannot reproduce exactly is refused with UnsupportedFeature naming the feature.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "exporters/unsupported_feature.h"
#include "scene/scene.h"

namespace cc {

inline constexpr const char* kBlenderExporterVersion = "1";

// Right-handed +y up → Blender's right-handed +z up (a rotation by +90° about x).
Vec3 to_blender(const Vec3& v);

// Blender light energy for the engine's intensity scale s (the largest channel of I):
// POINT and SPOT 4π²·s, SUN π·s, AREA 4π·s.
double blender_point_power(double intensity);
double blender_sun_strength(double irradiance);
double blender_area_power(double intensity);

// True when a light field's radiance table differs between two directions of one position cell.
bool varies_with_direction(const LightFieldTable& table);

// The Cycles lamps a light is exported as: one, or for a light field (constant over direction in
// each position cell) one AREA lamp per position cell whose radiance is not black, in cell order.
std::size_t blender_lamps(const Light& light);

// True when the scene has a sampled light (rect_area, light_field, or an environment): its
// reference needs many samples.
bool has_sampled_lights(const Scene& scene);

// Cycles' pixel filter. The references sample pixel centres (BLACKMAN_HARRIS of width 0.01,
// docs/cycles-facts.md §2.4); a BOX of width 1 averages each sample over the pixel, which is the
// engine's supersampling in the limit: Cycles' own anti-aliasing, for the bench.
enum class BlenderPixelFilter { kBlackmanHarris, kBox };

struct BlenderExportOptions {
    int samples = 1;  // Cycles samples per pixel (1 for delta lights: docs/cycles-facts.md §2.1)
    int seed = 0;
    BlenderPixelFilter filter = BlenderPixelFilter::kBlackmanHarris;
    double filter_width = 0.01;  // pixels
    // The name under which the environment's map is written into Blender's job folder: a plain
    // file name, never the scene's path (the script opens only files of its current folder).
    std::string environment_file = "environment.exr";
};

// The whole scene as data (every light; the script renders one light per run, chosen by index,
// or the environment alone as the light "world", a world job).
nlohmann::json export_blender(const Scene& scene, const BlenderExportOptions& options = {});

}  // namespace cc
