// The POV-Ray exporter (exporters/povray, docs/povray-mapping.md): what it writes for
// each feature, what it refuses and why, and that no scene string becomes POV-Ray syntax.
#include "exporters/povray/povray_exporter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "scene/scene_loader.h"
#include "temp_dir.h"

namespace cc {
namespace {

using json = nlohmann::json;

Scene povray_scene_from(const json& j,
                        const std::string& file = "/nonexistent/exporter_test.json") {
    return parse_scene(j.dump(), file);
}

json point_light(const std::string& name, std::vector<double> position, bool shadows = true,
                 const json& falloff = {{"type", "none"}}) {
    return {{"name", name},           {"type", "point"},    {"position", position},
            {"intensity", {1, 1, 1}}, {"shadows", shadows}, {"falloff", falloff}};
}

json sphere(const std::string& name, std::vector<double> center, double radius,
            const std::string& material) {
    return {{"name", name},
            {"type", "sphere"},
            {"center", center},
            {"radius", radius},
            {"material", material}};
}

json phong(double weight, double exponent) {
    return {{"model", "phong"},
            {"weight", {weight, weight, weight}},
            {"exponent", exponent},
            {"times_n_dot_l", false}};
}

// One matte sphere at z = 2 seen from z = 5 along −z, no lights.
json base_scene() {
    return {
        {"crosscheck_scene", 1},
        {"image", {{"width", 8}, {"height", 6}}},
        {"camera",
         {{"type", "perspective"},
          {"position", {0, 0, 5}},
          {"look_at", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"fov_degrees", 40}}},
        {"lights", json::array()},
        {"materials", {{"matte", {{"diffuse", {0.5, 0.5, 0.5}}}}}},
        {"objects", json::array({sphere("ball", {0, 0, 2}, 0.5, "matte")})},
    };
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b);
}

// The first line that, without its indentation, starts with `prefix` + ' ' (or is `prefix`);
// fails the test if there is none.
std::string line_with(const std::string& text, const std::string& prefix) {
    for (const auto& l : lines_of(text)) {
        const std::string t = trim(l);
        if (t == prefix || t.rfind(prefix + " ", 0) == 0) return t;
    }
    ADD_FAILURE() << "no line starting with \"" << prefix << "\" in:\n" << text;
    return {};
}

// The numbers of the first <a, b, c> in `s`.
std::vector<double> vector_in(const std::string& s) {
    std::vector<double> v;
    const auto open = s.find('<'), close = s.find('>', open);
    if (open == std::string::npos || close == std::string::npos) {
        ADD_FAILURE() << "no <...> in \"" << s << "\"";
        return v;
    }
    std::string inner = s.substr(open + 1, close - open - 1);
    std::istringstream in(inner);
    std::string item;
    while (std::getline(in, item, ',')) v.push_back(std::strtod(item.c_str(), nullptr));
    return v;
}

// The number after `prefix` on its line.
double scalar(const std::string& text, const std::string& prefix) {
    const std::string l = line_with(text, prefix);
    return l.size() > prefix.size() ? std::strtod(l.c_str() + prefix.size(), nullptr) : NAN;
}

// The text of the first block `keyword {` … its matching `}`.
std::string block(const std::string& text, const std::string& keyword) {
    const auto start = text.find(keyword + " {");
    if (start == std::string::npos) {
        ADD_FAILURE() << "no \"" << keyword << " {\" in:\n" << text;
        return {};
    }
    int depth = 0;
    for (std::size_t i = text.find('{', start); i < text.size(); ++i) {
        if (text[i] == '{') ++depth;
        if (text[i] == '}' && --depth == 0) return text.substr(start, i + 1 - start);
    }
    ADD_FAILURE() << "unbalanced block " << keyword;
    return {};
}

void expect_vec(const std::vector<double>& got, double x, double y, double z) {
    ASSERT_EQ(got.size(), 3u);
    EXPECT_DOUBLE_EQ(got[0], x);
    EXPECT_DOUBLE_EQ(got[1], y);
    EXPECT_DOUBLE_EQ(got[2], z);
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// The message of the UnsupportedFeature that exporting `j` throws ("" if none is thrown).
std::string refusal(const json& j) {
    const Scene scene = povray_scene_from(j);
    try {
        export_povray(scene);
    } catch (const UnsupportedFeature& e) {
        return e.what();
    }
    ADD_FAILURE() << "the export was not refused";
    return {};
}

// ---------------------------------------------------------------------------------------------
// Header and global settings

TEST(PovrayExporterTest, HeaderAndGlobalSettingsAreExplicit) {
    json j = base_scene();
    j["max_trace_level"] = 3;
    j["materials"]["matte"]["mirror"] = {0.5, 0.5, 0.5};
    const std::string text = export_povray(povray_scene_from(j)).text;
    EXPECT_EQ(text.rfind("#version 3.7;\n", 0), 0u) << text.substr(0, 40);
    const std::string global = block(text, "global_settings");
    EXPECT_TRUE(contains(global, "assumed_gamma 1.0")) << global;
    EXPECT_TRUE(contains(global, "ambient_light ")) << global;
    EXPECT_TRUE(contains(global, "adc_bailout 0\n")) << global;
    EXPECT_DOUBLE_EQ(scalar(global, "max_trace_level"), 3);
    expect_vec(vector_in(line_with(global, "ambient_light")), 0, 0, 0);
    // No background stated: black, written out.
    expect_vec(vector_in(line_with(text, "background")), 0, 0, 0);
}

TEST(PovrayExporterTest, EveryFinishTermIsWritten) {
    const std::string text = export_povray(povray_scene_from(base_scene())).text;
    const std::string finish = block(text, "finish");
    for (const char* term : {"ambient", "diffuse", "phong", "phong_size", "specular", "roughness",
                             "reflection", "metallic", "emission", "brilliance"}) {
        bool found = false;
        for (const auto& l : lines_of(finish)) {
            const std::string t = trim(l);
            found = found || t.rfind(std::string(term) + " ", 0) == 0;
        }
        EXPECT_TRUE(found) << "finish has no " << term << ":\n" << finish;
    }
    // A plain matte material: no highlight, no mirror, no emission, no metallic.
    EXPECT_DOUBLE_EQ(scalar(finish, "phong"), 0);
    EXPECT_DOUBLE_EQ(scalar(finish, "specular"), 0);
    EXPECT_DOUBLE_EQ(scalar(finish, "emission"), 0);
    EXPECT_DOUBLE_EQ(scalar(finish, "metallic"), 0);
    EXPECT_DOUBLE_EQ(scalar(finish, "diffuse"), 1);
    EXPECT_DOUBLE_EQ(scalar(finish, "brilliance"), 1);
    expect_vec(vector_in(line_with(finish, "reflection")), 0, 0, 0);
    expect_vec(vector_in(line_with(finish, "ambient")), 0, 0, 0);
}

// ---------------------------------------------------------------------------------------------
// Geometry: z → −z

TEST(PovrayExporterTest, ZIsMirrored) {
    json j = base_scene();
    j["objects"].push_back({{"name", "floor"},
                            {"type", "plane"},
                            {"normal", {0, 0.6, 0.8}},
                            {"offset", -1},
                            {"material", "matte"}});
    const std::string text = export_povray(povray_scene_from(j)).text;
    const std::string sph = block(text, "sphere");
    expect_vec(vector_in(sph), 0, 0, -2);
    EXPECT_TRUE(contains(sph, ", 0.5\n")) << sph;  // radius
    const std::string plane = block(text, "plane");
    expect_vec(vector_in(plane), 0, 0.6, -0.8);
    EXPECT_TRUE(contains(plane, ", -1\n")) << plane;
}

TEST(PovrayExporterTest, CameraLookingDownMinusZLooksDownPlusZInPovray) {
    const std::string text = export_povray(povray_scene_from(base_scene())).text;
    const std::string cam = block(text, "camera");
    EXPECT_TRUE(contains(cam, "perspective")) << cam;
    expect_vec(vector_in(line_with(cam, "location")), 0, 0, -5);
    expect_vec(vector_in(line_with(cam, "look_at")), 0, 0, 0);
    expect_vec(vector_in(line_with(cam, "sky")), 0, 1, 0);
    EXPECT_DOUBLE_EQ(scalar(cam, "angle"), 40);
    // |R| = W/H, |U| = 1 (square pixels; docs/povray-facts.md §2.2).
    const std::string right = line_with(cam, "right");
    ASSERT_EQ(right.rfind("right x*", 0), 0u) << right;
    EXPECT_DOUBLE_EQ(std::strtod(right.c_str() + 8, nullptr), 8.0 / 6);
    EXPECT_EQ(line_with(cam, "up"), "up y");
}

TEST(PovrayExporterTest, MeshVerticesAndNormalsAreMirrored) {
    json j = base_scene();
    j["objects"] = json::array({{{"name", "tri"},
                                 {"type", "mesh"},
                                 {"material", "matte"},
                                 {"positions", {{0, 0, 1}, {1, 0, 2}, {0, 1, 3}}},
                                 {"triangles", json::array({json::array({0, 1, 2})})},
                                 {"normals", {{0, 0, 1}, {0, 0, 1}, {0, 0.6, 0.8}}}}});
    const std::string text = export_povray(povray_scene_from(j)).text;
    const std::string vertices = block(text, "vertex_vectors");
    EXPECT_TRUE(contains(vertices, "<0, 0, -1>")) << vertices;
    EXPECT_TRUE(contains(vertices, "<1, 0, -2>")) << vertices;
    EXPECT_TRUE(contains(vertices, "<0, 1, -3>")) << vertices;
    const std::string normals = block(text, "normal_vectors");
    EXPECT_TRUE(contains(normals, "<0, 0, -1>")) << normals;
    EXPECT_TRUE(contains(block(text, "face_indices"), "<0, 1, 2>"));
}

// ---------------------------------------------------------------------------------------------
// Materials

TEST(PovrayExporterTest, PigmentIsDiffuseAndAmbientIsDividedByIt) {
    json j = base_scene();
    j["ambient_light"] = {1, 1, 1};
    j["materials"]["matte"] = {{"ambient", {0.1, 0.2, 0.3}}, {"diffuse", {0.5, 0.4, 0.6}}};
    const std::string text = export_povray(povray_scene_from(j)).text;
    expect_vec(vector_in(line_with(block(text, "pigment"), "pigment")), 0.5, 0.4, 0.6);
    const std::string finish = block(text, "finish");
    expect_vec(vector_in(line_with(finish, "ambient")), 0.1 / 0.5, 0.2 / 0.4, 0.3 / 0.6);
    EXPECT_DOUBLE_EQ(scalar(finish, "diffuse"), 1);
}

TEST(PovrayExporterTest, AmbientOnlyMaterialHasWhitePigmentAndNoDiffuse) {
    json j = base_scene();
    j["ambient_light"] = {1, 1, 1};
    j["materials"]["matte"] = {{"ambient", {0.1, 0.2, 0.3}}};
    const std::string text = export_povray(povray_scene_from(j)).text;
    expect_vec(vector_in(line_with(text, "pigment")), 1, 1, 1);
    const std::string finish = block(text, "finish");
    expect_vec(vector_in(line_with(finish, "ambient")), 0.1, 0.2, 0.3);
    EXPECT_DOUBLE_EQ(scalar(finish, "diffuse"), 0);
}

TEST(PovrayExporterTest, PhongHighlightBecomesPhongAndPhongSize) {
    json j = base_scene();
    j["materials"]["matte"]["highlight"] = phong(0.6, 25);
    const std::string finish = block(export_povray(povray_scene_from(j)).text, "finish");
    EXPECT_DOUBLE_EQ(scalar(finish, "phong"), 0.6);
    EXPECT_DOUBLE_EQ(scalar(finish, "phong_size"), 25);
    EXPECT_DOUBLE_EQ(scalar(finish, "specular"), 0);
}

TEST(PovrayExporterTest, BlinnExponentBecomesRoughnessOneOverN) {
    json j = base_scene();
    j["materials"]["matte"]["highlight"] = {{"model", "blinn_phong"},
                                            {"weight", {0.3, 0.3, 0.3}},
                                            {"exponent", 8},
                                            {"times_n_dot_l", false}};
    const std::string finish = block(export_povray(povray_scene_from(j)).text, "finish");
    EXPECT_DOUBLE_EQ(scalar(finish, "specular"), 0.3);
    EXPECT_DOUBLE_EQ(scalar(finish, "roughness"), 1.0 / 8);
    EXPECT_DOUBLE_EQ(scalar(finish, "phong"), 0);

    j["materials"]["matte"]["highlight"]["exponent"] = 3;
    const std::string finish3 = block(export_povray(povray_scene_from(j)).text, "finish");
    EXPECT_DOUBLE_EQ(scalar(finish3, "roughness"), 1.0 / 3);  // written to round-trip
}

TEST(PovrayExporterTest, MirrorBecomesReflection) {
    json j = base_scene();
    j["max_trace_level"] = 2;
    j["materials"]["matte"]["mirror"] = {0.8, 0.7, 0.6};
    const std::string finish = block(export_povray(povray_scene_from(j)).text, "finish");
    expect_vec(vector_in(line_with(finish, "reflection")), 0.8, 0.7, 0.6);
}

// ---------------------------------------------------------------------------------------------
// Lights

TEST(PovrayExporterTest, PointLightPositionIsMirroredAndColourWritten) {
    json j = base_scene();
    json l = point_light("key", {1, 2, 3});
    l["intensity"] = {0.9, 0.8, 0.7};
    j["lights"].push_back(l);
    const std::string light = block(export_povray(povray_scene_from(j)).text, "light_source");
    const auto lines = lines_of(light);
    ASSERT_GE(lines.size(), 2u);
    expect_vec(vector_in(lines[1]), 1, 2, -3);
    expect_vec(vector_in(lines[1].substr(lines[1].find("rgb"))), 0.9, 0.8, 0.7);
    EXPECT_FALSE(contains(light, "shadowless"));
    EXPECT_FALSE(contains(light, "fade_"));
}

TEST(PovrayExporterTest, InverseSquareFalloffIsAFadeWithATinyBound) {
    json j = base_scene();
    j["objects"] = json::array({sphere("ball", {0, 0, 0}, 1, "matte")});
    j["lights"].push_back(point_light("lamp", {0, 5, 0}, true, {{"type", "inverse_square"}}));
    const PovrayExport e = export_povray(povray_scene_from(j));
    const std::string light = block(e.text, "light_source");
    EXPECT_DOUBLE_EQ(scalar(light, "fade_power"), 2);
    const double fd = scalar(light, "fade_distance");
    EXPECT_GT(fd, 0);
    // The colour compensates POV-Ray's 2/(1 + d²/fd²): I/(2 fd²) · 2/(1 + d²/fd²) = I/(fd² + d²).
    const auto lines = lines_of(light);
    ASSERT_GE(lines.size(), 2u);
    const auto colour = vector_in(lines[1].substr(lines[1].find("rgb")));
    ASSERT_EQ(colour.size(), 3u);
    EXPECT_NEAR(colour[0] * 2 * fd * fd, 1, 1e-12);
    ASSERT_EQ(e.approximations.size(), 1u);
    const Approximation& a = e.approximations[0];
    EXPECT_TRUE(contains(a.what, "lamp")) << a.what;
    EXPECT_GT(a.relative_bound, 0);
    EXPECT_LE(a.relative_bound, 1e-8);
    // At the nearest object (distance 4) POV-Ray's light is within the bound of 1/d².
    const double d = 4;
    const double povray = colour[0] * 2 / (1 + d * d / (fd * fd));
    EXPECT_LE(std::abs(1 - povray * d * d), a.relative_bound * (1 + 1e-6));
}

TEST(PovrayExporterTest, PovrayFadeIsWrittenAsIs) {
    json j = base_scene();
    j["lights"].push_back(point_light("lamp", {0, 5, 0}, true,
                                      {{"type", "povray_fade"}, {"distance", 3}, {"power", 1.5}}));
    const PovrayExport e = export_povray(povray_scene_from(j));
    const std::string light = block(e.text, "light_source");
    EXPECT_DOUBLE_EQ(scalar(light, "fade_distance"), 3);
    EXPECT_DOUBLE_EQ(scalar(light, "fade_power"), 1.5);
    EXPECT_TRUE(e.approximations.empty());
}

TEST(PovrayExporterTest, InverseSquareLightTouchingAnObjectIsRefused) {
    json j = base_scene();
    j["objects"].push_back({{"name", "floor"},
                            {"type", "plane"},
                            {"normal", {0, 1, 0}},
                            {"offset", 0},
                            {"material", "matte"}});
    j["lights"].push_back(
        point_light("lamp_on_floor", {1, 0, 1}, true, {{"type", "inverse_square"}}));
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "lamp_on_floor")) << m;
    EXPECT_TRUE(contains(m, "inverse-square")) << m;

