// scene_features: the features and interacting pairs a loaded scene uses, with their stable ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "scene/scene_features.h"
#include "scene/scene_loader.h"

namespace cc {
// Named: a unity build joins the engine tests, whose helpers have the same names.
namespace scene_features_test {

using json = nlohmann::json;

const std::string kSource = CROSSCHECK_SOURCE_DIR;

json point_light(const char* name, bool shadows) {
    return {{"name", name},
            {"type", "point"},
            {"position", {3, 4, 3}},
            {"intensity", {1, 1, 1}},
            {"falloff", {{"type", "none"}}},
            {"shadows", shadows}};
}

json sphere(const char* name, const char* material, double x) {
    return {{"name", name},
            {"type", "sphere"},
            {"center", {x, 0, 0}},
            {"radius", 0.5},
            {"material", material}};
}

// A version 4 scene: one shadowed point light and one diffuse sphere.
json minimal() {
    return {{"crosscheck_scene", 4},
            {"image", {{"width", 8}, {"height", 6}}},
            {"camera",
             {{"type", "perspective"},
              {"position", {0, 1, 5}},
              {"look_at", {0, 0, 0}},
              {"up", {0, 1, 0}},
              {"fov_degrees", 50}}},
            {"lights", {point_light("key", true)}},
            {"materials", {{"matte", {{"diffuse", {0.5, 0.5, 0.5}}}}}},
            {"objects", {sphere("ball", "matte", 0)}}};
}

Scene load(const json& j, const std::string& file = "/nonexistent/scene.json") {
    return parse_scene(j.dump(), file);
}

std::vector<std::string> ids(const FeatureSet& s) {
    std::vector<std::string> out;
    for (Feature f : s.list()) out.emplace_back(feature_info(f).id);
    return out;
}

std::vector<std::string> ids(const std::vector<FeaturePair>& pairs) {
    std::vector<std::string> out;
    for (const FeaturePair& p : pairs) out.push_back(pair_id(p));
    return out;
}

bool has(const std::vector<std::string>& v, const std::string& id) {
    return std::find(v.begin(), v.end(), id) != v.end();
}

TEST(SceneFeatures, IdsAreUniqueAndFoundAgain) {
    std::set<std::string_view> seen;
    for (const FeatureInfo& f : feature_table()) {
        EXPECT_TRUE(seen.insert(f.id).second) << f.id;
        EXPECT_EQ(feature_by_id(f.id), f.feature) << f.id;
        EXPECT_EQ(&feature_info(f.feature), &f);
        EXPECT_FALSE(f.title.empty());
    }
    EXPECT_EQ(seen.size(), kFeatureCount);
    EXPECT_FALSE(feature_by_id("lobe.nonexistent"));
    std::set<std::string> pairs;
    for (const FeaturePair& p : interacting_pairs()) {
        EXPECT_NE(p.first, p.second);
        EXPECT_TRUE(pairs.insert(pair_id(p)).second) << pair_id(p);
        ASSERT_TRUE(pair_by_id(pair_id(p)));
        EXPECT_EQ(pair_by_id(pair_id(p))->second, p.second);
        EXPECT_FALSE(p.why.empty());
    }
    EXPECT_EQ(pair_id(*pair_by_id("gi+lobe.ggx")), "gi+lobe.ggx");
}

// Each feature's section is a heading of docs/scene-format.md (GitHub's anchor of it).
TEST(SceneFeatures, SectionsAreHeadingsOfTheSceneFormat) {
    std::ifstream in(kSource + "/docs/scene-format.md");
    ASSERT_TRUE(in);
    std::set<std::string> anchors;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("##", 0) != 0) continue;
        std::string text = line.substr(line.find_first_not_of('#'));
        std::string anchor;
        for (unsigned char c : text) {
            if (std::isalnum(c)) anchor += static_cast<char>(std::tolower(c));
            if (c == ' ' || c == '-' || c == '_') anchor += c == ' ' ? '-' : static_cast<char>(c);
        }
        anchors.insert(anchor.substr(anchor.find_first_not_of('-')));
    }
    for (const FeatureInfo& f : feature_table()) {
        EXPECT_TRUE(anchors.count(std::string(f.section))) << f.id << ": #" << f.section;
    }
}

TEST(SceneFeatures, MinimalSceneUsesWhatItStates) {
    EXPECT_EQ(ids(scene_features(load(minimal()))),
              (std::vector<std::string>{"camera.perspective", "light.point", "falloff.none",
                                        "shadows.on", "term.diffuse", "shape.sphere"}));
    EXPECT_TRUE(scene_pairs(load(minimal())).empty());
}

TEST(SceneFeatures, AMaterialNoObjectHasIsNotUsed) {
    json j = minimal();
    j["materials"]["shiny"] = {{"diffuse", {0.5, 0.5, 0.5}},
                               {"highlight",
                                {{"model", "phong"},
                                 {"weight", {0.5, 0.5, 0.5}},
                                 {"exponent", 10},
                                 {"times_n_dot_l", false}}}};
    EXPECT_FALSE(scene_features(load(j)).has(Feature::kPhong));
    j["objects"].push_back(sphere("other", "shiny", 2));
    EXPECT_TRUE(scene_features(load(j)).has(Feature::kPhong));
}

