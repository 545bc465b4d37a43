// The cost bound of a render (docs/scene-format.md, "Cost bound"): the load-time estimate of
// scene/ray_budget.h, its refusal, and the per-sample bound of the transparency integrator.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "engine/integrator.h"
#include "engine/transparency.h"
#include "scene/ray_budget.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"
#include "tests/engine/light_field_scene.h"

namespace cc {
namespace ray_budget_test {

using json = nlohmann::json;

const char* const kFile = "/nonexistent/ray-budget.json";

// light_field_scene.h's camera, sphere and material, lit by one point light.
json small_scene(int version) {
    json j = light_field_scene({1, 1, 1}, 1, 1, 1, 1, {{1, 1, 1}});
    j["crosscheck_scene"] = version;
    j["lights"] = {{{"name", "key"},
                    {"type", "point"},
                    {"position", {3, 4, 4}},
                    {"intensity", {1, 1, 1}},
                    {"falloff", {{"type", "none"}}},
                    {"shadows", true}}};
    return j;
}

// A light field of cells x cells at samples² strata each (light_field_scene.h: 8 x 6 pixels).
json light_field(int cells, int samples) {
    json j = light_field_scene({1, 1, 1}, cells, cells, 1, 1,
                               json::array_t(static_cast<std::size_t>(cells * cells), {1, 1, 1}));
    j["lights"][0]["samples"] = samples;
    return j;
}

TEST(RayBudget, TheEstimateCountsEveryLightSample) {
    const Scene s = parse_scene(light_field(4, 3).dump(), kFile);
    const RayEstimate e = estimate_rays(s, 2);
    EXPECT_EQ(e.per_shading_point, 4.0 * 4 * 3 * 3);
    EXPECT_EQ(e.per_camera_sample, 1 + e.per_shading_point);
    EXPECT_EQ(e.total, 8.0 * 6 * 2 * 2 * e.per_camera_sample);
}

TEST(RayBudget, AMirrorMultipliesByTheTraceLevel) {
    json j = small_scene(1);
    j["materials"]["white"]["mirror"] = {0.5, 0.5, 0.5};
    j["max_trace_level"] = 7;
    const Scene s = parse_scene(j.dump(), kFile);
    EXPECT_EQ(estimate_rays(s, 1).per_camera_sample, 7 * (1 + 1));
}

TEST(RayBudget, ALightFieldOverTheBoundIsRefusedAtLoad) {
    // 64 x 64 cells at 256² strata: 2.7e8 shadow rays per shading point.
    try {
        parse_scene(light_field(64, 256).dump(), kFile);
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.json_path(), "/image");
        EXPECT_NE(std::string(e.what()).find("expected at most 1e+10"), std::string::npos)
            << e.what();
    }
    EXPECT_NO_THROW(parse_scene(light_field(4, 4).dump(), kFile));
}

TEST(RayBudget, ASuperSamplingOverrideIsHeldToTheBound) {
    const Scene s = parse_scene(light_field(64, 16).dump(), kFile);
    EXPECT_NO_THROW(require_within_ray_budget(s, 1));
    EXPECT_THROW(require_within_ray_budget(s, 16), SceneError);
}

// Nested glass spheres of alternating index: every crossing raises the level, and with a mirror
// every level doubles the rays. The render stops at the per-sample bound with the pointer.
json nested_glass(int spheres, bool mirror, bool equal_indices) {
    json j = small_scene(2);
    j["image"] = {{"width", 4}, {"height", 3}};
    j["camera"]["fov_degrees"] = 5;
    json glass = {
        {"transmission",
         {{"color", {1, 1, 1}}, {"filter", 0}, {"transmit", 1}, {"conserve_energy", false}}}};
    if (mirror) glass["mirror"] = {0.5, 0.5, 0.5};
    j["materials"] = {{"glass", glass}};
    j["objects"] = json::array();
    for (int i = 0; i < spheres; ++i) {
        j["objects"].push_back({{"name", "s" + std::to_string(i)},
                                {"type", "sphere"},
                                {"center", {0, 1, 0}},
                                {"radius", 1 + 0.01 * i},
                                {"material", "glass"},
                                {"interior", {{"ior", equal_indices || i % 2 ? 1.5 : 1.4}}}});
    }
    j["max_trace_level"] = 256;
    return j;
}

void expect_stopped_at_max_trace_level(const json& j, const std::string& expected) {
    const Scene s = parse_scene(j.dump(), kFile);
    try {
        render(s);
        ADD_FAILURE() << "rendered";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.json_path(), "/max_trace_level");
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

TEST(RayBudget, ABranchingTreeStopsAtTheRaysPerSampleBound) {
    expect_stopped_at_max_trace_level(nested_glass(200, true, false),
                                      "traced more than 1048576 rays");
}

TEST(RayBudget, ContinuedRaysStopAtTheDepthBound) {
    // Equal indices: each crossing continues at its level, 400 crossings a level.
    expect_stopped_at_max_trace_level(nested_glass(200, true, true), "nested more than 1000 deep");
}

TEST(RayBudget, ASceneWithinTheBoundsRenders) {
    json j = nested_glass(3, true, false);
    j["max_trace_level"] = 8;  // at most 2^8 rays a sample, and their shadow rays
    EXPECT_NO_THROW(render(parse_scene(j.dump(), kFile)));
}

}  // namespace ray_budget_test
}  // namespace cc