    // Inside a sphere counts as touching as well.
    json k = base_scene();
    k["lights"].push_back(point_light("buried", {0, 0, 2}, true, {{"type", "inverse_square"}}));
    const std::string m2 = refusal(k);
    EXPECT_TRUE(contains(m2, "buried")) << m2;
}

TEST(PovrayExporterTest, ShadowlessPointLightWithoutHighlightsIsShadowless) {
    json j = base_scene();
    j["lights"].push_back(point_light("fill", {0, 5, 0}, false));
    const std::string light = block(export_povray(povray_scene_from(j)).text, "light_source");
    EXPECT_TRUE(contains(light, "\n  shadowless\n")) << light;
}

TEST(PovrayExporterTest, SpotLightWritesItsProfile) {
    json j = base_scene();
    j["lights"].push_back(
        {{"name", "spotty"},
         {"type", "spot"},
         {"position", {0, 5, 1}},
         {"point_at", {0, 0, 2}},
         {"intensity", {1, 1, 1}},
         {"falloff", {{"type", "none"}}},
         {"profile",
          {{"type", "povray"}, {"radius_degrees", 10}, {"falloff_degrees", 20}, {"tightness", 5}}},
         {"shadows", true}});
    const std::string light = block(export_povray(povray_scene_from(j)).text, "light_source");
    EXPECT_TRUE(contains(light, "\n  spotlight\n")) << light;
    EXPECT_DOUBLE_EQ(scalar(light, "radius"), 10);
    EXPECT_DOUBLE_EQ(scalar(light, "falloff"), 20);
    EXPECT_DOUBLE_EQ(scalar(light, "tightness"), 5);
    expect_vec(vector_in(line_with(light, "point_at")), 0, 0, -2);
}

