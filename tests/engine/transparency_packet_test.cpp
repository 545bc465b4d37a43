// WhittedTracer's packets (engine/transparency_packet.cpp) against its recursion: the same
// colour to the bit and the same rays, for every camera ray of every canonical scene with
// transparency, and for trees too large for a packet's store.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/camera.h"
#include "engine/transparency.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

// Returns the most secondary rays of one packet.
std::uint64_t expect_packets_match_recursion(const Scene& scene, const std::string& name) {
    const EmbreeScene geometry(scene);
    const WhittedTracer tracer(scene, geometry, RenderOptions{});
    const CameraModel camera(scene.camera, scene.image.width, scene.image.height);
    int differing = 0;
    std::uint64_t most = 0;
    for (int by = 0; by < scene.image.height; by += 4) {
        for (int bx = 0; bx < scene.image.width; bx += 4) {
            std::array<Ray, 16> rays;
            int n = 0;
            for (int y = by; y < std::min(by + 4, scene.image.height); ++y) {
                for (int x = bx; x < std::min(bx + 4, scene.image.width); ++x) {
                    rays[n++] = camera.primary(x + 0.5, y + 0.5);
                }
            }
            std::array<Rgb, 16> packet;
            RayCounts packet_counts, recursion_counts;
            tracer.trace_packet(rays.data(), n, packet.data(), packet_counts);
            for (int k = 0; k < n; ++k) {
                const Rgb c = tracer.trace_primary(rays[k], recursion_counts);
                differing += !(c == packet[k]);
            }
            EXPECT_EQ(packet_counts.shadow, recursion_counts.shadow) << name;
            EXPECT_EQ(packet_counts.reflection, recursion_counts.reflection) << name;
            EXPECT_EQ(packet_counts.transmitted, recursion_counts.transmitted) << name;
            most = std::max(most, recursion_counts.reflection + recursion_counts.transmitted);
        }
    }
    EXPECT_EQ(differing, 0) << name;
    return most;
}

TEST(TransparencyPackets, EveryCanonicalTransparentSceneMatchesTheRecursionBitForBit) {
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(
             std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".json") continue;
        const Scene scene = load_scene(entry.path());
        if (!uses_transparency(scene) || scene.global_illumination) continue;
        expect_packets_match_recursion(scene, entry.path().filename().string());
        ++scenes;
    }
    EXPECT_GE(scenes, 10);
}

TEST(TransparencyPackets, AThreadsPacketStoreKeepsNothingOfTheSceneBefore) {
    // The same camera origin, inside a sphere in one scene and in the open in the other: one
    // thread traces each after the other, both ways, as the report's scenes come.
    const std::filesystem::path dir = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";
    const Scene inside = load_scene(dir / "fresnel-camera-inside.json");
    const Scene outside = load_scene(dir / "fresnel-glass.json");
    ASSERT_TRUE(std::get<PerspectiveCamera>(inside.camera).position ==
                std::get<PerspectiveCamera>(outside.camera).position);
    for (int round = 0; round < 2; ++round) {
        expect_packets_match_recursion(inside, "fresnel-camera-inside");
        expect_packets_match_recursion(outside, "fresnel-glass");
    }
}

TEST(TransparencyPackets, TreesBeyondThePacketStoreAreTracedByTheRecursion) {
    // The camera inside a box of six glass planes that reflect and transmit: most rays meet
    // another plane, and at max_trace_level 24 a packet of 16 camera rays spawns more than
    // kMaxPacketRays rays (checked below).
    const json glass = {{"diffuse", {0.2, 0.2, 0.2}},
                        {"mirror", {0.3, 0.3, 0.3}},
                        {"transmission",
                         {{"color", {1, 0.5, 0.5}},
                          {"filter", 0.5},
                          {"transmit", 0.2},
                          {"conserve_energy", false}}}};
    json planes = json::array();
    const std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    for (int a = 0; a < 3; ++a) {
        for (const double side : {-1.0, 1.0}) {
            planes.push_back({{"name", "plane" + std::to_string(planes.size())},
                              {"type", "plane"},
                              {"normal", axes[static_cast<std::size_t>(a)]},
                              {"offset", side * (1 + 0.2 * a)},
                              {"material", "glass"},
                              {"interior", {{"ior", 1.3}}}});
        }
    }
    const json j = {{"crosscheck_scene", 2},
                    {"image", {{"width", 4}, {"height", 4}}},
                    {"camera",
                     {{"type", "perspective"},
                      {"position", {0.1, 0.2, 0.3}},
                      {"look_at", {-1, -0.5, -3}},
                      {"up", {0, 1, 0}},
                      {"fov_degrees", 60}}},
                    {"max_trace_level", 24},
                    {"background", {0.1, 0.2, 0.3}},
                    {"lights",
                     {{{"name", "key"},
                       {"type", "point"},
                       {"position", {0.5, 0.6, 0.7}},
                       {"intensity", {1, 1, 1}},
                       {"falloff", {{"type", "none"}}},
                       {"shadows", true}}}},
                    {"materials", {{"glass", glass}}},
                    {"objects", planes}};
    EXPECT_GT(expect_packets_match_recursion(parse_scene(j.dump(), "/nonexistent/packets.json"),
                                             "doubling trees"),
              static_cast<std::uint64_t>(kMaxPacketRays));
}

}  // namespace
}  // namespace cc
