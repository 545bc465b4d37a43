// The Blender exporter (exporters/blender, docs/blender-mapping.md): the radiometric mapping
// between the engine's lecture units and Cycles' (tested against Cycles' formulas from
// docs/cycles-facts.md §1.1 and §1.2), the frame change, and one refusal per feature
// Cycles cannot reproduce exactly; the POV-Ray exporter's refusals of the Blender-only features.
#include "exporters/blender/blender_exporter.h"
#include "exporters/povray/povray_exporter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "core/sha256.h"
#include "engine/lights/light.h"
#include "engine/microfacet.h"
#include "engine/shading.h"
#include "scene/scene_loader.h"
#include "temp_dir.h"

namespace cc {
namespace {

using json = nlohmann::json;

json base() {
    return json::parse(R"({
      "crosscheck_scene": 1,
      "image": {"width": 8, "height": 6},
      "camera": {"type": "perspective", "position": [0, 2, 6], "look_at": [0, 0.8, 0],
                 "up": [0, 1, 0], "fov_degrees": 45},
      "lights": [{"name": "key", "type": "point", "position": [3, 4, 4], "intensity": [2, 1, 1],
                  "falloff": {"type": "inverse_square"}, "shadows": true}],
      "materials": {"white": {"diffuse": [0.8, 0.8, 0.8]}},
      "objects": [{"name": "ball", "type": "sphere", "center": [0, 1, 0], "radius": 1,
                   "material": "white"}]
    })");
}

Scene scene_from(const json& j) {
    return parse_scene(j.dump(), "/nonexistent/blender_exporter_test.json");
}

void expect_refused(const json& j, const std::string& feature) {
    try {
        export_blender(scene_from(j));
        FAIL() << "exported a scene with " << feature;
    } catch (const UnsupportedFeature& e) {
        EXPECT_NE(std::string(e.what()).find(feature), std::string::npos) << e.what();
    }
}

TEST(BlenderMapping, PointLightPixelEqualsTheEngines) {
    // Cycles: pixel = ρ/π · P/(4π) · cos/d² (docs/cycles-facts.md §1.1). Engine: ρ·I·cos/d².
    const double I = 3.5, rho = 0.8, d = 2.5, cosine = 0.6;
    const double cycles =
        rho / std::numbers::pi * blender_point_power(I) / (4 * std::numbers::pi) * cosine / (d * d);
    EXPECT_NEAR(cycles, rho * I * cosine / (d * d), 1e-12);
}

TEST(BlenderMapping, SunAndAreaLight) {
    const double E = 0.7, rho = 0.5, cosine = 0.3;
    EXPECT_NEAR(rho / std::numbers::pi * blender_sun_strength(E) * cosine, rho * E * cosine, 1e-12);
    // Cycles' rectangle radiance P/(4A) equals the engine's π·I/A.
    const double I = 8, A = 3;
    EXPECT_NEAR(blender_area_power(I) / (4 * A), std::numbers::pi * I / A, 1e-12);
}

TEST(BlenderMapping, GlossyLobeUnderAPointLightEqualsTheEngines) {
    // Cycles: pixel = c·eval·P/(4π)/d²; the engine's glossy term is w·π·eval·I/d² (shading.h).
    Material m;
    Glossy g;
    g.model = GlossyModel::kGgx;
    g.weight = {0.7, 0.7, 0.7};
    g.alpha_x = g.alpha_y = 0.09;
    m.glossy = g;
    const Vec3 N{0, 1, 0}, D = normalize(Vec3{0.3, -1, 0.2}), L = normalize(Vec3{-0.2, 1, -0.1});
    const double I = 5, d = 2;
    const Rgb engine = direct_light(m, N, D, L, Rgb{I, I, I} * (1 / (d * d)));
    const double cycles =
        0.7 * glossy_eval(g, N, -D, L) * blender_point_power(I) / (4 * std::numbers::pi) / (d * d);
    EXPECT_NEAR(engine.r, cycles, 1e-12 * cycles);
}

TEST(BlenderMapping, SpotProfileIsCyclesSpotAttenuationTimesCos) {
    // Cycles: I(α) = P/(4π)·cos α·smoothstep; the engine's profile carries the same factor.
    const Vec3 axis{0, -1, 0};
    const double c = std::cos(0.2), c0 = std::cos(25 * std::numbers::pi / 180);
    const double x = std::min(1.0, (c - c0) / ((1 - c0) * 0.3));
    const Vec3 to_light = normalize(Vec3{std::sin(0.2), std::cos(0.2), 0});
    EXPECT_NEAR(spot_factor(BlenderSpotProfile{50, 0.3}, axis, to_light),
                c * (3 * x * x - 2 * x * x * x), 1e-12);
}

TEST(BlenderExport, FrameEnergiesAndPointCloudSpheres) {
    const json data = export_blender(scene_from(base()));
    EXPECT_EQ(data["camera"]["position"], json({0.0, -6.0, 2.0}));  // (x, −z, y)
    EXPECT_EQ(data["lights"][0]["type"], "POINT");
    EXPECT_NEAR(data["lights"][0]["energy"].get<double>(),
                4 * std::numbers::pi * std::numbers::pi * 2, 1e-9);
    EXPECT_EQ(data["lights"][0]["color"], json({1.0, 0.5, 0.5}));
    EXPECT_EQ(data["objects"][0]["type"], "sphere");
    EXPECT_EQ(data["glossy_bounces"], 0);
}

TEST(BlenderExport, PixelFilter) {
    // References sample pixel centres (docs/cycles-facts.md §2.4); the bench asks for a 1-pixel
    // box.
    const json centre = export_blender(scene_from(base()));
    EXPECT_EQ(centre["pixel_filter"], json({{"type", "BLACKMAN_HARRIS"}, {"width", 0.01}}));
    BlenderExportOptions o;
    o.samples = 16;
    o.filter = BlenderPixelFilter::kBox;
    o.filter_width = 1;
    const json box = export_blender(scene_from(base()), o);
    EXPECT_EQ(box["pixel_filter"], json({{"type", "BOX"}, {"width", 1.0}}));
    EXPECT_EQ(box["samples"], 16);
}

TEST(BlenderExport, AnisotropyFromAlphas) {
    json j = base();
    j["materials"]["white"]["glossy"] = {{"model", "ggx"},
                                         {"weight", {1, 1, 1}},
                                         {"alpha_x", 0.06},
                                         {"alpha_y", 0.3},
                                         {"tangent", {1, 0, 0}}};
    const json g = export_blender(scene_from(j))["materials"][0]["glossy"];
    const double r = g["roughness"], a = g["anisotropy"];
    EXPECT_NEAR(r * r * (1 - a), 0.06, 1e-12);  // docs/cycles-facts.md §1.2, a ≥ 0
    EXPECT_NEAR(r * r / (1 - a), 0.3, 1e-12);
}

TEST(BlenderExport, RefusesWhatCyclesCannotReproduce) {
    json j = base();
    j["ambient_light"] = {0.1, 0.1, 0.1};
    expect_refused(j, "ambient");
    j = base();
    j["background"] = {0.1, 0.1, 0.1};
    expect_refused(j, "background");
    j = base();
    j["lights"][0]["falloff"] = {{"type", "none"}};
    expect_refused(j, "falloff other than inverse_square");
    j = base();
    j["lights"][0]["falloff"] = {{"type", "povray_fade"}, {"distance", 2}, {"power", 2}};
    expect_refused(j, "falloff other than inverse_square");
    j = base();
    j["materials"]["white"]["highlight"] = {{"model", "phong"},
                                            {"weight", {0.5, 0.5, 0.5}},
                                            {"exponent", 20},
                                            {"times_n_dot_l", false}};
    expect_refused(j, "Phong/Blinn-Phong highlight");
    j = base();
    j["materials"]["white"]["glossy"] = {{"model", "ward"},
                                         {"weight", {1, 1, 1}},
                                         {"alpha_x", 0.1},
                                         {"alpha_y", 0.2},
                                         {"tangent", {1, 0, 0}}};
    expect_refused(j, "Ward");
    j = base();
    j["objects"].push_back({{"name", "g"},
                            {"type", "plane"},
                            {"normal", {0, 1, 0}},
                            {"offset", 0},
                            {"material", "white"}});
    expect_refused(j, "infinite plane");
    j = base();
    j["lights"][0] = {
        {"name", "s"},
        {"type", "spot"},
        {"position", {0, 4, 0}},
        {"point_at", {0, 0, 0}},
        {"intensity", {1, 1, 1}},
        {"falloff", {{"type", "inverse_square"}}},
        {"profile",
         {{"type", "povray"}, {"radius_degrees", 10}, {"falloff_degrees", 20}, {"tightness", 0}}},
        {"shadows", true}};
    expect_refused(j, "POV-Ray's spot profile");
    j = base();
    j["lights"][0] = {{"name", "g"},         {"type", "grid_area"},
                      {"center", {0, 4, 0}}, {"axis1", {1, 0, 0}},
                      {"axis2", {0, 0, 1}},  {"samples1", 2},
                      {"samples2", 2},       {"intensity", {1, 1, 1}},
                      {"shadows", true},     {"falloff", {{"type", "inverse_square"}}}};
    expect_refused(j, "grid area light");
    j = base();
    j["image"]["supersampling"] = 2;
    expect_refused(j, "supersampling");
    j = base();
    j["camera"] = {{"type", "orthographic"},
                   {"position", {0, 2, 6}},
                   {"look_at", {0, 0.8, 0}},
                   {"up", {0, 1, 0}},
                   {"view_width", 4}};
    expect_refused(j, "orthographic");
    j = base();
    j["materials"]["white"]["mirror"] = {0.5, 0.5, 0.5};
    j["max_trace_level"] = 2;
    expect_refused(j, "mirror combined with other terms");
    j = base();
    j["crosscheck_scene"] = 2;
    j["max_trace_level"] = 2;
    j["materials"]["white"]["transmission"] = {
        {"color", {1, 1, 1}}, {"filter", 0}, {"transmit", 0.5}, {"conserve_energy", false}};
    for (json& o : j["objects"]) o["interior"] = {{"ior", 1.5}};
    expect_refused(j, "transmission");
    j["materials"]["white"].erase("transmission");
    j["materials"]["white"]["fresnel_mirror"] = {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}};
    expect_refused(j, "Fresnel mirror");
}

