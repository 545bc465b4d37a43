// The validated scene model: what a scene file says, in world space, after every check.
// Everything here was stated by the scene: an absent optional is a term the scene does not use.
// Coordinates are right-handed with +y up. Produced by scene_loader.h; read by the engine and
// the exporters, which never see JSON.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/vec3.h"
#include "image/image.h"
#include "scene/merl_table.h"

namespace cc {

// The newest format. Version 1 scenes (without transmission, Fresnel or interiors), version 2
// scenes (without an environment) and version 3 scenes (without light fields or measured
// materials) load unchanged.
inline constexpr int kSceneFormatVersion = 4;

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

// POV-Ray's spot profile (docs/povray-facts.md §4.2): cone radius and falloff in degrees, tightness
// exponent.
struct PovraySpotProfile {
    double radius_degrees = 0;
    double falloff_degrees = 0;
    double tightness = 0;
};
// Blender's spot profile (docs/cycles-facts.md §1.1, Cycles 3.4
// kernel/light/common.h spot_light_attenuation): with c = cos α from the axis,
// c0 = cos(spot_size/2), t = c − c0, w = (1 − c0)·blend:
//   f = 0 for c ≤ c0; f = c·smoothstep(t/w) (3x² − 2x³) for t < w; else f = c.
// The extra cos α is Cycles' own and part of the profile.
struct BlenderSpotProfile {
    double spot_size_degrees = 0;  // full cone angle, (0, 180]
    double blend = 0;              // [0, 1]
};
using SpotProfile = std::variant<PovraySpotProfile, BlenderSpotProfile>;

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
// the centre, visibility averaged with POV-Ray's hierarchical weights (docs/povray-facts.md §4.5).
struct GridAreaLight {
    Vec3 center, axis1, axis2;
    int n1 = 1, n2 = 1;
    Falloff falloff;
};

// A physical rectangle, one-sided Lambertian emitter: the parallelogram center ± axis1/2 ±
// axis2/2 (axes perpendicular), emitting towards normalize(axis1 × axis2). The light's intensity
// I is its lecture intensity seen face-on, so its radiance is L = π·I/A (docs/blender-mapping.md)
// and a far point on the normal gets I/d², like a point light. Sampled per shading point on a
// samples×samples stratified grid, each stratum jittered by a hash of (seed, point, stratum):
// deterministic, independent of threads and of the pixel order.
struct RectAreaLight {
    Vec3 center, axis1, axis2;
    int samples = 1;
    std::uint64_t seed = 0;
};

// Version 4. A light field's radiance table: relative radiance T ≥ 0 per cell of position (u, v)
// on the rectangle and of direction (θ, φ) in its frame, looked up with Closest interpolation
// (piecewise constant per cell). Entry index ((iv·nu + iu)·nθ + iθ)·nφ + iφ.
struct LightFieldTable {
    int u_cells = 1, v_cells = 1, theta_cells = 1, phi_cells = 1;  // nu, nv, nθ, nφ
    std::vector<Rgb> radiance;