// ---------------------------------------------------------------------------------------------
// Refusals: each names the feature and the material or light.

TEST(PovrayExporterTest, RefusesHighlightTimesNDotL) {
    json j = base_scene();
    j["materials"]["glossy"] = {{"diffuse", {0.5, 0.5, 0.5}}, {"highlight", phong(0.5, 20)}};
    j["materials"]["glossy"]["highlight"]["times_n_dot_l"] = true;
    j["objects"].push_back(sphere("shiny_ball", {1, 0, 0}, 0.5, "glossy"));
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "material 'glossy'")) << m;
    EXPECT_TRUE(contains(m, "N.L")) << m;
}

TEST(PovrayExporterTest, RefusesColouredHighlightWeight) {
    json j = base_scene();
    j["materials"]["matte"]["highlight"] = phong(0.5, 20);
    j["materials"]["matte"]["highlight"]["weight"] = {0.5, 0.5, 0.4};
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "material 'matte'")) << m;
    EXPECT_TRUE(contains(m, "coloured highlight weight")) << m;
}

TEST(PovrayExporterTest, RefusesShadowlessSpotLight) {
    json j = base_scene();
    j["lights"].push_back(
        {{"name", "spotty"},
         {"type", "spot"},
         {"position", {0, 5, 0}},
         {"point_at", {0, 0, 0}},
         {"intensity", {1, 1, 1}},
         {"falloff", {{"type", "none"}}},
         {"profile",
          {{"type", "povray"}, {"radius_degrees", 10}, {"falloff_degrees", 20}, {"tightness", 0}}},
         {"shadows", false}});
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "light 'spotty'")) << m;
    EXPECT_TRUE(contains(m, "spot light without shadows")) << m;
}

