// The physical profile (scene/physical_profile.h, docs/scene-format.md §1.7): each feature a
// physically based renderer does not share keeps a scene out, named; each it shares keeps it in.
// And the canonical suite's profile.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/physical_profile.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

// In the profile: Lambert and a weighted highlight under an inverse-square point light that
// casts shadows.
json physical_scene() {
    return {{"crosscheck_scene", 2},
            {"image", {{"width", 8}, {"height", 6}}},
            {"camera",
             {{"type", "perspective"},
              {"position", {0, 1, 5}},
              {"look_at", {0, 0, 0}},
              {"up", {0, 1, 0}},
              {"fov_degrees", 50}}},
            {"lights",
             {{{"name", "key"},
               {"type", "point"},
               {"position", {2, 4, 3}},
               {"intensity", {10, 10, 10}},
               {"falloff", {{"type", "inverse_square"}}},
               {"shadows", true}}}},
            {"materials",
             {{"white",
               {{"diffuse", {0.8, 0.8, 0.8}},
                {"highlight",
                 {{"model", "phong"},
                  {"weight", {0.2, 0.2, 0.2}},
                  {"exponent", 20},
                  {"times_n_dot_l", true}}}}}}},
            {"objects",
             {{{"name", "ball"},
               {"type", "sphere"},
               {"center", {0, 0, 0}},
               {"radius", 1},
               {"material", "white"}}}}};
}

std::vector<std::string> features_of(const json& j) {
    return non_physical_features(parse_scene(j.dump(), "/nonexistent/scene.json"));
}

TEST(PhysicalProfile, InverseSquareLambertAndWeightedHighlightAreIn) {
    EXPECT_EQ(features_of(physical_scene()), std::vector<std::string>{});
}

struct Case {
    const char* name;
    std::function<void(json&)> edit;
    const char* feature;  // the sentence naming it; empty: the edit keeps the scene in
};

// The key light as a spot light aimed at the ball, with this profile.
std::function<void(json&)> spot(const json& profile) {
    return [profile](json& j) {
        j["lights"][0]["type"] = "spot";
        j["lights"][0]["point_at"] = {0, 0, 0};
        j["lights"][0]["profile"] = profile;
    };
}

json povray_profile(double tightness) {
    return {{"type", "povray"},
            {"radius_degrees", 20},
            {"falloff_degrees", 30},
            {"tightness", tightness}};
}

// The ball as glass whose interior fades with this power.
std::function<void(json&)> glass(double fade_power) {
    return [fade_power](json& j) {
        j["max_trace_level"] = 4;
        j["materials"]["white"]["transmission"] = {
            {"color", {1, 1, 1}}, {"filter", 0}, {"transmit", 0.9}, {"conserve_energy", false}};
        j["materials"]["white"]["diffuse"] = {0.1, 0.1, 0.1};
        j["objects"][0]["interior"] = {
            {"ior", 1.5},
            {"fade", {{"distance", 1}, {"power", fade_power}, {"color", {0.9, 0.8, 0.7}}}}};
    };
}

