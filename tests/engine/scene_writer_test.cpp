// The scene writer is the loader's inverse (scene/scene_writer.h): over every canonical scene,
// load → write → load gives the same model (the writer writes every field, so the same model
// writes the same text) and the engine renders the written scene bit for bit as the original.
#include "scene/scene_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "engine/integrator.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";

std::vector<std::filesystem::path> canonical_scenes() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

bool same_bits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

class SceneWriterRoundTrip : public testing::TestWithParam<std::filesystem::path> {};

TEST_P(SceneWriterRoundTrip, LoadWriteLoadIsTheSameSceneAndRender) {
    const Scene original = load_scene(GetParam());
    const std::string text = write_scene_text(original);
    const auto written = std::filesystem::path(testing::TempDir()) / GetParam().filename();
    write_scene(original, written);
    LoadOptions elsewhere;  // an environment's map keeps its folder (scene_writer.h)
    elsewhere.allow_paths_outside_scene_dir = true;
    const Scene reloaded = load_scene(written, elsewhere);
    EXPECT_EQ(write_scene_text(reloaded), text);
    EXPECT_TRUE(same_bits(render(reloaded), render(original)));
    std::filesystem::remove(written);
}

INSTANTIATE_TEST_SUITE_P(Canonical, SceneWriterRoundTrip, testing::ValuesIn(canonical_scenes()),
                         [](const testing::TestParamInfo<std::filesystem::path>& param) {
                             std::string name = param.param.stem().string();
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(SceneWriter, AChangedFieldChangesTheText) {
    Scene scene = load_scene(kScenes / "phong-ramp.json");
    const std::string before = write_scene_text(scene);
    scene.materials[0].highlight->exponent =
        std::nextafter(scene.materials[0].highlight->exponent, 1e9);
    EXPECT_NE(write_scene_text(scene), before);
}

}  // namespace
}  // namespace cc