TEST(PovrayExporterTest, RefusesShadowlessLightInASceneWithHighlights) {
    json j = base_scene();
    j["materials"]["matte"]["highlight"] = phong(0.5, 20);
    j["lights"].push_back(point_light("fill", {0, 5, 0}, false));
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "light 'fill'")) << m;
    EXPECT_TRUE(contains(m, "without shadows")) << m;
    EXPECT_TRUE(contains(m, "highlights")) << m;
}

TEST(PovrayExporterTest, RefusesAmbientInAChannelWithoutDiffuse) {
    json j = base_scene();
    j["ambient_light"] = {1, 1, 1};
    j["materials"]["matte"] = {{"ambient", {0.1, 0.1, 0.1}}, {"diffuse", {0.5, 0, 0.5}}};
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "material 'matte'")) << m;
    EXPECT_TRUE(contains(m, "ambient without diffuse")) << m;
}

// A version 2 scene: the ball transmits (filter 0.4, transmit 0.3, colour P) in an ior 1.5
// interior with fade.
json glass_scene() {
    json j = base_scene();
    j["crosscheck_scene"] = 2;
    j["max_trace_level"] = 4;
    j["materials"]["matte"]["transmission"] = {
        {"color", {1, 0.5, 0.25}}, {"filter", 0.4}, {"transmit", 0.3}, {"conserve_energy", true}};
    j["materials"]["matte"]["diffuse"] = {0.5, 0.25, 0.125};
    j["materials"]["matte"]["fresnel_mirror"] = {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}};
    j["objects"][0]["interior"] = {
        {"ior", 1.5}, {"fade", {{"distance", 0.5}, {"power", 2}, {"color", {0.1, 0.2, 0.3}}}}};
    return j;
}