const Case kCases[] = {
    {"falloff_none",
     [](json& j) {
         j["lights"][0]["falloff"] = {{"type", "none"}};
     },
     "falloff.none: a positional light that does not fall off, not 1/d²"},
    {"povray_fade",
     [](json& j) {
         j["lights"][0]["falloff"] = {{"type", "povray_fade"}, {"distance", 3}, {"power", 2}};
     },
     "falloff.povray_fade: POV-Ray's fade, not 1/d²"},
    {"no_shadows", [](json& j) { j["lights"][0]["shadows"] = false; },
     "shadows.off: a light that casts no shadows (a physical emitter's visibility is not a "
     "switch)"},
    {"unweighted_highlight",
     [](json& j) { j["materials"]["white"]["highlight"]["times_n_dot_l"] = false; },
     "lobe.phong: material 'white' without ⟨N·L⟩"},
    {"ambient",
     [](json& j) {
         j["ambient_light"] = {0.1, 0.1, 0.1};
         j["materials"]["white"]["ambient"] = {0.2, 0.2, 0.2};
     },
     "term.ambient: light from nowhere, in place of the indirect light"},
    {"ambient_light_no_material_uses",
     [](json& j) {
         j["ambient_light"] = {0.1, 0.1, 0.1};
     },
     ""},
    {"ambient_material_no_object_uses",
     [](json& j) {
         j["ambient_light"] = {0.1, 0.1, 0.1};
         j["materials"]["unused"] = {{"ambient", {0.2, 0.2, 0.2}}};
     },
     ""},
    {"background",
     [](json& j) {
         j["background"] = {0.1, 0.2, 0.3};
     },
     "background: a colour rays see that lights no surface"},
    {"black_background",
     [](json& j) {
         j["background"] = {0, 0, 0};
     },
     ""},
    {"povray_spot_tightness_2", spot(povray_profile(2)),
     "spot.povray: light 'key' at tightness 2, not 0"},
    {"povray_spot_tightness_0", spot(povray_profile(0)), ""},
    {"blender_spot", spot({{"type", "blender"}, {"spot_size_degrees", 60}, {"blend", 0.3}}), ""},
    {"directional",
     [](json& j) {
         j["lights"][0] = {{"name", "sun"},
                           {"type", "directional"},
                           {"direction", {0, -1, 0}},
                           {"intensity", {1, 1, 1}},
                           {"shadows", true}};
     },
     ""},
    {"grid_area",
     [](json& j) {
         j["lights"][0] = {{"name", "panel"},
                           {"type", "grid_area"},
                           {"center", {0, 4, 0}},
                           {"axis1", {1, 0, 0}},
                           {"axis2", {0, 0, 1}},
                           {"samples1", 3},
                           {"samples2", 3},
                           {"intensity", {1, 1, 1}},
                           {"falloff", {{"type", "inverse_square"}}},
                           {"shadows", true}};
     },
     "light.grid_area: shaded from its centre, only its shadows spread"},
    {"rect_area",
     [](json& j) {
         j["lights"][0] = {{"name", "panel"},    {"type", "rect_area"},    {"center", {0, 4, 0}},
                           {"axis1", {1, 0, 0}}, {"axis2", {0, 0, -1}},    {"samples", 2},
                           {"seed", 1},          {"intensity", {1, 1, 1}}, {"shadows", true}};
     },
     ""},
    {"mirror_and_glossy",
     [](json& j) {
         j["max_trace_level"] = 2;
         j["materials"]["white"]["mirror"] = {0.5, 0.5, 0.5};
         j["materials"]["white"]["glossy"] = {
             {"model", "ggx"}, {"weight", {0.3, 0.3, 0.3}}, {"roughness", 0.4}};
     },
     ""},
    {"glass_beer_lambert", glass(1001), ""},
    {"glass_rational_fade", glass(2),
     "interior.fade.rational: POV-Ray's rational fade, not Beer–Lambert absorption"},
};

class PhysicalProfileFeature : public testing::TestWithParam<Case> {};

TEST_P(PhysicalProfileFeature, IsNamedOrKeepsTheSceneIn) {
    json j = physical_scene();
    GetParam().edit(j);
    const std::vector<std::string> features = features_of(j);
    if (std::string(GetParam().feature).empty()) {
        EXPECT_EQ(features, std::vector<std::string>{});
    } else {
        EXPECT_EQ(features, std::vector<std::string>{GetParam().feature});
    }
}

INSTANTIATE_TEST_SUITE_P(Features, PhysicalProfileFeature, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& p) { return p.param.name; });

// Every cause is named: the features that alone keep a scene out first, then the refinements.
TEST(PhysicalProfile, NamesEveryFeature) {
    json j = physical_scene();
    j["lights"][0]["falloff"] = {{"type", "none"}};
    j["lights"][0]["shadows"] = false;
    j["materials"]["white"]["highlight"]["times_n_dot_l"] = false;
    EXPECT_EQ(features_of(j),
              (std::vector<std::string>{
                  "falloff.none: a positional light that does not fall off, not 1/d²",
                  "shadows.off: a light that casts no shadows (a physical emitter's visibility is "
                  "not a switch)",
                  "lobe.phong: material 'white' without ⟨N·L⟩"}));
}

// The canonical scenes in the profile (report --profile physical), read from their models.
TEST(PhysicalProfile, CanonicalSuite) {
    const std::filesystem::path dir = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";
    std::vector<std::string> in;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        if (in_physical_profile(load_scene(entry.path()))) in.push_back(entry.path().stem());
    }
    std::sort(in.begin(), in.end());
    EXPECT_EQ(in, (std::vector<std::string>{"blender-area-light",
                                            "blender-ashikhmin-shirley",
                                            "blender-beckmann",
                                            "blender-ggx-ramp",
                                            "blender-lambert-point",
                                            "blender-lambert-spot",
                                            "blender-lambert-sun",
                                            "blender-mesh",
                                            "blender-mirror",
                                            "blender-multi-light",
                                            "blender-plastic",
                                            "camera-calibration",
                                            "cornell-box-1",
                                            "cornell-box-2",
                                            "cornell-box-8",
                                            "env-beckmann-ashikhmin-forest",
                                            "env-gi",
                                            "env-glossy-forest",
                                            "env-glossy-sunset",
                                            "env-lambert-bsdf-city",
                                            "env-lambert-forest",
                                            "env-lambert-sunset",
                                            "env-mirror",
                                            "gi-ashikhmin",
                                            "gi-glossy",
                                            "gi-lightfield-box",
                                            "gi-point-sun-spot",
                                            "hard-shadows-directional",
                                            "lightfield-panel",
                                            "physical-mirrors-point",
                                            "physical-shadows-point",
                                            "physical-spot-cycles",
                                            "physical-spot-povray"}));
}

}  // namespace
}  // namespace cc
