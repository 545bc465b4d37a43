// The path tracer (engine/path_tracer.h) against closed forms: the inside of a closed diffuse
// sphere with uniform emission Le and albedo a is Le·(1 + a + … + a^(B+1)) with B bounces
// (Cycles' max_bounces, docs/cycles-facts.md §2.2), to float rounding, since every
// cosine-weighted path stays inside and carries exactly a per bounce; a closed sphere lets no
// light in; a white convex object under a constant world is exactly the world's radiance.
#include "engine/path_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

json gi_scene(int bounces, const json& material, const json& camera_position) {
    return {{"crosscheck_scene", 3},
            {"image", {{"width", 16}, {"height", 12}}},
            {"camera",
             {{"type", "perspective"},
              {"position", camera_position},
              {"look_at", {0, 0, -1}},
              {"up", {0, 1, 0}},
              {"fov_degrees", 60}}},
            {"global_illumination", {{"bounces", bounces}, {"samples", 2}, {"seed", 1}}},
            {"lights", json::array()},
            {"materials", {{"wall", material}}},
            {"objects",
             {{{"name", "enclosure"},
               {"type", "sphere"},
               {"center", {0, 0, 0}},
               {"radius", 2},
               {"material", "wall"}}}}};
}

Scene load(const json& j) {
    return parse_scene(j.dump(), "/nonexistent/gi.json");
}

TEST(PathTracer, InsideAClosedEmittingSphereIsTheGeometricSeries) {
    const double a = 0.5;
    for (int bounces : {0, 1, 2, 3, 8}) {
        const Scene s =
            load(gi_scene(bounces, {{"diffuse", {a, a, a}}, {"emission", {1, 1, 1}}}, {0, 0, 0.5}));
        double model = 0;
        for (int k = 0; k <= bounces + 1; ++k) model += std::pow(a, k);
        const Image image = render(s);
        for (float v : image.pixels) EXPECT_NEAR(v, model, 1e-6 * model) << bounces << " bounces";
    }
}

TEST(PathTracer, AClosedSphereLetsNoLightIn) {
    json j = gi_scene(4, {{"diffuse", {0.9, 0.9, 0.9}}}, {0, 0, 0.5});
    j["background"] = {1000, 1000, 1000};  // the world outside, as Cycles' world colour
    const Image image = render(load(j));
    for (float v : image.pixels) EXPECT_EQ(v, 0.f);
}

// A white sphere seen from outside under a uniform world: every path escapes at its first bounce
// and sees the world, so the sphere vanishes into it.
TEST(PathTracer, AWhiteConvexObjectUnderAUniformWorldIsTheWorld) {
    json j = gi_scene(3, {{"diffuse", {1, 1, 1}}}, {0, 0, 6});
    j["background"] = {0.25, 0.5, 1.0};
    const Image image = render(load(j));
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const Rgb c = image.at(x, y);
            EXPECT_NEAR(c.r, 0.25, 1e-6);
            EXPECT_NEAR(c.g, 0.5, 1e-6);
            EXPECT_NEAR(c.b, 1.0, 1e-6);
        }
    }
}

TEST(PathTracer, IsTheSameImageOnOneThreadAsOnAll) {
    json j = gi_scene(2, {{"diffuse", {0.7, 0.6, 0.5}}}, {0, 0, 6});
    j["lights"] = {{{"name", "key"},
                    {"type", "point"},
                    {"position", {3, 4, 5}},
                    {"intensity", {20, 20, 20}},
                    {"falloff", {{"type", "inverse_square"}}},
                    {"shadows", true}}};
    j["objects"].push_back({{"name", "floor"},
                            {"type", "plane"},
                            {"normal", {0, 1, 0}},
                            {"offset", -2},
                            {"material", "wall"}});
    const Scene s = load(j);
    RenderOptions one;
    one.threads = 1;
    const Image a = render(s, one), b = render(s);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
    double sum = 0;
    for (float v : a.pixels) {
        EXPECT_TRUE(std::isfinite(v));
        sum += v;
    }
    EXPECT_GT(sum, 0);
}