TEST(PovrayExporterTest, TransmissionIsAnRgbftPigmentWithAScalarDiffuse) {
    const std::string pov = export_povray(povray_scene_from(glass_scene())).text;
    EXPECT_EQ(line_with(pov, "pigment"), "pigment { rgbft <1, 0.5, 0.25, 0.4, 0.3> }");
    EXPECT_DOUBLE_EQ(scalar(pov, "diffuse"), 0.5);  // ρd = 0.5·P
    EXPECT_EQ(line_with(pov, "reflection"),
              "reflection { rgb <0, 0, 0>, rgb <1, 1, 1> fresnel on }");
    EXPECT_EQ(line_with(pov, "conserve_energy"), "conserve_energy");
    const std::string interior = block(pov, "interior");
    EXPECT_DOUBLE_EQ(scalar(interior, "ior"), 1.5);
    EXPECT_DOUBLE_EQ(scalar(interior, "fade_distance"), 0.5);
    EXPECT_DOUBLE_EQ(scalar(interior, "fade_power"), 2);
    expect_vec(vector_in(line_with(interior, "fade_color")), 0.1, 0.2, 0.3);
}

TEST(PovrayExporterTest, AnOpaqueSceneHasNoInteriorOrConserveEnergy) {
    const std::string pov = export_povray(povray_scene_from(base_scene())).text;
    EXPECT_FALSE(contains(pov, "interior")) << pov;
    EXPECT_FALSE(contains(pov, "conserve_energy")) << pov;
    EXPECT_FALSE(contains(pov, "rgbft")) << pov;
}