// A canonical environment scene (its map written by tools/install-deps.sh), edited as JSON.
json environment_scene() {
    return json::parse(read_file_bytes(std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" /
                                       "env-glossy-sunset.json"));
}

Scene environment_scene_from(const json& j) {
    return parse_scene(j.dump(), std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" /
                                     "blender_exporter_test.json");
}

TEST(BlenderExport, EnvironmentIsTheWorld) {
    // docs/cycles-facts.md §5.1: Mapping rotation z = α looks up R_z(α)·d_b; the engine looks up
    // R_y(−γ)·d = R_z(−γ)·d_b, so α = −γ. §5.2: MANUAL at the map's width, one cell per texel.
    json j = environment_scene();
    const Scene scene = environment_scene_from(j);
    BlenderExportOptions o;
    o.environment_file = "environment3.exr";
    const json e = export_blender(scene, o)["environment"];
    EXPECT_EQ(e["file"], "environment3.exr");
    EXPECT_EQ(e["strength"], 1.0);
    EXPECT_NEAR(e["rotation_z_radians"].get<double>(), -std::numbers::pi / 2, 1e-15);
    EXPECT_EQ(e["visible_to_camera"], false);
    EXPECT_EQ(e["background"], json({0.0, 0.0, 0.0}));
    EXPECT_EQ(e["sampling"], "MANUAL");
    EXPECT_EQ(e["map_resolution"], scene.environment->map.width);
    EXPECT_TRUE(has_sampled_lights(scene));
    // The data names no file but the plain one the job folder holds.
    EXPECT_EQ(export_blender(scene, o).dump().find("maps/"), std::string::npos);
    EXPECT_FALSE(e.contains("mirrors"));
    // With a mirror, its reflected rays see the map in the camera's job (render_scene.py).
    json mirrored = j;
    mirrored["materials"]["glossy"] = {{"mirror", {0.8, 0.8, 0.8}}};
    mirrored["max_trace_level"] = 2;
    const json m = export_blender(environment_scene_from(mirrored));
    EXPECT_EQ(m["environment"]["mirrors"], true);
    EXPECT_EQ(m["glossy_bounces"], 1);
    // With paths, the environment is one more job, as without them.
    json paths = j;
    paths["global_illumination"] = {{"bounces", 1}, {"samples", 4}, {"seed", 1}};
    EXPECT_EQ(export_blender(environment_scene_from(paths))["bounces"], 1);

    j["environment"]["sampling"] = "bsdf";
    j["environment"]["visible_to_camera"] = true;
    EXPECT_EQ(export_blender(environment_scene_from(j))["environment"]["sampling"], "NONE");
    // Hidden from the camera, the background is only seen (the Mix by Is Camera Ray).
    j["environment"]["visible_to_camera"] = false;
    j["background"] = {0.2, 0.3, 0.4};
    EXPECT_EQ(export_blender(environment_scene_from(j))["environment"]["background"],
              json({0.2, 0.3, 0.4}));
    // POV-Ray has no such light: refused, not dropped.
    try {
        export_povray(environment_scene_from(j));
        FAIL() << "exported an environment to POV-Ray";
    } catch (const UnsupportedFeature& refused) {
        EXPECT_NE(std::string(refused.what()).find("environment light"), std::string::npos);
    }
}

