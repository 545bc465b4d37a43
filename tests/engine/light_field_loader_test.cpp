// The loader's light_field light (scene format version 4): what it reads, and each rejection
// with its JSON pointer; the writer's round trip.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "scene/scene_loader.h"
#include "scene/scene_writer.h"
#include "tests/engine/light_field_scene.h"

namespace cc {
namespace {

using json = nlohmann::json;

const char* const kLightFieldFile = "/nonexistent/light-field.json";

// A 2 × 1 position, 2 × 3 direction table: entry k is [k, 0.5, 2k].
json field_scene() {
    json radiance = json::array();
    for (int k = 0; k < 12; ++k) radiance.push_back({k, 0.5, 2 * k});
    return light_field_scene({1, 0.5, 0.25}, 2, 1, 2, 3, radiance);
}

void expect_field_rejected(const json& scene, const std::string& pointer,
                           const std::string& expected) {
    try {
        parse_scene(scene.dump(), kLightFieldFile);
        ADD_FAILURE() << "accepted; expected a rejection at " << pointer;
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.json_path(), pointer) << what;
        EXPECT_NE(what.find(std::string(kLightFieldFile) + ": " + pointer + ": "),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find(expected), std::string::npos)
            << "message does not say \"" << expected << "\": " << what;
    }
}

TEST(LightFieldLoader, ReadsTheTableInItsOrder) {
    const Scene s = parse_scene(field_scene().dump(), kLightFieldFile);
    const auto* f = std::get_if<LightFieldLight>(&s.lights.at(0).kind);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->samples, 3);
    EXPECT_EQ(f->seed, 9u);
    EXPECT_EQ(f->table.u_cells, 2);
    EXPECT_EQ(f->table.phi_cells, 3);
    ASSERT_EQ(f->table.radiance.size(), 12u);
    // ((iv·nu + iu)·nθ + iθ)·nφ + iφ: (iu 1, iv 0, iθ 1, iφ 2) is entry 11.
    EXPECT_EQ(f->table.at(1, 0, 1, 2), (Rgb{11, 0.5, 22}));
    EXPECT_EQ(f->table.at(0, 0, 1, 0), (Rgb{3, 0.5, 6}));
}

TEST(LightFieldLoader, WriterRoundTrip) {
    const Scene s = parse_scene(field_scene().dump(), kLightFieldFile);
    const std::string text = write_scene_text(s);
    const Scene again = parse_scene(text, kLightFieldFile);
    EXPECT_EQ(write_scene_text(again), text);
    EXPECT_EQ(std::get<LightFieldLight>(again.lights[0].kind).table.radiance,
              std::get<LightFieldLight>(s.lights[0].kind).table.radiance);
}

TEST(LightFieldLoader, IsAVersion4Type) {
    json j = field_scene();
    j["crosscheck_scene"] = 3;
    expect_field_rejected(
        j, "/lights/0/type",
        "\"light_field\" is a light type of scene format version 4 (the scene says "
        "\"crosscheck_scene\": 3)");
}

TEST(LightFieldLoader, RejectsBadTables) {
    json j = field_scene();
    j["lights"][0]["table"]["radiance"].erase(11);
    expect_field_rejected(
        j, "/lights/0/table/radiance",
        "expected an array of 12 [r, g, b] entries (u_cells x v_cells x theta_cells "
        "x phi_cells)");
    j = field_scene();
    j["lights"][0]["table"]["radiance"][4][1] = -0.5;
    expect_field_rejected(j, "/lights/0/table/radiance/4/1",
                          "got -0.5, expected a number in [0, 1e6]");
    j = field_scene();
    j["lights"][0]["table"]["radiance"][7] = {1, 2};
    expect_field_rejected(j, "/lights/0/table/radiance/7", "an array of 3 finite numbers");
    j = field_scene();
    j["lights"][0]["table"]["radiance"][2][0] = "NaN";
    expect_field_rejected(j, "/lights/0/table/radiance/2/0", "a finite number");
    j = field_scene();
    j["lights"][0]["table"]["theta_cells"] = 0;
    expect_field_rejected(j, "/lights/0/table/theta_cells", "an integer in [1, 90]");
    j = field_scene();
    j["lights"][0]["table"]["phi_cells"] = 361;
    expect_field_rejected(j, "/lights/0/table/phi_cells", "an integer in [1, 360]");
    j = field_scene();
    j["lights"][0]["table"]["u_cells"] = 64;
    j["lights"][0]["table"]["v_cells"] = 64;
    j["lights"][0]["table"]["theta_cells"] = 90;
    expect_field_rejected(j, "/lights/0/table", "a table of at most 65536 entries");
    j = field_scene();
    j["lights"][0]["table"]["radiance"] = "table.exr";
    expect_field_rejected(j, "/lights/0/table/radiance", "expected an array of 12");
    j = field_scene();
    j["lights"][0]["table"].erase("radiance");
    expect_field_rejected(j, "/lights/0/table/radiance", "missing required key \"radiance\"");
    j = field_scene();
    j["lights"][0]["table"]["scale"] = 1;
    expect_field_rejected(j, "/lights/0/table/scale", "unknown key \"scale\"");
}

TEST(LightFieldLoader, RejectsBadRectangleAndInterpolation) {
    json j = field_scene();
    j["lights"][0]["interpolation"] = "linear";
    expect_field_rejected(j, "/lights/0/interpolation", "expected \"closest\"");
    j = field_scene();
    j["lights"][0].erase("interpolation");
    expect_field_rejected(j, "/lights/0/interpolation", "missing required key");
    j = field_scene();
    j["lights"][0]["axis2"] = {0.5, 0, 1.5};
    expect_field_rejected(j, "/lights/0/axis2", "perpendicular to axis1");
    j = field_scene();
    j["lights"][0]["samples"] = 0;
    expect_field_rejected(j, "/lights/0/samples", "an integer in [1, 256]");
    j = field_scene();
    j["lights"][0]["falloff"] = {{"type", "none"}};
    expect_field_rejected(j, "/lights/0/falloff", "unknown key \"falloff\"");
}

TEST(LightFieldLoader, NotWithTransmission) {
    json j = field_scene();
    j["max_trace_level"] = 2;
    j["materials"]["glass"] = {
        {"transmission",
         {{"color", {1, 1, 1}}, {"filter", 0}, {"transmit", 0.9}, {"conserve_energy", false}}}};
    j["objects"].push_back({{"name", "glass ball"},
                            {"type", "sphere"},
                            {"center", {0, 1, 0}},
                            {"radius", 0.5},
                            {"material", "glass"},
                            {"interior", {{"ior", 1.5}}}});
    expect_field_rejected(j, "/lights/0/type", "an area light in a scene with transmission");
}

}  // namespace
}  // namespace cc