TEST(PovrayExporterTest, RefusesWhatItsTransparencyCannotReproduce) {
    json j = glass_scene();
    j["materials"]["matte"]["diffuse"] = {0.5, 0.5, 0.5};
    EXPECT_TRUE(contains(refusal(j), "not one number times the transmission colour"));
    j = glass_scene();
    j["camera"] = {{"type", "orthographic"},
                   {"position", {0, 0, 5}},
                   {"look_at", {0, 0, 0}},
                   {"up", {0, 1, 0}},
                   {"view_width", 2}};
    EXPECT_TRUE(contains(refusal(j), "orthographic camera with transparency"));
    j = glass_scene();
    j["objects"].push_back({{"name", "tri"},
                            {"type", "mesh"},
                            {"positions", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                            {"triangles", {{0, 1, 2}}},
                            {"material", "matte"},
                            {"interior", {{"ior", 1}}}});
    // A transmitting mesh is its mesh2 with its interior (docs/povray-mapping.md).
    const std::string pov = export_povray(povray_scene_from(j)).text;
    EXPECT_TRUE(contains(pov, "mesh2")) << pov;
    EXPECT_TRUE(contains(pov.substr(pov.find("mesh2")), "interior")) << pov;
    j = glass_scene();
    for (double r : {6.0, 7.0}) {
        j["objects"].push_back({{"name", "shell" + std::to_string(static_cast<int>(r))},
                                {"type", "sphere"},
                                {"center", {0, 0, 0}},
                                {"radius", r},
                                {"material", "matte"},
                                {"interior", {{"ior", 1}}}});
    }
    EXPECT_TRUE(contains(refusal(j), "camera inside several objects"));
}

TEST(PovrayExporterTest, RefusesBlinnExponentZero) {
    json j = base_scene();
    j["materials"]["matte"]["highlight"] = {{"model", "blinn_phong"},
                                            {"weight", {0.3, 0.3, 0.3}},
                                            {"exponent", 0},
                                            {"times_n_dot_l", false}};
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "material 'matte'")) << m;
    EXPECT_TRUE(contains(m, "exponent of 0")) << m;
}

// ---------------------------------------------------------------------------------------------
// Scene strings never become POV-Ray syntax.

const std::vector<std::string> kHostileNames = {
    "quote\"d and 'single'",
    "line one\nline two\r\n#declare X = 1;",
    "end */ of comment /* start",
    "#include \"/etc/passwd\"",
    "#system(\"touch /tmp/crosscheck-pwned\")",
    "}",
    "} sphere { <0, 0, 0>, 100 texture { pigment { rgb 1 } } } //",
    "back\\slash \\\n#version 3.1;",
    "\n#include \"/etc/passwd\"\n",
};

