// The reference-renderer registry and the suite loader's check of meta.references (no renderer
// needed).
#include "harness/references/reference_renderer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/sha256.h"
#include "harness/references/suite.h"
#include "scene/scene_error.h"
#include "temp_dir.h"

namespace cc {
namespace {

const std::filesystem::path kRendererScenes =
    std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";

TEST(ReferenceRendererKinds, EveryNameTheFormatKnowsHasOneKind) {
    ASSERT_EQ(reference_renderer_kinds().size(), kReferenceRendererNames.size());
    for (std::size_t i = 0; i < kReferenceRendererNames.size(); ++i) {
        EXPECT_EQ(reference_renderer_kinds()[i].name, kReferenceRendererNames[i]);
        EXPECT_EQ(reference_renderer_kind(kReferenceRendererNames[i]).name,
                  kReferenceRendererNames[i]);
    }
    EXPECT_THROW(reference_renderer_kind("mitsuba"), std::invalid_argument);
}

// Every canonical scene loads with the renderers it declares.
TEST(SuiteScene, EveryCanonicalSceneDeclaresRenderersThatReproduceIt) {
    for (const auto& file : list_scenes(kRendererScenes)) {
        const Scene s = load_suite_scene(file);
        EXPECT_FALSE(s.meta.references.empty()) << file;
    }
}

// A declared renderer that cannot reproduce the scene is a load error at its pointer, naming the
// feature; the same scene without that renderer loads.
TEST(SuiteScene, ADeclaredRendererThatRefusesIsALoadError) {
    const test::TempDir dir;
    nlohmann::json j =
        nlohmann::json::parse(read_file_bytes(kRendererScenes / "blender-plastic.json"));
    j["meta"]["references"] = {"blender", "povray"};
    const auto file = dir.path() / "glossy.json";
    std::ofstream(file) << j.dump(2);
    try {
        load_suite_scene(file);
        ADD_FAILURE() << "accepted a glossy lobe for POV-Ray";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.json_path(), "/meta/references/1");
        EXPECT_EQ(e.file(), file.string());
        EXPECT_NE(std::string(e.what()).find("\"povray\" cannot reproduce this scene exactly"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("glossy"), std::string::npos) << e.what();
    }
    j["meta"]["references"] = {"blender"};
    std::ofstream(file) << j.dump(2);
    EXPECT_EQ(load_suite_scene(file).meta.references, std::vector<std::string>{"blender"});
}

}  // namespace
}  // namespace cc
