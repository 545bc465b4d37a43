// The pieces of bench --perf's like-with-like pairs: POV-Ray's own times read from its
// statistics, and the generated scene written as files that render the image the in-memory scene
// renders. No timings are asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/integrator.h"
#include "harness/bench/scene_file.h"
#include "harness/common/generated_scenes.h"
#include "harness/references/povray_renderer.h"
#include "scene/scene_loader.h"
#include "temp_dir.h"

namespace cc {
namespace {

TEST(BenchPerf, PovrayTimesAreReadFromItsStatistics) {
    const std::string text =
        "Parser Time\n"
        "  Parse Time:       0 hours  0 minutes  0 seconds (0.003 seconds)\n"
        "              using 1 thread(s) with 0.001 CPU-seconds total\n"
        "  Bounding Time:    0 hours  0 minutes  0 seconds (0.125 seconds)\n"
        "Render Time:\n"
        "  Photon Time:      No photons\n"
        "  Radiosity Time:   No radiosity\n"
        "  Trace Time:       0 hours  0 minutes  1 seconds (1.004 seconds)\n"
        "              using 2 thread(s) with 0.447 CPU-seconds total\n";
    const PovrayTimes t = parse_povray_times(text);
    EXPECT_DOUBLE_EQ(t.parse, 0.003);
    EXPECT_DOUBLE_EQ(t.bounding, 0.125);
    EXPECT_DOUBLE_EQ(t.trace, 1.004);
    const PovrayTimes none = parse_povray_times("POV-Ray finished\n");
    EXPECT_EQ(none.trace, -1);
    EXPECT_EQ(none.parse, -1);
}

// The same scene up to its normals, which the file holds as float: the image to within a
// few float ulps (the process pair compares each side with POV-Ray on the loaded scene).
TEST(BenchPerf, GeneratedSceneFileRendersTheSameImageUpToFloatNormals) {
    const test::TempDir dir;
    const Scene scene = make_bench_scene(2000, 3, 48, 36);
    const auto file = write_bench_scene_file(scene, dir.path(), "bench");
    const Scene loaded = load_scene(file);
    ASSERT_EQ(loaded.lights.size(), 3u);
    ASSERT_EQ(loaded.objects.size(), 2u);
    const auto& mesh = std::get<TriangleMesh>(scene.objects[0].shape);
    const auto& back = std::get<TriangleMesh>(loaded.objects[0].shape);
    // The loader keeps a vertex per face corner: compare corner by corner.
    ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const Vec3 p = mesh.positions[mesh.triangles[t][k]];
            const Vec3 q = back.positions[back.triangles[t][k]];
            ASSERT_EQ(float(q.x), float(p.x));
            ASSERT_EQ(float(q.y), float(p.y));
            ASSERT_EQ(float(q.z), float(p.z));
            const Vec3 n = mesh.normals[mesh.triangles[t][k]];
            const Vec3 m = back.normals[back.triangles[t][k]];
            ASSERT_NEAR(m.x, n.x, 1e-7);
            ASSERT_NEAR(m.y, n.y, 1e-7);
            ASSERT_NEAR(m.z, n.z, 1e-7);
        }
    }
    const Image a = render(scene), b = render(loaded);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    double max_diff = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        max_diff = std::max(max_diff, double(std::abs(a.pixels[i] - b.pixels[i])));
    }
    EXPECT_LT(max_diff, 1e-5);
}

TEST(BenchPerf, SceneFileRefusesWhatGeneratedScenesDoNotHold) {
    const test::TempDir dir;
    Scene scene = make_bench_scene(200, 1, 8, 8);
    scene.image.supersampling = 2;
    EXPECT_THROW(write_bench_scene_file(scene, dir.path(), "x"), std::logic_error);
}

}  // namespace
}  // namespace cc