// The base scene with one light, one material and one object per name (`names`), each object
// with its own material and a highlight, and lights with shadows.
json scene_named(const std::vector<std::string>& names) {
    json j = base_scene();
    j["ambient_light"] = {0.2, 0.2, 0.2};
    j["materials"] = json::object();
    j["objects"] = json::array();
    for (std::size_t i = 0; i < names.size(); ++i) {
        const double x = static_cast<double>(i);
        j["lights"].push_back(point_light(names[i], {x, 10, 3}));
        j["materials"][names[i]] = {{"ambient", {0.1, 0.1, 0.1}},
                                    {"diffuse", {0.5, 0.5, 0.5}},
                                    {"highlight", phong(0.5, 20)}};
        j["objects"].push_back(sphere(names[i], {x, 0, 0}, 0.4, names[i]));
    }
    return j;
}

TEST(PovrayExporterTest, HostileNamesNeverReachTheOutput) {
    const Scene hostile = povray_scene_from(scene_named(kHostileNames),
                                            "/nonexistent/evil\n#include \"/etc/passwd\" */.json");
    ASSERT_EQ(hostile.objects.size(), kHostileNames.size());
    ASSERT_EQ(hostile.objects[1].name, kHostileNames[1]);  // the loader kept them as they are
    ASSERT_EQ(hostile.materials.size(), kHostileNames.size());
    const std::string text = export_povray(hostile).text;

    const auto lines = lines_of(text);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], "#version 3.7;");
    for (std::size_t i = 1; i < lines.size(); ++i) {
        EXPECT_NE(trim(lines[i]).rfind('#', 0), 0u) << "line " << i + 1 << ": " << lines[i];
    }
    for (const auto& name : kHostileNames) {
        if (name == "}") continue;  // a brace is everywhere in POV-Ray syntax; see below
        EXPECT_FALSE(contains(text, name)) << "name appears verbatim: " << name;
    }
    for (const char* bad :
         {"\"", "*/", "/*", "#include", "#system", "#declare", "/etc/passwd", "\r", "\\"}) {
        EXPECT_FALSE(contains(text, bad)) << "output contains " << bad << ":\n" << text;
    }

    // Apart from the comment lines, the export is the one of the same scene with plain names:
    // no name added a line, a brace or a token anywhere.
    std::vector<std::string> plain;
    for (std::size_t i = 0; i < kHostileNames.size(); ++i) plain.push_back("n" + std::to_string(i));
    const std::string reference =
        export_povray(povray_scene_from(scene_named(plain), "/nonexistent/plain.json")).text;
    const auto ref_lines = lines_of(reference);
    ASSERT_EQ(lines.size(), ref_lines.size()) << text;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (ref_lines[i].rfind("//", 0) == 0) {
            EXPECT_EQ(lines[i].rfind("//", 0), 0u) << "line " << i + 1 << ": " << lines[i];
        } else {
            EXPECT_EQ(lines[i], ref_lines[i]) << "line " << i + 1;
        }
    }
}

TEST(PovrayExporterTest, RefusalsNameHostileMaterialsAsWritten) {
    // A refusal is an exception, never partial text; its message quotes the name as written.
    json j = scene_named({"#include \"/etc/passwd\""});
    j["materials"]["#include \"/etc/passwd\""]["highlight"]["times_n_dot_l"] = true;
    const std::string m = refusal(j);
    EXPECT_TRUE(contains(m, "#include \"/etc/passwd\"")) << m;  // named, as the user wrote it
}

// ---------------------------------------------------------------------------------------------
// light_scale

