// Tolerances must discriminate: a small change of one parameter of a canonical scene, or a
// deliberate engine bug, makes its comparison with the committed POV-Ray reference fail, while
// the unchanged scene passes. One case per shading term, plus light, camera and clamp faults.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/sha256.h"
#include "engine/integrator.h"
#include "harness/compare/edges.h"
#include "harness/compare/scene_check.h"
#include "harness/store/reference_store.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

const std::filesystem::path kSource = CROSSCHECK_SOURCE_DIR;

struct Case {
    const char* name;
    const char* scene;
    std::function<void(json&)> edit;  // changes the scene; may be empty
    FaultInjection fault;             // or breaks the engine
};

// Test names and CTest names show the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

// The case's scene (edited), its committed POV-Ray reference and the engine's render of it
// (with the case's fault).
struct Rendered {
    Scene scene;
    Reference reference;
    Image engine;
};

Rendered render_case(const Case& c) {
    const auto file = kSource / "scenes" / (std::string(c.scene) + ".json");
    json j = json::parse(read_file_bytes(file));
    if (c.edit) c.edit(j);
    Scene scene = parse_scene(j.dump(), file);
    auto reference = read_reference(reference_paths(kSource / "references", "povray", c.scene));
    if (!reference) throw std::runtime_error(std::string("no POV-Ray reference for ") + c.scene);
    RenderOptions options;
    options.fault = c.fault;
    Image engine = render(scene, options);
    return {std::move(scene), std::move(*reference), std::move(engine)};
}

// Under the scene's tolerance, with the pixels POV-Ray's shadow cache explains excused as the
// report excuses them.
Verdict verdict_of(const Case& c) {
    const Rendered r = render_case(c);
    return check_against(r.scene, r.engine, r.reference, known_bound(r.scene, "povray"))
        .result.verdict;
}

// Moves a point away from `from` so that its distance grows by 1%.
void move_one_percent(json& p, const Vec3& from) {
    const Vec3 v{p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    const Vec3 moved = from + (v - from) * 1.01;
    p = {moved.x, moved.y, moved.z};
}

// The object of the scene named `name`.
json& object_named(json& j, const std::string& name) {
    for (json& o : j["objects"]) {
        if (o["name"] == name) return o;
    }
    throw std::runtime_error("no object " + name);
}

class Discrimination : public testing::TestWithParam<Case> {};

TEST_P(Discrimination, PerturbationFails) {
    const Case& c = GetParam();
    EXPECT_EQ(verdict_of({c.name, c.scene, {}, {}}), Verdict::kPass) << "unchanged " << c.scene;
    EXPECT_EQ(verdict_of(c), Verdict::kFail) << c.name << " was not caught";
}

const Case kCases[] = {
    {"ambient_rho_a_plus_1pct",
     "ambient-only",
     [](json& j) { j["materials"]["red"]["ambient"][0] = 0.9 * 1.01; },
     {}},
    {"diffuse_rho_d_plus_1pct",
     "lambert-point",
     [](json& j) {
         j["materials"]["white"]["diffuse"] = {0.808, 0.808, 0.808};
     },
     {}},
    {"phong_exponent_40_to_41",
     "complete-colored",
     [](json& j) { j["materials"]["plastic"]["highlight"]["exponent"] = 41; },
     {}},
    {"blinn_exponent_20_to_21",
     "blinn-phong-ramp",
     [](json& j) { j["materials"]["n20"]["highlight"]["exponent"] = 21; },
     {}},
    {"mirror_rho_m_plus_1pct",
     "mirror-recursion",
     [](json& j) {
         j["materials"]["mirror"]["mirror"] = {0.808, 0.808, 0.808};
     },
     {}},
    {"point_light_moved_1pct",
     "lambert-point",
     [](json& j) {
         move_one_percent(j["lights"][0]["position"], {0, 1, 0});
     },
     {}},
    {"spot_light_moved_1pct",
     "lambert-spot",
     [](json& j) {
         move_one_percent(j["lights"][0]["position"], {0, 0, 0});
     },
     {}},
    {"area_light_moved_1pct",
     "area-light-soft-shadows",
     [](json& j) {
         move_one_percent(j["lights"][0]["center"], {0, 1, 0});
     },
     {}},
    {"area_light_intensity_plus_1pct",
     "area-light-soft-shadows",
     [](json& j) {
         j["lights"][0]["intensity"] = {1.01, 1.01, 1.01};
     },
     {}},
    {"area_light_intensity_minus_1pct",
     "area-light-soft-shadows",
     [](json& j) {
         j["lights"][0]["intensity"] = {0.99, 0.99, 0.99};
     },
     {}},
    {"fade_distance_plus_1pct",
     "fade-distances",
     [](json& j) { j["lights"][0]["falloff"]["distance"] = 3.03; },
     {}},
    {"camera_half_pixel_shift",
     "lambert-point",
     [](json& j) {
         // Half a pixel at the look-at distance, along the image's x axis (+x here).
         const double d = std::hypot(2 - 0.8, 6.0);
         const double pixel = 2 * d * std::tan(45.0 / 2 * std::numbers::pi / 180) / 160;
         j["camera"]["position"][0] = 0.5 * pixel;
         j["camera"]["look_at"][0] = 0.5 * pixel;
     },
     {}},
    {"dropped_n_dot_l_clamp",
     "lambert-directional",
     {},
     {FaultInjection::Kind::kUnclampedNdotL, 0, "", 1}},
    {"diffuse_of_one_light_plus_1pct",
     "complete-colored",
     {},
     {FaultInjection::Kind::kScaleTerm, kTermDiffuse, "green", 1.01}},
    {"highlight_of_one_light_plus_1pct",
     "complete-colored",
     {},
     {FaultInjection::Kind::kScaleTerm, kTermGlossy, "blue", 1.01}},
    {"ior_1_5_to_1_515",
     "glass-sphere",
     [](json& j) { object_named(j, "glass")["interior"]["ior"] = 1.515; },
     {}},
    {"transmit_plus_1pct",
     "glass-sphere",
     [](json& j) { j["materials"]["glass"]["transmission"]["transmit"] = 0.9 * 1.01; },
     {}},
    {"transmit_minus_1pct",
     "glass-sphere",
     [](json& j) { j["materials"]["glass"]["transmission"]["transmit"] = 0.9 * 0.99; },
     {}},
    {"filter_plus_1pct",
     "thin-sheet",
     [](json& j) { j["materials"]["sheet"]["transmission"]["filter"] = 0.5 * 1.01; },
     {}},
    {"filter_minus_1pct",
     "thin-sheet",
     [](json& j) { j["materials"]["sheet"]["transmission"]["filter"] = 0.5 * 0.99; },
     {}},
    {"mesh_ior_1_5_to_1_515",
     "glass-meshes",
     [](json& j) { object_named(j, "cube")["interior"]["ior"] = 1.515; },
     {}},
    {"mesh_transmit_minus_1pct",
     "glass-meshes",
     [](json& j) { j["materials"]["glass"]["transmission"]["transmit"] = 0.9 * 0.99; },
     {}},
    {"mesh_filter_plus_1pct",
     "glass-meshes",
     [](json& j) { j["materials"]["tinted"]["transmission"]["filter"] = 0.7 * 1.01; },
     {}},
    {"interior_fade_distance_plus_1pct",
     "absorption",
     [](json& j) { object_named(j, "fade-power-2")["interior"]["fade"]["distance"] = 0.6 * 1.01; },
     {}},
};

INSTANTIATE_TEST_SUITE_P(CanonicalScenes, Discrimination, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& param) {
                             return param.param.name;
                         });

}  // namespace
}  // namespace cc

