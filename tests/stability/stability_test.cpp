// Stability where methods fail (label stability): each regime in which a lighting model or a
// ray-casting method is known to break, with assertions that the engine's results stay finite,
// bounded and continuous there, and deterministic everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numbers>

#include "engine/integrator.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

Scene scene_from(const json& j) {
    return parse_scene(j.dump(), "/nonexistent/stability.json");
}

void expect_finite_and_bounded(const Image& image, double bound) {
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        ASSERT_TRUE(std::isfinite(image.pixels[i])) << "value " << i;
        ASSERT_GE(image.pixels[i], 0.f) << "value " << i;
        ASSERT_LE(image.pixels[i], bound) << "value " << i;
    }
}

double max_abs_difference(const Image& a, const Image& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        m = std::max(m, std::abs(double(a.pixels[i]) - double(b.pixels[i])));
    }
    return m;
}

// A unit sphere seen by an orthographic camera, one light, one material.
json sphere_scene(const json& light, const json& material, int size = 32) {
    return {{"crosscheck_scene", 1},
            {"image", {{"width", size}, {"height", size}}},
            {"camera",
             {{"type", "orthographic"},
              {"position", {0, 0, 5}},
              {"look_at", {0, 0, 0}},
              {"up", {0, 1, 0}},
              {"view_width", 2.5}}},
            {"lights", {light}},
            {"materials", {{"m", material}}},
            {"objects",
             {{{"name", "ball"},
               {"type", "sphere"},
               {"center", {0, 0, 0}},
               {"radius", 1},
               {"material", "m"}}}}};
}

json sun(double theta_degrees, bool shadows = true) {
    // Light from direction at angle theta to the camera axis, in the x–z plane.
    const double t = theta_degrees * std::numbers::pi / 180;
    return {{"name", "sun"},
            {"type", "directional"},
            {"direction", {-std::sin(t), 0, -std::cos(t)}},
            {"intensity", {1, 1, 1}},
            {"shadows", shadows}};
}

json phong(double n, const char* model = "phong") {
    return {{"diffuse", {0.5, 0.5, 0.5}},
            {"highlight",
             {{"model", model},
              {"weight", {0.5, 0.5, 0.5}},
              {"exponent", n},
              {"times_n_dot_l", false}}}};
}

// Grazing light: a plane lit at θ → 90° from both sides. The diffuse value ρd·cos θ must go to 0
// continuously, and nothing may appear from behind.
TEST(Stability, GrazingLightOnAPlaneIsContinuousThroughZero) {
    auto value = [](double theta) {
        json j = sphere_scene(sun(0), {{"diffuse", {0.8, 0.8, 0.8}}}, 4);
        j["objects"] = {{{"name", "wall"},
                         {"type", "plane"},
                         {"normal", {0, 0, 1}},
                         {"offset", 0},
                         {"material", "m"}}};
        // json::array: under clang a braced list of one json is that json itself (CWG 2137).
        j["lights"] = json::array({sun(theta)});
        return double(render(scene_from(j)).pixels[0]);
    };
    double previous = value(89.0);
    for (double theta = 89.0; theta <= 91.0; theta += 0.125) {
        const double v = value(theta);
        EXPECT_GE(v, 0);
        EXPECT_NEAR(v, 0.8 * std::max(0.0, std::cos(theta * std::numbers::pi / 180)), 1e-6)
            << theta;
        EXPECT_LE(std::abs(v - previous), 0.8 * 0.125 * std::numbers::pi / 180 + 1e-9) << theta;
        previous = v;
    }
}

TEST(Stability, HighlightsAtGrazingViewStayFinite) {
    for (double theta : {80.0, 89.0, 89.99, 90.0}) {
        const Image image = render(scene_from(sphere_scene(sun(theta), phong(10))));
        expect_finite_and_bounded(image, 1.0);
    }
}

// Exponents from 0 (a constant highlight) to 1e9 (a mirror-like point): always in [0, ρd + ρs].
TEST(Stability, ExtremeExponentsStayBounded) {
    for (const char* model : {"phong", "blinn_phong"}) {
        for (double n : {0.0, 1e-3, 1.0, 1e3, 1e6, 1e9}) {
            const Image image = render(scene_from(sphere_scene(sun(20), phong(n, model))));
            expect_finite_and_bounded(image, 1.0 + 1e-6);
        }
    }
}

