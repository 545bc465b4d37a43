#include "harness/coverage/probe.h"

#include <map>
#include <optional>
#include <vector>

#include "core/atomic_file.h"
#include "exporters/unsupported_feature.h"
#include "harness/references/reference_renderer.h"
#include "image/image_io.h"
#include "scene/glb_mesh.h"
#include "scene/merl_table.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"

namespace cc {
// Named, not anonymous: a unity build may join this file with others of the same helpers.
namespace coverage_probe {

using json = nlohmann::json;
using F = Feature;

const json kGrey = {0.3, 0.3, 0.3};
const json kUp = {0, 1, 0};

// A closed tetrahedron around the subject's centre, outward faces.
const json kTetraPositions = {{0, 0.5, 0}, {-0.5, -0.3, 0.3}, {0.5, -0.3, 0.3}, {0, -0.3, -0.5}};
const json kTetraTriangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};

constexpr const char* kObjText =
    "v 0 0.5 0\nv -0.5 -0.3 0.3\nv 0.5 -0.3 0.3\nv 0 -0.3 -0.5\n"
    "f 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";

json base_scene() {
    return {
        {"crosscheck_scene", 4},
        {"image", {{"width", 8}, {"height", 6}}},
        {"camera",
         {{"type", "perspective"},
          {"position", {0, 1, 6}},
          {"look_at", {0, 0, 0}},
          {"up", kUp},
          {"fov_degrees", 50}}},
        {"lights",
         {{{"name", "key"},
           {"type", "point"},
           {"position", {3, 4, 3}},
           {"intensity", {1, 1, 1}},
           {"falloff", {{"type", "inverse_square"}}},
           {"shadows", true}}}},
        {"materials",
         {{"subject", {{"diffuse", {0.5, 0.5, 0.5}}}}, {"other", {{"diffuse", {0.5, 0.5, 0.5}}}}}},
        {"objects",
         {{{"name", "subject"},
           {"type", "sphere"},
           {"center", {0, 0, 0}},
           {"radius", 0.5},
           {"material", "subject"}},
          {{"name", "other"},
           {"type", "sphere"},
           {"center", {1.5, 0, -1}},
           {"radius", 0.5},
           {"material", "other"}}}}};
}

json& subject(json& s) {
    return s["objects"][0];
}

json& subject_material(json& s) {
    return s["materials"]["subject"];
}

void set_shape(json& s, const json& shape) {
    json& o = subject(s);
    for (const char* k : {"center", "radius"}) o.erase(k);
    for (const auto& [k, v] : shape.items()) o[k] = v;
}

void add_light(json& s, json light) {
    light["intensity"] = {1, 1, 1};
    if (!light.contains("shadows")) light["shadows"] = true;
    s["lights"].push_back(std::move(light));
}

json spot(const json& profile) {
    return {{"name", "spot"},
            {"type", "spot"},
            {"position", {0, 4, 0}},
            {"point_at", {0, 0, 0}},
            {"falloff", {{"type", "inverse_square"}}},
            {"profile", profile}};
}

json rectangle(const char* name, const char* type) {
    return {{"name", name},       {"type", type},        {"center", {0, 3, 0}},
            {"axis1", {1, 0, 0}}, {"axis2", {0, 0, -1}}, {"samples", 2},
            {"seed", 1}};
}

json light_field(bool directional) {
    json l = rectangle("field", "light_field");
    l["interpolation"] = "closest";
    l["table"] = {{"u_cells", 1},
                  {"v_cells", 1},
                  {"theta_cells", directional ? 2 : 1},
                  {"phi_cells", 1},
                  {"radiance", directional ? json{{1, 1, 1}, {0.5, 0.5, 0.5}} : json{{1, 1, 1}}}};
    return l;
}

void set_environment(json& s, const char* sampling, bool visible) {
    s["environment"] = {{"file", "maps/probe.exr"},
                        {"strength", 1},
                        {"rotation_degrees", 0},
                        {"interpolation", "closest"},
                        {"visible_to_camera", visible},
                        {"sampling", sampling},
                        {"samples", 1},
                        {"seed", 1}};
}

void set_gi(json& s) {
    s["global_illumination"] = {{"bounces", 1}, {"samples", 1}, {"seed", 1}};
}

void set_highlight(json& s, const char* model, bool times_n_dot_l) {
    subject_material(s)["highlight"] = {
        {"model", model}, {"weight", kGrey}, {"exponent", 20}, {"times_n_dot_l", times_n_dot_l}};
}

void set_glossy(json& s, const char* model) {
    subject_material(s)["glossy"] = {{"model", model}, {"weight", kGrey}, {"roughness", 0.4}};
}

void set_glossy_alphas(json& s, const char* model, double ax, double ay) {
    subject_material(s)["glossy"] = {{"model", model},
                                     {"weight", kGrey},
                                     {"alpha_x", ax},
                                     {"alpha_y", ay},
                                     {"tangent", {1, 0, 0}}};
}

void set_measured(json& s, const char* lookup) {
    subject_material(s)["measured"] = {
        {"file", "probe.binary"}, {"lookup", lookup}, {"weight", kGrey}};
}

// The subject transmits (POV-Ray's pigment: the diffuse colour a multiple of the transmission
// colour), inside an interior of index 1 unless a feature sets one.
void set_transmission(json& s, double filter, double transmit, bool conserve_energy) {
    json& m = subject_material(s);
    m["transmission"] = {{"color", {1, 1, 1}},
                         {"filter", filter},
                         {"transmit", transmit},
                         {"conserve_energy", conserve_energy}};
    if (!subject(s).contains("interior")) subject(s)["interior"] = {{"ior", 1}};
    s["max_trace_level"] = 4;
}

void set_transparent(json& s) {
    if (!subject_material(s).contains("transmission") &&
        !subject_material(s).contains("fresnel_mirror")) {
        set_transmission(s, 0, 0.7, false);
    }
}

void set_fade(json& s, double power) {
    set_transparent(s);
    subject(s)["interior"]["fade"] = {{"distance", 1}, {"power", power}, {"color", kGrey}};
}

void apply(F f, json& s) {
    switch (f) {
        case F::kCameraPerspective:
        case F::kLightPoint:
        case F::kFalloffInverseSquare:
        case F::kShadowsOn:
        case F::kDiffuse:
        case F::kSphere:
            return;  // the base scene has them
        case F::kCameraOrthographic:
            s["camera"] = {{"type", "orthographic"},
                           {"position", {0, 1, 6}},
                           {"look_at", {0, 0, 0}},
                           {"up", kUp},
                           {"view_width", 4}};
            return;
        case F::kSupersampling:
            s["image"]["supersampling"] = 2;
            return;
        case F::kAmbient:
            s["ambient_light"] = {0.1, 0.1, 0.1};
            subject_material(s)["ambient"] = {0.2, 0.2, 0.2};
            return;
        case F::kBackground:
            s["background"] = {0.1, 0.1, 0.1};
            return;
        case F::kEnvironment:
        case F::kEnvironmentImportance:
            set_environment(s, "importance", true);
            return;
        case F::kEnvironmentBsdf:
            set_environment(s, "bsdf", true);
            return;
        case F::kEnvironmentHidden:
            set_environment(s, "importance", false);
            return;
        case F::kGlobalIllumination:
            set_gi(s);
            return;
        case F::kEmission:
            set_gi(s);
            subject_material(s)["emission"] = {1, 1, 1};
            return;
        case F::kLightSpot:
        case F::kSpotPovray:
            add_light(s, spot({{"type", "povray"},
                               {"radius_degrees", 20},
                               {"falloff_degrees", 30},
                               {"tightness", 0}}));
            return;
        case F::kSpotBlender:
            add_light(s, spot({{"type", "blender"}, {"spot_size_degrees", 40}, {"blend", 0.2}}));
            return;
        case F::kLightDirectional:
            add_light(s, {{"name", "sun"}, {"type", "directional"}, {"direction", {-1, -2, -1}}});
            return;
        case F::kLightGridArea:
            add_light(s, {{"name", "grid"},
                          {"type", "grid_area"},
                          {"center", {0, 3, 0}},
                          {"axis1", {1, 0, 0}},
                          {"axis2", {0, 0, 1}},
                          {"samples1", 2},
                          {"samples2", 2},
                          {"falloff", {{"type", "none"}}}});
            return;
        case F::kLightRectArea:
            add_light(s, rectangle("panel", "rect_area"));
            return;
        case F::kLightField:
            add_light(s, light_field(false));
            return;
        case F::kLightFieldDirectional:
            add_light(s, light_field(true));
            return;
        case F::kFalloffNone:
            s["lights"][0]["falloff"] = {{"type", "none"}};
            return;
        case F::kFalloffPovrayFade:
            s["lights"][0]["falloff"] = {{"type", "povray_fade"}, {"distance", 5}, {"power", 2}};
            return;
        case F::kShadowsOff:
            s["lights"][0]["shadows"] = false;
            return;
        case F::kPhong:
            set_highlight(s, "phong", false);
            return;
        case F::kBlinnPhong:
            set_highlight(s, "blinn_phong", false);
            return;
        case F::kHighlightTimesNDotL:
            set_highlight(s, "phong", true);
            return;
        case F::kGgx:
            set_glossy(s, "ggx");
            return;
        case F::kBeckmann:
            set_glossy(s, "beckmann");
            return;
        case F::kAshikhminShirley:
            set_glossy(s, "ashikhmin_shirley");
            return;
        case F::kWard:
            set_glossy_alphas(s, "ward", 0.2, 0.2);
            return;
        case F::kGlossyAnisotropic:
            set_glossy_alphas(s, "ggx", 0.1, 0.3);
            return;
        case F::kMeasured:
        case F::kMeasuredTrilinear:
            set_measured(s, "trilinear");
            return;
        case F::kMeasuredNearest:
            set_measured(s, "nearest");
            return;
        case F::kMeasuredTwin:
            set_glossy(s, "ggx");
            s["meta"] = {{"description", "probe"},
                         {"tolerance",
                          {{"fail_steps", 2},
                           {"fail_percent", 0.1},
                           {"hard_fail", 1e-3},
                           {"reason", "probe"}}},
                         {"references", {"blender"}},
                         {"measured_twin", {{"lookup", "trilinear"}}}};
            return;
        case F::kMirror:
            // On the other sphere: the subject keeps its material for the pairs that share it.
            s["materials"]["other"] = {{"mirror", {0.8, 0.8, 0.8}}};
            s["max_trace_level"] = 4;
            return;
        case F::kTransparency:
        case F::kTransmissionTransmit:
            set_transmission(s, 0, 0.7, false);
            return;
        case F::kTransmissionFilter:
            set_transmission(s, 0.7, 0, false);
            return;
        case F::kConserveEnergy:
            set_transmission(s, 0, 0.7, true);
            return;
        case F::kFresnelMirror:
            subject_material(s)["fresnel_mirror"] = {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}};
            subject(s)["interior"] = {{"ior", 1.5}};
            s["max_trace_level"] = 4;
            return;
        case F::kRefraction:
            set_transparent(s);
            subject(s)["interior"]["ior"] = 1.5;
            return;
        case F::kFadeRational:
            set_fade(s, 2);
            return;
        case F::kFadeExponential:
            set_fade(s, 1000);
            return;
        case F::kPlane:
            set_shape(s, {{"type", "plane"}, {"normal", kUp}, {"offset", -1}});
            return;
        case F::kMeshInline:
            set_shape(
                s,
                {{"type", "mesh"}, {"positions", kTetraPositions}, {"triangles", kTetraTriangles}});
            return;
        case F::kMeshObj:
            set_shape(s, {{"type", "mesh"}, {"file", "probe.obj"}});
            return;
        case F::kMeshGlb:
            set_shape(s, {{"type", "mesh"}, {"file", "probe.glb"}});
            return;
        case F::kMeshSmooth: {
            json normals = kTetraPositions;  // outward from the centre
            set_shape(s, {{"type", "mesh"},
                          {"positions", kTetraPositions},
                          {"triangles", kTetraTriangles},
                          {"normals", normals}});
            return;
        }
    }
}

}  // namespace coverage_probe