namespace cc {
namespace {

// The area-light scene's default tolerance holds only because the shadow-cache bound explains
// its terminator pixels: without the bound it fails, with it every pixel over fail is explained.
TEST(ShadowCacheBound, IsWhatLetsTheAreaLightSceneMeetTheDefaultTolerance) {
    const Rendered r = render_case({"unchanged", "area-light-soft-shadows", {}, {}});
    EXPECT_EQ(check_against(r.scene, r.engine, r.reference).result.verdict, Verdict::kFail);
    const SceneCheck c =
        check_against(r.scene, r.engine, r.reference, known_bound(r.scene, "povray"));
    EXPECT_EQ(c.result.verdict, Verdict::kPass);
    EXPECT_EQ(c.result.n_fail, 0);
    EXPECT_GT(c.explained.pixels, 0);
    EXPECT_LT(c.explained.pixels, 20) << "the bound should excuse the terminator only";
}

EdgeSplit split_for(const Case& c) {
    const Rendered r = render_case(c);
    return split_edges(r.engine, r.reference.image,
                       thresholds_for(*r.scene.meta.tolerance, r.reference).fail);
}

// A camera turned by half a pixel moves every edge and gradient by half a pixel: the report
// must count that as edge differences. A 1 % diffuse error is shading.
TEST(EdgeSplit, HalfPixelCameraTurnIsMostlyEdges) {
    const EdgeSplit s =
        split_for({"turn",
                   "lambert-point",
                   [](json& j) {
                       const double d = std::hypot(2 - 0.8, 6.0);
                       const double pixel =
                           2 * d * std::tan(45.0 / 2 * std::numbers::pi / 180) / 160;
                       j["camera"]["look_at"][0] = 0.5 * pixel;
                   },
                   {}});
    EXPECT_GT(s.edge_pixels, 4 * s.shading_pixels)
        << s.edge_pixels << " edge, " << s.shading_pixels;
}

TEST(EdgeSplit, DiffuseErrorIsMostlyShading) {
    const EdgeSplit s = split_for({"fault",
                                   "lambert-point",
                                   {},
                                   {FaultInjection::Kind::kScaleTerm, kTermDiffuse, "key", 1.01}});
    EXPECT_GT(s.shading_pixels, s.edge_pixels) << s.edge_pixels << " edge, " << s.shading_pixels;
}

}  // namespace
}  // namespace cc