TEST(PovrayExport, RefusesTheBlenderOnlyFeatures) {
    json j = base();
    j["lights"][0]["falloff"] = {{"type", "none"}};
    j["materials"]["white"]["glossy"] = {
        {"model", "ggx"}, {"weight", {1, 1, 1}}, {"roughness", 0.3}};
    try {
        export_povray(scene_from(j));
        FAIL();
    } catch (const UnsupportedFeature& e) {
        EXPECT_NE(std::string(e.what()).find("glossy"), std::string::npos) << e.what();
    }
    j = base();
    j["lights"][0] = {{"name", "s"},
                      {"type", "spot"},
                      {"position", {0, 4, 0}},
                      {"point_at", {0, 0, 0}},
                      {"intensity", {1, 1, 1}},
                      {"falloff", {{"type", "none"}}},
                      {"profile", {{"type", "blender"}, {"spot_size_degrees", 40}, {"blend", 0.2}}},
                      {"shadows", true}};
    try {
        export_povray(scene_from(j));
        FAIL();
    } catch (const UnsupportedFeature& e) {
        EXPECT_NE(std::string(e.what()).find("Blender spot profile"), std::string::npos);
    }
    j = base();
    j["lights"][0] = {{"name", "r"},        {"type", "rect_area"},    {"center", {0, 4, 0}},
                      {"axis1", {1, 0, 0}}, {"axis2", {0, 0, 1}},     {"samples", 4},
                      {"seed", 1},          {"intensity", {1, 1, 1}}, {"shadows", true}};
    try {
        export_povray(scene_from(j));
        FAIL();
    } catch (const UnsupportedFeature& e) {
        EXPECT_NE(std::string(e.what()).find("rect_area"), std::string::npos);
    }
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// Global illumination: every Cycles bounce limit at the scene's count (render_scene.py), and what
// the per-light job split cannot reproduce refused.
TEST(BlenderExport, GlobalIlluminationWritesItsBounceCountOrRefuses) {
    json j = base();
    j["crosscheck_scene"] = 3;
    j["global_illumination"] = {{"bounces", 3}, {"samples", 4}, {"seed", 1}};
    EXPECT_EQ(export_blender(scene_from(j))["bounces"], 3);
    EXPECT_TRUE(has_sampled_lights(scene_from(j)));
    json emitting = j;
    emitting["materials"]["white"]["emission"] = {1, 1, 1};
    expect_refused(emitting, "emission with global illumination");
    json glossy = j;
    glossy["materials"]["white"]["glossy"] = {
        {"model", "ggx"}, {"weight", {0.5, 0.5, 0.5}}, {"roughness", 0.3}};
    // Glossy lobes after a diffuse bounce exist in Cycles only with caustics_reflective.
    EXPECT_EQ(export_blender(scene_from(glossy))["caustics_reflective"], true);
    EXPECT_FALSE(export_blender(scene_from(j)).contains("caustics_reflective"));
    EXPECT_FALSE(export_blender(scene_from(base())).contains("bounces"));
}

// A measured BRDF (version 4): Cycles has no tabulated BSDF.
TEST(BlenderExporterTest, RefusesAMeasuredBrdf) {
    const test::TempDir dir;
    write_merl_table(MerlTable{}, dir.path() / "zero.binary");
    json j = base();
    j["crosscheck_scene"] = 4;
    j["materials"]["white"] = {
        {"measured", {{"file", "zero.binary"}, {"lookup", "nearest"}, {"weight", {1, 1, 1}}}}};
    try {
        export_blender(parse_scene(j.dump(), dir.path() / "scene.json"));
        FAIL() << "exported a measured BRDF";
    } catch (const UnsupportedFeature& e) {
        EXPECT_NE(std::string(e.what()).find("material 'white': a measured BRDF"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace cc