using namespace coverage_probe;

ProbeFolder::ProbeFolder() : dir_("coverage-probes") {
    const std::filesystem::path& d = dir_.path();
    std::filesystem::create_directories(d / "maps");
    Image map(8, 4);
    for (float& v : map.pixels) v = 0.5f;
    write_image(map, d / "maps" / "probe.exr");
    write_text_file(d / "probe.obj", kObjText);
    TriangleMesh triangle;
    triangle.positions = {{0, 0.5, 0}, {-0.5, -0.3, 0.3}, {0.5, -0.3, 0.3}};
    triangle.triangles = {{0, 1, 2}};
    write_text_file(d / "probe.glb", glb_mesh_bytes(triangle));
    write_merl_table(MerlTable{}, d / "probe.binary");
}

json probe_scene(std::span<const Feature> features) {
    json s = base_scene();
    for (Feature f : features) apply(f, s);
    return s;
}

ProbeOutcome run_probe(const json& scene, const ProbeFolder& folder) {
    ProbeOutcome out;
    const std::filesystem::path file = folder.path() / "probe.json";
    Scene loaded;
    try {
        loaded = parse_scene(scene.dump(), file);
    } catch (const SceneError& e) {
        out.loader_refusal = std::string(e.what()).substr(e.file().size() + 2);
        return out;
    }
    out.features = scene_features(loaded);
    for (const ReferenceRendererKind& kind : reference_renderer_kinds()) {
        try {
            kind.require_exact(loaded);
        } catch (const UnsupportedFeature& e) {
            out.exporter_refusals[std::string(kind.name)] = e.what();
        }
    }
    return out;
}

ProbeOutcome probe_features(std::span<const Feature> features, const ProbeFolder& folder) {
    // A spot light's profile belongs to one renderer: try both.
    std::vector<std::vector<Feature>> forms{{}};
    for (Feature f : features) {
        const std::vector<Feature> alternatives =
            f == Feature::kLightSpot
                ? std::vector<Feature>{Feature::kSpotPovray, Feature::kSpotBlender}
                : std::vector<Feature>{f};
        std::vector<std::vector<Feature>> next;
        for (const auto& form : forms) {
            for (Feature a : alternatives) {
                next.push_back(form);
                next.back().push_back(a);
            }
        }
        forms = std::move(next);
    }
    std::optional<ProbeOutcome> combined;
    ProbeOutcome refused;
    for (const auto& form : forms) {
        ProbeOutcome o = run_probe(probe_scene(form), folder);
        if (!o.accepted()) {
            if (refused.accepted()) refused = o;
            continue;
        }
        if (!combined) {
            combined = std::move(o);
            continue;
        }
        std::erase_if(combined->exporter_refusals, [&](const auto& refusal) {
            return !o.exporter_refusals.count(refusal.first);
        });
    }
    return combined ? *combined : refused;
}

}  // namespace cc
