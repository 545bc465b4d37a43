// Measured materials against the analytic lobes they tabulate: the engine's render of a scene's
// measured twin (tests/measured/measured_twin.h) is within the tabulation bound of its render of
// the analytic scene at every pixel, the bound is small beside the image, and tables 1 % off in
// scale or roughness fail; unmeasured entries read as zero.
#include <gtest/gtest.h>

#include "scene/scene_writer.h"
#include "tests/measured/measured_twin.h"

namespace cc {
namespace {

// The twin with every measured lobe reading `table_of(lobe)` instead of its own table.
Scene with_tables(const MeasuredTwin& twin,
                  const std::function<MerlTable(const Glossy&)>& table_of) {
    Scene s = twin.measured;
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        if (s.materials[i].measured) {
            s.materials[i].measured->table =
                std::make_shared<const MerlTable>(table_of(*twin.analytic.materials[i].glossy));
        }
    }
    return s;
}

BoundCheck check_twin(MeasuredTwin& twin, const Scene& measured, const char* label) {
    const BoundCheck c = check_bound(render(measured), render(twin.analytic), twin.bound());
    print_bound_check(label, c);
    return c;
}

// The committed scene is the twin the tests build from blender-ggx-ramp.
TEST(MeasuredTwin, CanonicalSceneIsTheTwinOfTheGgxRamp) {
    auto committed = nlohmann::json::parse(read_file_bytes(
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "tests/measured/measured-ggx-ramp.json"));
    auto twin = measured_twin_json(canonical_scene("blender-ggx-ramp"), "trilinear");
    committed.erase("$schema");  // relative to each file's folder
    twin.erase("$schema");
    EXPECT_EQ(committed, twin);
}

class GgxTwin : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const auto file = canonical_scene("blender-ggx-ramp");
        twin_ = make_test_twin(file, measured_twin_json(file, "trilinear")).release();
    }
    static void TearDownTestSuite() {
        delete twin_;
        twin_ = nullptr;
    }
    static TestTwin* twin_;
};
TestTwin* GgxTwin::twin_ = nullptr;

TEST_F(GgxTwin, TrilinearIsWithinTheBoundEverywhere) {
    const BoundCheck c = check_twin(*twin_, twin_->measured, "ggx-ramp trilinear");
    EXPECT_EQ(c.over, 0);
    EXPECT_GT(c.max_difference, 0);
    EXPECT_LT(c.max_bound, 0.05 * c.max_value);
}

// A table 1 % too bright or too dark, or tabulated at 1.01 × roughness, leaves the bound.
TEST_F(GgxTwin, TablesOnePercentOffFail) {
    for (const double k : {1.01, 0.99}) {
        const Scene scaled = with_tables(*twin_, [k](const Glossy& g) {
            MerlTable t = tabulate(g);
            for (double& v : t.stored) v *= k;
            return t;
        });
        const std::string label = "ggx-ramp trilinear, table scale " + std::to_string(k);
        EXPECT_GT(check_twin(*twin_, scaled, label.c_str()).over, 0);
    }
    const Scene rougher = with_tables(*twin_, [](Glossy g) {
        const double r = *g.roughness * 1.01;
        g.alpha_x = g.alpha_y = r * r;
        return tabulate(g);
    });
    EXPECT_GT(check_twin(*twin_, rougher, "ggx-ramp trilinear, roughness x 1.01").over, 0);
}

// A table whose entries at θ_d ≥ 12° (index 12 and up) are unmeasured renders as the table
// with zeros there, bit for bit, and finite.
TEST_F(GgxTwin, UnmeasuredEntriesRenderAsZero) {
    const auto mark = [](double value) {
        return [value](const Glossy& g) {
            MerlTable t = tabulate(g);
            for (int i = 0; i < kMerlThetaHalf; ++i) {
                for (int j = 12; j < kMerlThetaDiff; ++j) {
                    for (int k = 0; k < kMerlPhiDiff; ++k) {
                        for (int c = 0; c < 3; ++c) t.stored[3 * merl_cell(i, j, k) + c] = value;
                    }
                }
            }
            return t;
        };
    };
    const Image unmeasured = render(with_tables(*twin_, mark(-1)));
    const Image zero = render(with_tables(*twin_, mark(0)));
    EXPECT_EQ(unmeasured.pixels, zero.pixels);
    for (const float v : unmeasured.pixels) ASSERT_TRUE(std::isfinite(v));
    EXPECT_NE(unmeasured.pixels, render(twin_->measured).pixels);  // the marked cells are seen
}

// The writer names the table by its absolute path; loading what it writes gives the same scene
// and the same render, bit for bit. The twin's tables are in memory: written here, beside its
// scene file, where the written scene names them.
TEST_F(GgxTwin, WriterRoundTripsTheMeasuredScene) {
    write_measured_twin_tables(*twin_, twin_->dir.path());
    const std::string text = write_scene_text(twin_->measured);
    const auto written = twin_->dir.path() / "written" / "twin.json";
    std::filesystem::create_directories(written.parent_path());
    write_scene(twin_->measured, written);
    LoadOptions elsewhere;
    elsewhere.allow_paths_outside_scene_dir = true;
    const Scene reloaded = load_scene(written, elsewhere);
    EXPECT_EQ(write_scene_text(reloaded), text);
    EXPECT_EQ(render(reloaded).pixels, render(twin_->measured).pixels);
}