// Blinn–Phong with L = −V: the halfway vector is undefined; the highlight must be 0, not NaN.
TEST(Stability, BlinnWithLightOppositeTheViewIsFinite) {
    json j = sphere_scene(sun(180, false), phong(20, "blinn_phong"));
    j["lights"][0]["shadows"] = true;
    const Image image = render(scene_from(j));
    expect_finite_and_bounded(image, 1.0);
}

// A point light approaching a surface with inverse-square falloff, down to touching it and
// inside the sphere: finite everywhere (on the surface the light sends nothing to its own point).
TEST(Stability, LightOnOrInsideASurfaceIsFinite) {
    for (double d : {1.0, 1e-2, 1e-4, 1e-8, 0.0, -0.5}) {
        json light = {{"name", "bulb"},
                      {"type", "point"},
                      {"position", {0, 0, 1 + d}},
                      {"intensity", {1, 1, 1}},
                      {"falloff", {{"type", "inverse_square"}}},
                      {"shadows", true}};
        const Image image = render(scene_from(sphere_scene(light, {{"diffuse", {0.5, 0.5, 0.5}}})));
        for (float v : image.pixels) EXPECT_TRUE(std::isfinite(v)) << d;
    }
}

// Spot with radius = falloff: a zero-width smoothstep, i.e. a hard cone edge, no division by 0.
TEST(Stability, SpotWithRadiusEqualToFalloffIsAStep) {
    json spot = {
        {"name", "spot"},
        {"type", "spot"},
        {"position", {0, 0, 5}},
        {"point_at", {0, 0, 0}},
        {"intensity", {1, 1, 1}},
        {"falloff", {{"type", "none"}}},
        {"profile",
         {{"type", "povray"}, {"radius_degrees", 6}, {"falloff_degrees", 6}, {"tightness", 0}}},
        {"shadows", true}};
    const Image image = render(scene_from(sphere_scene(spot, {{"diffuse", {0.5, 0.5, 0.5}}})));
    expect_finite_and_bounded(image, 0.5);
}

// A zero-size area light is exactly a point light at its centre.
TEST(Stability, ZeroSizeAreaLightEqualsAPointLight) {
    json area = {{"name", "panel"},    {"type", "grid_area"},    {"center", {2, 2, 3}},
                 {"axis1", {0, 0, 0}}, {"axis2", {0, 0, 0}},     {"samples1", 5},
                 {"samples2", 5},      {"intensity", {1, 1, 1}}, {"falloff", {{"type", "none"}}},
                 {"shadows", true}};
    json point = {{"name", "panel"},
                  {"type", "point"},
                  {"position", {2, 2, 3}},
                  {"intensity", {1, 1, 1}},
                  {"falloff", {{"type", "none"}}},
                  {"shadows", true}};
    const json m = {{"diffuse", {0.5, 0.5, 0.5}}};
    EXPECT_EQ(max_abs_difference(render(scene_from(sphere_scene(area, m))),
                                 render(scene_from(sphere_scene(point, m)))),
              0.0);
}

// Degenerate triangles (zero area, repeated vertices) and coincident surfaces: finite output.
TEST(Stability, DegenerateTrianglesAndCoincidentSurfacesAreFinite) {
    json j = sphere_scene(sun(30), {{"diffuse", {0.5, 0.5, 0.5}}});
    j["objects"] = {{{"name", "sliver"},
                     {"type", "mesh"},
                     {"material", "m"},
                     {"positions", {{-1, -1, 0}, {1, 1, 0}, {0, 0, 0}, {0.5, -1, 0}}},
                     {"triangles", {{0, 1, 2}, {0, 0, 3}, {0, 1, 3}}}},
                    {{"name", "a"},
                     {"type", "plane"},
                     {"normal", {0, 0, 1}},
                     {"offset", -0.5},
                     {"material", "m"}},
                    {{"name", "b"},
                     {"type", "plane"},
                     {"normal", {0, 0, 1}},
                     {"offset", -0.5},
                     {"material", "m"}}};
    expect_finite_and_bounded(render(scene_from(j)), 0.5 + 1e-6);
}

