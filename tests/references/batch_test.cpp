// Batched reference renders give the images single renders give, bit for bit: a Blender job
// after other jobs in the same process, and POV-Ray with one thread or two (the parallel
// `refs` runs one POV-Ray per core with one thread each). Needs POV-Ray and Blender; each test
// skips itself when its renderer is absent.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "../harness/temp_dir.h"
#include "harness/process/subprocess.h"
#include "harness/references/blender_renderer.h"
#include "harness/references/povray_renderer.h"
#include "harness/references/suite.h"

namespace cc {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";

bool same_bits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

TEST(BlenderBatch, AJobsImageDoesNotDependOnTheJobsBeforeIt) {
    if (!find_executable("blender")) GTEST_SKIP() << "blender is not on PATH";
    const Scene glossy = load_suite_scene(kScenes / "blender-plastic.json");
    const Scene mirror = load_suite_scene(kScenes / "blender-mirror.json");
    const Scene two_lights = load_suite_scene(kScenes / "blender-multi-light.json");
    BlenderOptions o;
    const auto alone = render_blender_references({&two_lights}, o);
    const auto after = render_blender_references({&glossy, &mirror, &two_lights}, o);
    ASSERT_TRUE(alone[0].reference) << alone[0].failure;
    ASSERT_TRUE(after[2].reference) << after[2].failure;
    EXPECT_TRUE(
        same_bits(alone[0].reference->reference.image, after[2].reference->reference.image));
    // The batch really held the other scenes' jobs, in one process.
    ASSERT_TRUE(after[0].reference && after[1].reference);
    EXPECT_EQ(after[2].reference->reference.provenance["commands"].size(), 1u);
    EXPECT_EQ(after[2].reference->reference.provenance["jobs"].size(), two_lights.lights.size());
}

TEST(BlenderBatch, AFailingBatchFailsEveryItsSceneWithBlendersMessage) {
    BlenderOptions o;
    o.executable = "/nonexistent/blender";
    const Scene mirror = load_suite_scene(kScenes / "blender-mirror.json");
    const auto out = render_blender_references({&mirror}, o);
    EXPECT_FALSE(out[0].reference);
    EXPECT_NE(out[0].failure.find("not found"), std::string::npos) << out[0].failure;
}

// A batch that fails names the job it was running, with the renderer's stderr.
TEST(BlenderBatch, AFailureNamesTheJobItHappenedIn) {
    const test::TempDir dir;
    const auto fake = dir.path() / "failing-blender";
    std::ofstream(fake) << "#!/bin/sh\n"
                           "[ \"$2\" = --version ] && { echo 'Blender 3.4.1'; exit 0; }\n"
                           "echo 'crosscheck-blender: job 0'; echo 'crosscheck-blender: job 1'\n"
                           "echo 'render_scene.py: out of memory' >&2; exit 1\n";
    std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
    BlenderOptions o;
    o.executable = fake.string();
    const Scene two_lights = load_suite_scene(kScenes / "blender-multi-light.json");
    const auto out = render_blender_references({&two_lights}, o);
    ASSERT_FALSE(out[0].reference);
    EXPECT_NE(out[0].failure.find("job 2 of 3: blender-multi-light: blender, light blue-sun"),
              std::string::npos)
        << out[0].failure;
    EXPECT_NE(out[0].failure.find("out of memory"), std::string::npos) << out[0].failure;
}

TEST(PovrayThreads, OneThreadOrTwoGiveTheSameImage) {
    if (!find_executable("povray")) GTEST_SKIP() << "povray is not on PATH";
    // The soft shadows: POV-Ray's last-occluder cache is the one state its threads could share.
    const Scene scene = load_suite_scene(kScenes / "area-light-soft-shadows.json");
    PovrayOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(same_bits(render_povray_reference(scene, one).image,
                          render_povray_reference(scene, two).image));
}

}  // namespace
}  // namespace cc
