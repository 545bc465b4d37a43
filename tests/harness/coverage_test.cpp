// The coverage matrix's parts: each feature's probe scene loads and uses it, the registry refuses
// what it cannot hold to the code, and the generated lines of docs/scene-format.md are written
// once however often the page is annotated.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/sha256.h"
#include "harness/coverage/coverage_doc.h"
#include "harness/coverage/probe.h"
#include "harness/coverage/registry.h"
#include "scene/scene_error.h"
#include "tests/harness/temp_dir.h"

namespace cc {
// Named: the harness tests' unity batches have helpers of the same names.
namespace coverage_test {

const std::filesystem::path kSource = CROSSCHECK_SOURCE_DIR;

TEST(CoverageProbe, EveryFeaturesProbeLoadsAndUsesIt) {
    const ProbeFolder folder;
    for (const FeatureInfo& f : feature_table()) {
        const Feature one[] = {f.feature};
        const ProbeOutcome o = run_probe(probe_scene(one), folder);
        ASSERT_TRUE(o.accepted()) << f.id << ": " << o.loader_refusal;
        EXPECT_TRUE(o.features.has(f.feature)) << f.id;
    }
}

// The base scene is one both exporters reproduce: a refusal names the probe's feature.
TEST(CoverageProbe, TheBaseSceneIsExportedByEveryRenderer) {
    const ProbeFolder folder;
    const ProbeOutcome o = run_probe(probe_scene({}), folder);
    ASSERT_TRUE(o.accepted()) << o.loader_refusal;
    EXPECT_TRUE(o.exporter_refusals.empty()) << o.exporter_refusals.begin()->second;
}

TEST(CoverageProbe, AnObjectScopedPairLandsOnOneObject) {
    const ProbeFolder folder;
    const Feature pair[] = {Feature::kMeshObj, Feature::kTransparency};
    const ProbeOutcome o = run_probe(probe_scene(pair), folder);
    ASSERT_TRUE(o.accepted()) << o.loader_refusal;
    EXPECT_NE(o.exporter_refusals.at("povray").find("a transmitting mesh"), std::string::npos)
        << o.exporter_refusals.at("povray");
}

// A spot light is tried with each renderer's profile: each exporter takes one of them.
TEST(CoverageProbe, ASpotLightIsTriedWithEachRenderersProfile) {
    const ProbeFolder folder;
    const Feature spot[] = {Feature::kLightSpot};
    const ProbeOutcome o = probe_features(spot, folder);
    ASSERT_TRUE(o.accepted()) << o.loader_refusal;
    EXPECT_TRUE(o.exporter_refusals.empty()) << o.exporter_refusals.begin()->second;
    const Feature povray_only[] = {Feature::kSpotPovray};
    EXPECT_EQ(probe_features(povray_only, folder).exporter_refusals.count("blender"), 1u);
}

std::string registry_error(const std::string& text) {
    test::TempDir dir;
    const std::filesystem::path file = dir.path() / "registry.json";
    std::ofstream(file) << text;
    try {
        read_test_registry(file);
    } catch (const SceneError& e) {
        return e.json_path() + ": " + e.what();
    }
    return "accepted";
}

TEST(CoverageRegistry, RefusesUnknownIdsAndKinds) {
    const std::string suites =
        R"({"scene_suites": [{"folder": "scenes", "test": "{renderer}.{scene}", "how": "x"}],
            "measured_twin_tests": {}, "claims": [)";
    EXPECT_NE(registry_error(suites + R"({"test": "A.B", "kind": "closed form", "what": "w",
                                          "validates": ["lobe.nonexistent"]}]})")
                  .find("/claims/0/validates/0: "),
              std::string::npos);
    EXPECT_NE(registry_error(suites + R"({"test": "A.B", "kind": "a hunch", "what": "w",
                                          "validates": ["lobe.ggx"]}]})")
                  .find("/claims/0/kind: "),
              std::string::npos);
    EXPECT_EQ(registry_error(suites + R"({"test": "A.B", "kind": "closed form", "what": "w",
                                          "validates": ["gi+lobe.ggx", "lobe.ggx"]}]})"),
              "accepted");
}

TEST(CoverageRegistry, TheCommittedRegistryReads) {
    const TestRegistry r = read_test_registry(kSource / "tests/coverage/registry.json");
    EXPECT_FALSE(r.suites.empty());
    EXPECT_FALSE(r.claims.empty());
}

// A small matrix: the block under a feature's heading, written once.
TEST(CoverageDoc, AnnotatingTwiceIsAnnotatingOnce) {
    CoverageMatrix m;
    m.renderers = {"povray", "blender"};
    CoverageRow camera;
    camera.id = "camera.perspective";
    camera.title = "perspective camera";
    camera.section = "6-camera";
    camera.references["povray"].push_back({"a", "povray.a", false, ""});
    m.features.push_back(camera);
    const std::string page = "# T\n\n## 6. camera\n\nText.\n\n## 7. other\n\nMore.\n";
    const std::string once = annotate_scene_format(page, m);
    EXPECT_NE(once.find("<!-- coverage -->\n> Referenced by ([coverage matrix](coverage.md#6-"
                        "camera)):\n> - perspective camera (`camera.perspective`): POV-Ray 3.7\n"
                        "<!-- /coverage -->\n\nText."),
              std::string::npos)
        << once;
    EXPECT_EQ(annotate_scene_format(once, m), once);
    EXPECT_EQ(once.find("## 7. other\n\nMore."), once.find("## 7. other"));
    const std::string doc = coverage_markdown(m, once);
    EXPECT_NE(doc.find("### 6. camera\n"), std::string::npos) << doc;
}

}  // namespace coverage_test
}  // namespace cc