// Rays through shared edges and vertices of a mesh: with Embree's ROBUST flag none leaks
// through. The fan's edges pass exactly through pixel centres.
TEST(Stability, RaysThroughSharedEdgesNeverLeakWithRobust) {
    const int n = 16;
    json positions = json::array(), triangles = json::array();
    positions.push_back({0, 0, 0});
    for (int i = 0; i <= n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        positions.push_back({2 * std::cos(a), 2 * std::sin(a), 0});
    }
    for (int i = 0; i < n; ++i) triangles.push_back({0, i + 1, i + 2});
    json j = sphere_scene(sun(0, false), {{"diffuse", {1, 1, 1}}}, 65);
    j["camera"]["view_width"] = 2.0;  // pixel centres on a grid through the fan's centre
    j["objects"] = {{{"name", "fan"},
                     {"type", "mesh"},
                     {"material", "m"},
                     {"positions", positions},
                     {"triangles", triangles}}};
    const Image image = render(scene_from(j));
    int holes = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const double px = (x + 0.5) / 65 * 2 - 1, py = 1 - (y + 0.5) / 65 * 2;
            if (px * px + py * py < 1.8 * 1.8 && image.at(x, y).r == 0) ++holes;
        }
    }
    EXPECT_EQ(holes, 0);
}

// No shadow acne at any scale: a lit sphere resting on a plane, scaled from 1e-4 to 1e5; every
// pixel on the lit cap of the sphere (where no other object can occlude) must be lit.
TEST(Stability, NoAcneFromTinyToHugeScale) {
    for (double s : {1e-4, 1e-2, 1.0, 1e2, 1e4, 1e5}) {
        for (bool mesh : {false, true}) {
            json j = sphere_scene(sun(25), {{"diffuse", {0.5, 0.5, 0.5}}}, 48);
            j["camera"]["position"] = {0, 0, 5 * s};
            j["camera"]["view_width"] = 2.5 * s;
            if (mesh) {
                // An octahedron-like cap: large flat faces facing the viewer and the light.
                j["objects"] = {
                    {{"name", "cap"},
                     {"type", "mesh"},
                     {"material", "m"},
                     {"positions",
                      {{-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0}, {0, 0, 0.3 * s}}},
                     {"triangles", {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}}}};
            } else {
                j["objects"][0]["radius"] = s;
            }
            const Scene scene = scene_from(j);
            RenderOptions shadowless;
            Scene open = scene;
            open.lights[0].shadows = false;
            const Image with = render(scene, shadowless), without = render(open, shadowless);
            // Convex objects cannot shadow themselves: any darkening is acne.
            EXPECT_EQ(max_abs_difference(with, without), 0.0)
                << "scale " << s << (mesh ? " mesh" : " sphere");
        }
    }
}

// Mirror facing mirror at the deepest trace level: the work is bounded by the trace level.
TEST(Stability, FacingMirrorsStopAtTheTraceLimit) {
    json j = sphere_scene(sun(0, false), {{"mirror", {0.9, 0.9, 0.9}}}, 16);
    j["max_trace_level"] = 256;
    j["camera"] = {{"type", "orthographic"},
                   {"position", {0, 0, 0}},
                   {"look_at", {0, 0, -1}},
                   {"up", {0, 1, 0}},
                   {"view_width", 1}};
    j["objects"] = {{{"name", "front"},
                     {"type", "plane"},
                     {"normal", {0, 0, 1}},
                     {"offset", -1},
                     {"material", "m"}},
                    {{"name", "back"},
                     {"type", "plane"},
                     {"normal", {0, 0, 1}},
                     {"offset", 1},
                     {"material", "m"}}};
    RenderStats stats;
    const Image image = render(scene_from(j), {}, &stats);
    EXPECT_EQ(stats.reflection_rays, 16u * 16u * 255u);
    expect_finite_and_bounded(image, 1.0);
}

// Determinism: bit-identical images on repeated runs and with 1, 2 and 8 threads.
TEST(Stability, BitIdenticalAcrossRunsAndThreadCounts) {
    const Scene scene = load_scene(std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" /
                                   "area-light-soft-shadows.json");
    RenderOptions one;
    one.threads = 1;
    const Image reference = render(scene, one);
    for (int threads : {1, 2, 8}) {
        RenderOptions o;
        o.threads = threads;
        for (int run = 0; run < 2; ++run) {
            const Image image = render(scene, o);
            EXPECT_EQ(0, std::memcmp(image.pixels.data(), reference.pixels.data(),
                                     image.pixels.size() * sizeof(float)))
                << threads << " threads, run " << run;
        }
    }
}

// Continuity: a 1e-9 turn of the light changes no pixel by more than 1e-6 (no pixel of this
// scene lies on a shadow or silhouette discontinuity at that scale).
TEST(Stability, TinyPerturbationGivesTinyChange) {
    const json m = phong(30);
    const Image a = render(scene_from(sphere_scene(sun(30), m)));
    const Image b = render(scene_from(sphere_scene(sun(30 + 1e-9), m)));
    EXPECT_LE(max_abs_difference(a, b), 1e-6);
}

}  // namespace
}  // namespace cc
