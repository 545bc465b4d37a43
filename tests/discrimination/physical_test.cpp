// The physical profile's scenes discriminate: a small change of a light, a mirror or the camera
// makes the comparison with each committed reference (POV-Ray's and Cycles') fail, while the
// unchanged scene passes. The camera calibration scene fails for the camera conventions a
// renderer can get wrong: pixel centres at the corners, a field of view spanning W − 1 pixel
// centres, a vertical field of view, a fifth of a pixel's shift.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/sha256.h"
#include "engine/integrator.h"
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
    const char* renderer;
    std::function<void(json&)> edit;  // empty: the unchanged scene, which must pass
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name << " (" << c.renderer << ")";
}

Verdict verdict_of(const Case& c) {
    const auto file = kSource / "scenes" / (std::string(c.scene) + ".json");
    json j = json::parse(read_file_bytes(file));
    if (c.edit) c.edit(j);
    const Scene scene = parse_scene(j.dump(), file);
    const auto reference =
        read_reference(reference_paths(kSource / "references", c.renderer, c.scene));
    if (!reference) throw std::runtime_error(std::string("no reference for ") + c.scene);
    const Image engine = render(scene, {});
    return check_against(scene, engine, *reference, known_bound(scene, c.renderer)).result.verdict;
}

// Moves the camera (position and look-at) by (dx, dy) world units: pixels at the calibration
// scene's depth 32, the plane z = 0, where one unit is one pixel.
std::function<void(json&)> shift_camera(double dx, double dy) {
    return [dx, dy](json& j) {
        for (const char* key : {"position", "look_at"}) {
            j["camera"][key][0] = j["camera"][key][0].get<double>() + dx;
            j["camera"][key][1] = j["camera"][key][1].get<double>() + dy;
        }
    };
}

// The horizontal field of view whose tangent is tan(fov/2)·factor.
std::function<void(json&)> scale_fov_tangent(double factor) {
    return [factor](json& j) {
        const double half = j["camera"]["fov_degrees"].get<double>() / 2 * std::numbers::pi / 180;
        j["camera"]["fov_degrees"] =
            2 * std::atan(std::tan(half) * factor) * 180 / std::numbers::pi;
    };
}

std::function<void(json&)> move_light_one_percent(int light, Vec3 from) {
    return [light, from](json& j) {
        json& p = j["lights"][light]["position"];
        const Vec3 v{p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
        const Vec3 moved = from + (v - from) * 1.01;
        p = {moved.x, moved.y, moved.z};
    };
}

std::function<void(json&)> scale_intensity(int light, double factor) {
    return [light, factor](json& j) {
        for (auto& c : j["lights"][light]["intensity"]) c = c.get<double>() * factor;
    };
}

class PhysicalDiscrimination : public testing::TestWithParam<Case> {};

TEST_P(PhysicalDiscrimination, PerturbationFails) {
    const Case& c = GetParam();
    EXPECT_EQ(verdict_of({c.name, c.scene, c.renderer, {}}), Verdict::kPass)
        << "unchanged " << c.scene << " against " << c.renderer;
    EXPECT_EQ(verdict_of(c), Verdict::kFail) << c.name << " was not caught by " << c.renderer;
}

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const char* r : {"povray", "blender"}) {
        // The camera: samples at the pixels' top-left corners instead of their centres (the
        // camera moved by half a pixel left and up), W − 1 pixel centres across the field of
        // view (the tangent × W/(W − 1)), the field of view taken as vertical, 0.2 px right.
        out.push_back({"pixel_corners", "camera-calibration", r, shift_camera(-0.5, 0.5)});
        out.push_back(
            {"fov_spans_w_minus_1", "camera-calibration", r, scale_fov_tangent(64.0 / 63)});
        out.push_back({"vertical_fov", "camera-calibration", r, scale_fov_tangent(64.0 / 48)});
        out.push_back({"shift_0_2_px", "camera-calibration", r, shift_camera(0.2, 0)});
        // Shadows and lights.
        out.push_back({"key_moved_1pct", "physical-shadows-point", r,
                       move_light_one_percent(0, {0, 0.8, 0})});
        out.push_back(
            {"fill_intensity_plus_1pct", "physical-shadows-point", r, scale_intensity(1, 1.01)});
        out.push_back({"key_without_shadows", "physical-shadows-point", r,
                       [](json& j) { j["lights"][0]["shadows"] = false; }});
        // Mirrors.
        out.push_back({"wall_mirror_plus_1pct", "physical-mirrors-point", r, [](json& j) {
                           for (auto& c : j["materials"]["wall-mirror"]["mirror"]) {
                               c = c.get<double>() * 1.01;
                           }
                       }});
        out.push_back({"one_bounce_fewer", "physical-mirrors-point", r,
                       [](json& j) { j["max_trace_level"] = 3; }});
    }
    out.push_back({"spot_moved_1pct", "physical-spot-cycles", "blender",
                   move_light_one_percent(0, {-0.4, 0, -0.2})});
    out.push_back({"blend_plus_1pct", "physical-spot-cycles", "blender",
                   [](json& j) { j["lights"][0]["profile"]["blend"] = 0.3 * 1.01; }});
    out.push_back({"spot_moved_1pct", "physical-spot-povray", "povray",
                   move_light_one_percent(0, {-0.4, 0, -0.2})});
    out.push_back({"falloff_angle_plus_1pct", "physical-spot-povray", "povray",
                   [](json& j) { j["lights"][0]["profile"]["falloff_degrees"] = 40 * 1.01; }});
    out.push_back({"tightness_1", "physical-spot-povray", "povray",
                   [](json& j) { j["lights"][0]["profile"]["tightness"] = 1; }});
    return out;
}

// Test names: renderer_scene_case, with the scene's '-' as '_'.
std::string case_name(const testing::TestParamInfo<Case>& p) {
    std::string scene = p.param.scene;
    for (char& ch : scene) {
        if (ch == '-') ch = '_';
    }
    return std::string(p.param.renderer) + "_" + scene + "_" + p.param.name;
}

INSTANTIATE_TEST_SUITE_P(PhysicalScenes, PhysicalDiscrimination, testing::ValuesIn(cases()),
                         case_name);

}  // namespace
}  // namespace cc