TEST(MeasuredTwin, NearestLookupIsWithinItsBound) {
    const auto file = canonical_scene("blender-ggx-ramp");
    const auto twin = make_test_twin(file, measured_twin_json(file, "nearest"));
    const BoundCheck c = check_twin(*twin, twin->measured, "ggx-ramp nearest (MERL's lookup)");
    EXPECT_EQ(c.over, 0);
    EXPECT_GT(c.max_difference, 0);
}

TEST(MeasuredTwin, BeckmannTrilinearIsWithinTheBound) {
    const auto file = canonical_scene("blender-beckmann");
    const auto twin = make_test_twin(file, measured_twin_json(file, "trilinear"));
    const BoundCheck c = check_twin(*twin, twin->measured, "beckmann trilinear");
    EXPECT_EQ(c.over, 0);
    EXPECT_LT(c.max_bound, 0.05 * c.max_value);
}

// Ward (no Cycles lobe): the GGX ramp's spheres with isotropic Ward lobes, α = roughness².
TEST(MeasuredTwin, WardTrilinearIsWithinTheBound) {
    test::TempDir dir;
    nlohmann::json j = nlohmann::json::parse(read_file_bytes(canonical_scene("blender-ggx-ramp")));
    for (auto& [name, m] : j["materials"].items()) {
        if (!m.contains("glossy")) continue;
        const double r = m["glossy"]["roughness"].get<double>();
        m["glossy"] = {{"model", "ward"},
                       {"weight", m["glossy"]["weight"]},
                       {"alpha_x", r * r},
                       {"alpha_y", r * r},
                       {"tangent", {1, 0, 0}}};
    }
    const auto file = dir.path() / "ward-ramp.json";
    write_text_file(file, j.dump());
    const auto twin = make_test_twin(file, measured_twin_json(file, "trilinear"));
    const BoundCheck c = check_twin(*twin, twin->measured, "ward-ramp trilinear");
    EXPECT_EQ(c.over, 0);
    EXPECT_LT(c.max_bound, 0.05 * c.max_value);
}

// Grazing directions, at the table's θ edges: a GGX floor seen from 0.05 above it out to 40 units
// (view angles to 89.9°), under a light 0.1 above it on the camera's side (θ_h to the last cell)
// and one 0.2 above it beyond the floor's far edge (V and L grazing from opposite sides: θ_d to
// the last cell). Finite everywhere, and within the bound.
TEST(MeasuredTwin, GrazingFloorIsFiniteAndWithinTheBound) {
    test::TempDir dir;
    const nlohmann::json analytic = nlohmann::json::parse(R"({
      "crosscheck_scene": 1,
      "image": {"width": 64, "height": 32},
      "camera": {"type": "perspective", "position": [0, 0.05, 0], "look_at": [0, 0.04, -10],
                 "up": [0, 1, 0], "fov_degrees": 60},
      "lights": [{"name": "low", "type": "point", "position": [3, 0.1, -20],
                  "intensity": [50, 50, 50], "falloff": {"type": "none"}, "shadows": true},
                 {"name": "ahead", "type": "point", "position": [0, 0.2, -80],
                  "intensity": [50, 50, 50], "falloff": {"type": "none"}, "shadows": true}],
      "materials": {"floor": {"glossy": {"model": "ggx", "weight": [1, 1, 1], "roughness": 0.5}}},
      "objects": [{"name": "floor", "type": "mesh",
                   "positions": [[-40, 0, 1], [40, 0, 1], [40, 0, -40], [-40, 0, -40]],
                   "triangles": [[0, 1, 2], [0, 2, 3]], "material": "floor"}]
    })");
    const auto file = dir.path() / "grazing-floor.json";
    write_text_file(file, analytic.dump());
    const auto twin = make_test_twin(file, measured_twin_json(file, "trilinear"));
    const Image image = render(twin->measured);
    double u_max = 0, v_max = 0;
    for (const float v : image.pixels) ASSERT_TRUE(std::isfinite(v));
    // The largest index coordinates the floor's queries reach, from the camera's corner rays.
    for (const Vec3& light : {Vec3{3, 0.1, -20}, Vec3{0, 0.2, -80}}) {
        for (const double x : {-1.0, 0.0, 1.0}) {
            const Vec3 p{x * 40 * 0.577, 0, -40};
            const Vec3 V = normalize(Vec3{0, 0.05, 0} - p), L = normalize(light - p);
            const MerlIndex q = merl_index(merl_coordinates({0, 1, 0}, V, L));
            u_max = std::max(u_max, q.u);
            v_max = std::max(v_max, q.v);
        }
    }
    std::printf("grazing floor: index coordinates up to u %.2f, v %.2f\n", u_max, v_max);
    EXPECT_GT(u_max, 89);  // the last θ_h cell
    EXPECT_GT(v_max, 89);  // the last θ_d cell
    const BoundCheck c = check_twin(*twin, twin->measured, "grazing floor trilinear");
    EXPECT_EQ(c.over, 0);
    EXPECT_GT(c.max_value, 0);
}

}  // namespace
}  // namespace cc