// A packet of camera rays (PathTracer::trace_packet) gives each lane what the ray traced alone
// gives (trace_primary), to the rounding of sums taken in another order at the first hit (the
// later bounces take continue_path's order), and traces the same rays: 16 rays of a 4×4 block of
// sub-pixels, 12 lanes (a partial packet) and rays that miss, for `scene` with `samples` paths.
void expect_packet_gives_each_ray_its_own_value(const char* scene, int samples, const Vec3& eye,
                                                const Vec3& centre) {
    Scene s = load_scene(std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / scene);
    s.global_illumination->samples = samples;
    const EmbreeScene geometry(s);
    const PathTracer tracer(s, geometry, RenderOptions{});
    for (const int count : {16, 12}) {
        std::array<Ray, 16> rays;
        std::array<PixelSample, 16> at;
        for (int k = 0; k < count; ++k) {
            const Vec3 target = centre + Vec3{-1.2 + 0.4 * (k % 4), -0.9 + 0.5 * (k / 4), 0};
            rays[k] = {eye, normalize(target - eye)};
            at[k] = {static_cast<std::uint32_t>(100 + k / 4), static_cast<std::uint32_t>(k % 4)};
        }
        rays[3].direction = normalize(eye - centre);  // away from the scene: a miss
        std::array<Rgb, 16> packet;
        RayCounts packet_counts, alone_counts;
        tracer.trace_packet(rays.data(), at.data(), count, packet.data(), packet_counts);
        for (int k = 0; k < count; ++k) {
            const Rgb alone = tracer.trace_primary(rays[k], at[k], alone_counts);
            EXPECT_NEAR(packet[k].r, alone.r, 1e-12 * (1 + alone.r)) << scene << " " << k;
            EXPECT_NEAR(packet[k].g, alone.g, 1e-12 * (1 + alone.g)) << scene << " " << k;
            EXPECT_NEAR(packet[k].b, alone.b, 1e-12 * (1 + alone.b)) << scene << " " << k;
        }
        EXPECT_EQ(packet_counts.shadow, alone_counts.shadow) << scene;
        EXPECT_EQ(packet_counts.reflection, alone_counts.reflection) << scene;
    }
}

// The Cornell box's rect_area light, with one bounce and with eight.
TEST(PathTracer, APacketGivesEachRayItsOwnValue) {
    const Vec3 eye{0.0123, 1.0071, 3.4};  // the scenes' camera
    expect_packet_gives_each_ray_its_own_value("cornell-box-1.json", 8, eye, {0, 1, -1});
    expect_packet_gives_each_ray_its_own_value("cornell-box-8.json", 4, eye, {0, 1, -1});
}

// The environment's importance samples at every hit of a path.
TEST(PathTracer, APacketGivesEachRayItsOwnValueUnderAnEnvironment) {
    expect_packet_gives_each_ray_its_own_value("env-gi.json", 4, {0, 2, 6}, {0, 0.8, 0});
}

// The injected fault (engine/fault_injection.h) reaches the path tracer's lights: with no bounce
// and nothing for a path to find, a pixel is the next-event estimate at its first hit, so doubling
// the diffuse term of the one light doubles the pixel exactly, and a fault on another light's
// name leaves the image as it is.
TEST(PathTracer, HonoursTheInjectedFault) {
    json j = gi_scene(0, {{"diffuse", {0.5, 0.5, 0.5}}}, {0, 0, 6});
    j["lights"] = {{{"name", "key"},
                    {"type", "point"},
                    {"position", {2, 4, 5}},
                    {"intensity", {1, 1, 1}},
                    {"falloff", {{"type", "none"}}},
                    {"shadows", true}}};
    const Scene s = load(j);
    const Image plain = render(s);
    RenderOptions doubled;
    doubled.fault = {FaultInjection::Kind::kScaleTerm, kTermDiffuse, "key", 2};
    RenderOptions other = doubled;
    other.fault.light = "fill";
    const Image twice = render(s, doubled), same = render(s, other);
    double lit = 0;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
        EXPECT_EQ(twice.pixels[i], 2 * plain.pixels[i]);
        EXPECT_EQ(same.pixels[i], plain.pixels[i]);
        lit = std::max(lit, double(plain.pixels[i]));
    }
    EXPECT_GT(lit, 0);
}

}  // namespace
}  // namespace cc