    const Rgb& at(int iu, int iv, int itheta, int iphi) const {
        return radiance[((static_cast<std::size_t>(iv) * u_cells + iu) * theta_cells + itheta) *
                            phi_cells +
                        iphi];
    }
};

// Version 4. A one-sided rectangular emitter like RectAreaLight (the same rectangle, normal and
// sampling) whose radiance varies with position and direction:
//   L(u, v, θ, φ) = (π·I/A) ⊙ T(cell of u, v, θ, φ)
// with u, v ∈ [0, 1) from corner C − A1/2 − A2/2 along A1 and A2, θ ∈ [0, π/2] the angle of the
// emitted direction ω from n_l = normalize(A1 × A2), φ ∈ [0, 2π) its azimuth from A1 towards
// A2: φ = atan2(ω·Â2, ω·Â1). Cells are uniform in u, v, θ and φ (engine/lights/light_field.h has
// the rule). A constant table T ≡ 1 is the rect_area light of intensity I.
struct LightFieldLight {
    Vec3 center, axis1, axis2;
    int samples = 1;  // n×n strata per position cell
    std::uint64_t seed = 0;
    LightFieldTable table;
};

struct Light {
    std::string name;
    Rgb intensity;
    bool shadows = false;
    std::variant<PointLight, SpotLight, DirectionalLight, GridAreaLight, RectAreaLight,
                 LightFieldLight>
        kind;
};

// A light field's position cell c = b·nu + a (a along A1, b along A2) as a rect_area light: the
// sub-rectangle C_c = C + ((a + ½)/nu − ½)·A1 + ((b + ½)/nv − ½)·A2 with axes A1/nu and A2/nv,
// the light's samples and the seed seed + c·2³² (a scene's seeds are below 2³¹, so the cells'
// seeds stay apart when a harness adds a run number to the seed). Of intensity
// I_c = I·(1/(nu·nv)) its radiance π·I_c/(A/(nu·nv)) is the whole light's π·I/A.
inline RectAreaLight light_field_cell(const LightFieldLight& field, int cell) {
    const int nu = field.table.u_cells, nv = field.table.v_cells;
    const int a = cell % nu, b = cell / nu;
    const double u = (a + 0.5) / nu - 0.5, v = (b + 0.5) / nv - 0.5;
    return {field.center + field.axis1 * u + field.axis2 * v, field.axis1 / nu, field.axis2 / nv,
            field.samples, field.seed + (static_cast<std::uint64_t>(cell) << 32)};
}
inline Rgb light_field_cell_intensity(const Rgb& intensity, const LightFieldLight& field) {
    return intensity * (1.0 / (static_cast<double>(field.table.u_cells) * field.table.v_cells));
}

// True for the lights sampled per shading point (rect_area, light_field).
inline bool is_sampled_light(const Light& light) {
    return std::holds_alternative<RectAreaLight>(light.kind) ||
           std::holds_alternative<LightFieldLight>(light.kind);
}

enum class HighlightModel { kPhong, kBlinnPhong };

struct Highlight {
    HighlightModel model = HighlightModel::kPhong;
    Rgb weight;           // ρs
    double exponent = 0;  // n
    bool times_n_dot_l =
        false;  // the lecture's complete model multiplies by ⟨N·L⟩; POV-Ray does not
};

// Physically based glossy lobes (engine/microfacet.h, engine/ward.h). The term a light adds is
// weight ⊙ π·f_r(V, L)·⟨N·L⟩·I (docs/blender-mapping.md): in the lecture's units, π·f_r plays the
// role of ρd for Lambert (whose f_r is ρd/π).
enum class GlossyModel { kGgx, kBeckmann, kAshikhminShirley, kWard };

struct Glossy {
    GlossyModel model = GlossyModel::kGgx;
    Rgb weight;
    // Blender's roughness r when the scene gives one (isotropic, α = r², docs/cycles-facts.md
    // §1.2).
    std::optional<double> roughness;
    double alpha_x = 0, alpha_y = 0;  // α along the tangent frame's X and Y
    // World-space tangent T for anisotropic lobes: Y = normalize(N × T), X = Y × N (Cycles'
    // make_orthonormals_tangent). Absent for isotropic lobes.
    std::optional<Vec3> tangent;
};

// How a measured table is read between its entries (engine/measured.h has the formulas).
enum class MeasuredLookup {
    kNearest,    // MERL's reference lookup: the entry of the cell holding the query
    kTrilinear,  // trilinear in the cell's index coordinates, between its 8 corner entries
};

// As the scene format spells it.
inline const char* measured_lookup_name(MeasuredLookup lookup) {
    return lookup == MeasuredLookup::kNearest ? "nearest" : "trilinear";
}

// Version 4. A measured isotropic BRDF tabulated in MERL's layout (scene/merl_table.h). The term
// a light adds is weight ⊙ π·f_r(V, L)·⟨N·L⟩·I, f_r per channel from the table, as the glossy
// lobes; an unmeasured (negative) entry reads as f_r = 0.
struct Measured {
    std::filesystem::path file;  // as the scene names it, relative to the scene's folder
    std::shared_ptr<const MerlTable> table;  // shared: scene variants copy materials
    MeasuredLookup lookup = MeasuredLookup::kTrilinear;
    Rgb weight;
};

// POV-Ray's filter and transmit (docs/povray-facts.md §7): what lies behind the surface is
// seen through the factor color·filter + transmit per channel (filter tinted by the surface
// colour, transmit untinted); the surface's own ambient and diffuse terms are multiplied by
// att = 1 − filter − transmit, its highlight and mirror are not. Nothing is clamped.
struct Transmission {
    Rgb color;  // the surface colour P that filter tints by (POV-Ray's pigment rgb)
    double filter = 0;
    double transmit = 0;
    // POV-Ray's conserve_energy: the transmitted factor times min(1, 1 − reflectance) per
    // channel, where the material has a mirror or a Fresnel mirror.
    bool conserve_energy = false;
};

// POV-Ray's `reflection { min, max fresnel on }` (docs/povray-facts.md §9): the reflectance goes
// from `min` at normal incidence (F = 0) to `max` at F = 1 with the unpolarised dielectric
// Fresnel factor F of the relative index of refraction.
struct FresnelMirror {
    Rgb min, max;
};

struct Material {
    std::string name;
    std::optional<Rgb> ambient;  // ρa
    std::optional<Rgb> diffuse;  // ρd
    std::optional<Highlight> highlight;
    std::optional<Rgb> mirror;                    // ρm
    std::optional<Glossy> glossy = std::nullopt;  // aggregate initialisers may omit the rest
    std::optional<Transmission> transmission = std::nullopt;
    std::optional<FresnelMirror> fresnel_mirror = std::nullopt;  // exclusive with mirror
    // Version 3, with global illumination only: the radiance the surface emits from its side
    // facing the ray (Cycles' Emission shader).
    std::optional<Rgb> emission = std::nullopt;
    std::optional<Measured> measured = std::nullopt;  // version 4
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

// Where a mesh's triangles were read from (docs/scene-format.md §12.4).
enum class MeshSource { kInline, kObj, kGlb };

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<Vec3> normals;  // per vertex, unit length; empty for flat shading
    MeshSource source = MeshSource::kInline;
};

// POV-Ray's fade inside an interior (docs/povray-facts.md §11), for a path of length d inside it:
//   power ≥ 1000: exp(−(1 − color)·d/distance);  else color + (1 − color)/(1 + (d/distance)^power)
struct InteriorFade {
    double distance = 0;  // > 0
    double power = 0;     // > 0
    Rgb color;
};

// POV-Ray's `interior { ior fade_distance fade_power fade_color }`. An object without one has
// POV-Ray's default interior: index 1, no fade.
struct Interior {
    double ior = 1;
    std::optional<InteriorFade> fade;
};

struct Object {
    std::string name;
    int material = 0;  // index into Scene::materials
    std::variant<Sphere, Plane, TriangleMesh> shape;
    std::optional<Interior> interior = std::nullopt;
};

// How closely the engine must agree with a reference, and why (idiff semantics, see compare.h).
struct Tolerance {
    double fail_steps = 0;    // per-channel threshold, in steps of the reference's encoding
    double fail_percent = 0;  // % of pixels allowed over it
    double hard_fail = 0;     // no pixel may differ by more, as a fraction of the image's maximum
    std::string reason;
};

// The reference renderers a scene's format can name in meta.references.
inline constexpr std::array<std::string_view, 2> kReferenceRendererNames = {"povray", "blender"};

struct SceneMeta {
    std::string description;
    std::optional<Tolerance> tolerance;
    // The renderers whose references the engine is compared with (meta.references): each must
    // reproduce the scene exactly, and no other is asked. Required with a tolerance.
    std::vector<std::string> references;
    // Version 4. The scene's measured twin is compared with these references too, transitively
    // (harness/compare/measured_twin.h): each glossy lobe read from a MERL table the engine
    // tabulates from it, with this lookup, the tabulation bound explaining what it can.
    std::optional<MeasuredLookup> measured_twin;
    // Why the scene states a costlier sampling than the cheapest the bench finds within its
    // tolerance (docs/performance.md §8); empty when it states none. No effect on the image.
    std::string setting_reason;
};

// How an environment's direct light is estimated at a surface point, per sample: the map's
// importance sampling and the cosine-weighted BSDF direction, combined by the power heuristic
// (Cycles' world light with an importance map), or the BSDF direction alone (Cycles' world
// sampling NONE).
enum class EnvironmentSampling { kImportance, kBsdf };

// Version 3. An equirectangular map lighting the scene from infinitely far away, looked up as
// Cycles 3.4's Environment Texture with Closest interpolation (piecewise constant per texel,
// docs/cycles-facts.md §5.1): radiance strength·map(texel of R(−rotation)·d) from
// direction d, R the right-handed rotation about +y (engine/lights/environment.h has the formulas).
struct Environment {
    // Its name as a light: --inject-fault, --without-term and the report's attribution name it
    // so; no light of a scene with an environment takes it (docs/scene-format.md §8b).
    static constexpr std::string_view kLightName = "environment";