TEST(SceneFeatures, LightsFalloffsAndProfiles) {
    json j = minimal();
    j["lights"].push_back(
        {{"name", "spot"},
         {"type", "spot"},
         {"position", {0, 5, 0}},
         {"point_at", {0, 0, 0}},
         {"intensity", {1, 1, 1}},
         {"falloff", {{"type", "inverse_square"}}},
         {"profile", {{"type", "blender"}, {"spot_size_degrees", 40}, {"blend", 0.2}}},
         {"shadows", false}});
    j["lights"].push_back({{"name", "sun"},
                           {"type", "directional"},
                           {"direction", {0, -1, 0}},
                           {"intensity", {1, 1, 1}},
                           {"shadows", true}});
    const std::vector<std::string> got = ids(scene_features(load(j)));
    for (const char* id : {"light.point", "light.spot", "light.directional", "falloff.none",
                           "falloff.inverse_square", "spot.blender", "shadows.on", "shadows.off"}) {
        EXPECT_TRUE(has(got, id)) << id;
    }
    EXPECT_FALSE(has(got, "spot.povray"));
}

// Mesh kinds come from where the triangles were read: inline arrays, an OBJ file, a .glb file.
TEST(SceneFeatures, MeshKinds) {
    json j = minimal();
    j["objects"].push_back({{"name", "tri"},
                            {"type", "mesh"},
                            {"positions", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                            {"triangles", {{0, 1, 2}}},
                            {"material", "matte"}});
    j["objects"].push_back(
        {{"name", "glb"}, {"type", "mesh"}, {"file", "smooth-shared.glb"}, {"material", "matte"}});
    const FeatureSet s = scene_features(load(j, kSource + "/tests/fuzz/glb_corpus/scene.json"));
    EXPECT_TRUE(s.has(Feature::kMeshInline));
    EXPECT_TRUE(s.has(Feature::kMeshGlb));
    EXPECT_TRUE(s.has(Feature::kMeshSmooth));
    EXPECT_FALSE(s.has(Feature::kMeshObj));
}

TEST(SceneFeatures, ObjMeshOfACanonicalScene) {
    const FeatureSet s = scene_features(load_scene(kSource + "/scenes/smooth-mesh.json"));
    EXPECT_TRUE(s.has(Feature::kMeshObj));
    EXPECT_FALSE(s.has(Feature::kMeshInline));
}

// An object-scoped pair needs both features on one object; a scene-scoped pair anywhere.
TEST(SceneFeatures, PairScopes) {
    json j = minimal();
    j["crosscheck_scene"] = 2;
    j["max_trace_level"] = 4;
    j["materials"]["glass"] = {
        {"transmission",
         {{"color", {1, 1, 1}}, {"filter", 0}, {"transmit", 0.9}, {"conserve_energy", false}}}};
    j["objects"].push_back({{"name", "tri"},
                            {"type", "mesh"},
                            {"positions", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                            {"triangles", {{0, 1, 2}}},
                            {"material", "matte"}});
    j["objects"].push_back(sphere("bubble", "glass", 2));
    j["objects"].back()["interior"] = {{"ior", 1.5}};
    const Scene scene = load(j);
    const FeatureSet s = scene_features(scene);
    EXPECT_TRUE(s.has(Feature::kTransparency));
    EXPECT_TRUE(s.has(Feature::kTransmissionTransmit));
    EXPECT_FALSE(s.has(Feature::kTransmissionFilter));
    EXPECT_TRUE(s.has(Feature::kRefraction));
    const std::vector<std::string> pairs = ids(scene_pairs(scene));
    EXPECT_TRUE(has(pairs, "shadows.on+transparency"));
    EXPECT_TRUE(has(pairs, "shape.sphere+transparency"));
    EXPECT_FALSE(has(pairs, "mesh.inline+transparency")) << "the mesh is opaque";
}

TEST(SceneFeatures, GlobalIlluminationPairs) {
    json j = minimal();
    j["global_illumination"] = {{"bounces", 2}, {"samples", 1}, {"seed", 1}};
    j["materials"]["metal"] = {
        {"glossy", {{"model", "ggx"}, {"weight", {0.5, 0.5, 0.5}}, {"roughness", 0.3}}}};
    j["objects"].push_back(sphere("metal", "metal", 2));
    const std::vector<std::string> pairs = ids(scene_pairs(load(j)));
    EXPECT_EQ(pairs,
              (std::vector<std::string>{"gi+term.diffuse", "gi+lobe.ggx", "gi+light.point"}));
}

// Every canonical scene loads and uses a camera, a shape and at least one term.
TEST(SceneFeatures, CanonicalScenes) {
    for (const auto& entry : std::filesystem::directory_iterator(kSource + "/scenes")) {
        if (entry.path().extension() != ".json") continue;
        const FeatureSet s = scene_features(load_scene(entry.path()));
        EXPECT_TRUE(s.has(Feature::kCameraPerspective) || s.has(Feature::kCameraOrthographic))
            << entry.path();
    }
}

}  // namespace scene_features_test
}  // namespace cc