TEST(PovrayExporterTest, LightScaleMultipliesLightsAmbientLightAndBackgroundOnly) {
    json j = base_scene();
    j["ambient_light"] = {0.2, 0.4, 0.8};
    j["background"] = {0.1, 0.2, 0.3};
    j["materials"]["matte"] = {{"ambient", {0.1, 0.2, 0.3}}, {"diffuse", {0.5, 0.4, 0.6}}};
    json key = point_light("key", {0, 5, 5});
    key["intensity"] = {2, 1, 0.5};
    j["lights"].push_back(key);
    json faded = point_light("faded", {3, 5, 5}, true,
                             {{"type", "povray_fade"}, {"distance", 3}, {"power", 2}});
    faded["intensity"] = {1.5, 1.5, 1.5};
    j["lights"].push_back(faded);
    json sun = {{"name", "sun"},
                {"type", "directional"},
                {"direction", {0, -1, -1}},
                {"intensity", {0.3, 0.6, 0.9}},
                {"shadows", true}};
    j["lights"].push_back(sun);
    const Scene scene = povray_scene_from(j);
    const double s = 0.25;
    const std::string one = export_povray(scene).text;
    const std::string scaled = export_povray(scene, {s}).text;

    expect_vec(vector_in(line_with(scaled, "ambient_light")), 0.2 * s, 0.4 * s, 0.8 * s);
    expect_vec(vector_in(line_with(scaled, "background")), 0.1 * s, 0.2 * s, 0.3 * s);
    std::vector<std::vector<double>> colours;
    for (const auto& l : lines_of(scaled)) {
        if (l.rfind("  <", 0) == 0 && contains(l, "rgb")) {
            colours.push_back(vector_in(l.substr(l.find("rgb"))));
        }
    }
    ASSERT_EQ(colours.size(), 3u) << scaled;
    expect_vec(colours[0], 2 * s, 1 * s, 0.5 * s);
    expect_vec(colours[1], 1.5 * s, 1.5 * s, 1.5 * s);
    expect_vec(colours[2], 0.3 * s, 0.6 * s, 0.9 * s);

    // Everything else (pigments, finishes, geometry, fades) is unchanged.
    const auto a = lines_of(one), b = lines_of(scaled);
    ASSERT_EQ(a.size(), b.size());
    int changed = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] == b[i]) continue;
        ++changed;
        const std::string t = trim(a[i]);
        EXPECT_TRUE(t.rfind("ambient_light ", 0) == 0 || t.rfind("background ", 0) == 0 ||
                    (t.rfind("<", 0) == 0 && contains(t, "rgb")))
            << "line " << i + 1 << " changed: " << a[i] << " → " << b[i];
    }
    EXPECT_EQ(changed, 5);
}

TEST(PovrayExporterTest, LightScaleAppliesOnTopOfTheInverseSquareCompensation) {
    json j = base_scene();
    j["objects"] = json::array({sphere("ball", {0, 0, 0}, 1, "matte")});
    j["lights"].push_back(point_light("lamp", {0, 5, 0}, true, {{"type", "inverse_square"}}));
    const Scene scene = povray_scene_from(j);
    auto colour = [](const std::string& text) {
        const auto lines = lines_of(block(text, "light_source"));
        return vector_in(lines.at(1).substr(lines.at(1).find("rgb")));
    };
    const auto c1 = colour(export_povray(scene).text);
    const auto c8 = colour(export_povray(scene, {0.125}).text);
    ASSERT_EQ(c1.size(), 3u);
    ASSERT_EQ(c8.size(), 3u);
    EXPECT_DOUBLE_EQ(c8[0], c1[0] * 0.125);
}

}  // namespace
}  // namespace cc

namespace cc {
namespace {

TEST(PovrayExporterTest, RefusesAnEnvironmentLight) {
    const test::TempDir dir;
    write_image(Image(4, 2), dir.path() / "sky.exr");
    json j = base_scene();
    j["crosscheck_scene"] = 3;
    j["environment"] = {{"file", "sky.exr"},
                        {"strength", 1},
                        {"rotation_degrees", 0},
                        {"interpolation", "closest"},
                        {"visible_to_camera", false},
                        {"sampling", "importance"},
                        {"samples", 1},
                        {"seed", 0}};
    const Scene scene = parse_scene(j.dump(), dir.path() / "scene.json");
    try {
        export_povray(scene);
        ADD_FAILURE() << "the export was not refused";
    } catch (const UnsupportedFeature& e) {
        EXPECT_TRUE(contains(e.what(), "an environment light")) << e.what();
    }
}

// A measured BRDF (version 4): POV-Ray has no tabulated reflectance.
TEST(PovrayExporterTest, RefusesAMeasuredBrdf) {
    const test::TempDir dir;
    write_merl_table(MerlTable{}, dir.path() / "zero.binary");
    json j = base_scene();
    j["crosscheck_scene"] = 4;
    j["materials"]["matte"] = {
        {"measured", {{"file", "zero.binary"}, {"lookup", "trilinear"}, {"weight", {1, 1, 1}}}}};
    const Scene scene = parse_scene(j.dump(), dir.path() / "scene.json");
    try {
        export_povray(scene);
        ADD_FAILURE() << "the export was not refused";
    } catch (const UnsupportedFeature& e) {
        EXPECT_TRUE(contains(e.what(), "material 'matte': a measured BRDF")) << e.what();
    }
}

}  // namespace
}  // namespace cc