    std::filesystem::path file;  // as the scene names it, relative to the scene's folder
    Image map;                   // linear RGB, width = 2·height, row 0 at the top of the file
    double strength = 1;
    double rotation_degrees = 0;
    bool visible_to_camera = true;  // camera rays that miss see the map; else `background`
    EnvironmentSampling sampling = EnvironmentSampling::kImportance;
    int samples = 1;  // directions per strategy per shading point
    std::uint64_t seed = 0;
};

// Version 3. Path tracing instead of the local model (engine/path_tracer.h): `samples` paths per
// camera ray, each with next-event estimation at its first bounces + 1 hits, as Cycles'
// max_bounces = bounces (docs/cycles-facts.md §2.2), without Russian roulette.
struct GlobalIllumination {
    int bounces = 0;
    int samples = 1;
    std::uint64_t seed = 0;
};

struct Scene {
    std::filesystem::path source;  // the file it was read from
    std::string source_sha256;     // hash of the file's bytes
    SceneMeta meta;
    ImageSettings image;
    Camera camera;
    std::optional<Rgb> ambient_light;  // Ia
    std::optional<Rgb> background;     // colour of rays that hit nothing; black when absent
    std::optional<Environment> environment;
    std::optional<GlobalIllumination> global_illumination;
    int max_trace_level = 1;  // POV-Ray semantics: the primary ray is level 1
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Object> objects;
};

// True when a material transmits or has a Fresnel mirror: the scene then renders with the
// transparency integrator (engine/transparency.h), every other scene with the opaque one.
inline bool uses_transparency(const Scene& scene) {
    for (const Material& m : scene.materials) {
        if (m.transmission || m.fresnel_mirror) return true;
    }
    return false;
}

}  // namespace cc
