// The validated scene model: what a scene file says, in world space, after every check.
// Everything here was stated by the scene: an absent optional is a term the scene does not use.
// Coordinates are right-handed with +y up. Produced by scene_loader.h; read by the engine and
// the exporters, which never see JSON.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/vec3.h"

namespace cc {

inline constexpr int kSceneFormatVersion = 1;

struct ImageSettings {
    int width = 0;
    int height = 0;
    // N: an N×N grid of rays per pixel at sub-pixel centres (k+0.5)/N, equal weights.
    int supersampling = 1;
};

struct PerspectiveCamera {
    Vec3 position, look_at, up;
    double fov_degrees = 0;  // horizontal field of view
};

struct OrthographicCamera {
    Vec3 position, look_at, up;
    double view_width = 0;  // world units across the image; height follows the aspect ratio
};

using Camera = std::variant<PerspectiveCamera, OrthographicCamera>;

// Distance falloff of a positional light.
struct NoFalloff {};
struct InverseSquareFalloff {};  // the lecture's quadratic model: I / d²
struct PovrayFade {              // POV-Ray: 2 / (1 + (d / distance)^power)
    double distance = 0;
    double power = 0;
};
using Falloff = std::variant<NoFalloff, InverseSquareFalloff, PovrayFade>;

// POV-Ray's spot profile (conventions §3): cone radius and falloff in degrees, tightness exponent.
struct PovraySpotProfile {
    double radius_degrees = 0;
    double falloff_degrees = 0;
    double tightness = 0;
};
using SpotProfile = std::variant<PovraySpotProfile>;

struct PointLight {
    Vec3 position;
    Falloff falloff;
};

struct SpotLight {
    Vec3 position;
    Vec3 point_at;
    Falloff falloff;
    SpotProfile profile;
};

struct DirectionalLight {
    Vec3 direction;  // unit vector along which light travels (from the light into the scene)
};

// POV-Ray's grid area light: n1×n2 sub-lights spanning the axes corners included, shading from
// the centre, visibility averaged with POV-Ray's hierarchical weights (conventions §3).
struct GridAreaLight {
    Vec3 center, axis1, axis2;
    int n1 = 1, n2 = 1;
    Falloff falloff;
};

struct Light {
    std::string name;
    Rgb intensity;
    bool shadows = false;
    std::variant<PointLight, SpotLight, DirectionalLight, GridAreaLight> kind;
};

enum class HighlightModel { kPhong, kBlinnPhong };

struct Highlight {
    HighlightModel model = HighlightModel::kPhong;
    Rgb weight;           // ρs
    double exponent = 0;  // n
    bool times_n_dot_l =
        false;  // the lecture's complete model multiplies by ⟨N·L⟩; POV-Ray does not
};

struct Material {
    std::string name;
    std::optional<Rgb> ambient;  // ρa
    std::optional<Rgb> diffuse;  // ρd
    std::optional<Highlight> highlight;
    std::optional<Rgb> mirror;  // ρm
};

struct Sphere {
    Vec3 center;
    double radius = 0;
};

// The set of points p with dot(normal, p) = offset; normal is unit length.
struct Plane {
    Vec3 normal;
    double offset = 0;
};

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<Vec3> normals;  // per vertex, unit length; empty for flat shading
};

struct Object {
    std::string name;
    int material = 0;  // index into Scene::materials
    std::variant<Sphere, Plane, TriangleMesh> shape;
};

// How closely the engine must agree with a reference, and why (idiff semantics, see compare.h).
struct Tolerance {
    double fail_steps = 0;    // per-channel threshold, in steps of the reference's encoding
    double fail_percent = 0;  // % of pixels allowed over it
    double hard_fail = 0;     // no pixel may differ by more, as a fraction of the image's maximum
    std::string reason;
};

struct SceneMeta {
    std::string description;
    std::optional<Tolerance> tolerance;
};

struct Scene {
    std::filesystem::path source;  // the file it was read from
    std::string source_sha256;     // hash of the file's bytes
    SceneMeta meta;
    ImageSettings image;
    Camera camera;
    std::optional<Rgb> ambient_light;  // Ia
    std::optional<Rgb> background;     // colour of rays that hit nothing; black when absent
    int max_trace_level = 1;           // POV-Ray semantics: the primary ray is level 1
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Object> objects;
};

}  // namespace cc
