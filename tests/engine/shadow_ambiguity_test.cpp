// POV-Ray's last-occluder shadow cache (engine/shadow_ambiguity.h): which shadow rays it may
// block against closed-form geometry, and the per-pixel bound it puts on a render.
#include "engine/shadow_ambiguity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/sha256.h"
#include "engine/integrator.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

const std::filesystem::path kAmbiguityScenes =
    std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";

// A floor (object 0) and a ball of radius 0.1 whose lowest point is `gap` above the origin: a ray
// rising from the origin crosses the ball over 0.2 from t = gap.
Scene ball_over_floor(double gap) {
    Scene s;
    s.materials.push_back(Material{});
    s.objects.push_back(Object{"floor", 0, Plane{{0, 1, 0}, 0}});
    s.objects.push_back(Object{"ball", 0, Sphere{{0, gap + 0.1, 0}, 0.1}});
    return s;
}

bool may_block_upwards(double gap, double distance) {
    const Scene s = ball_over_floor(gap);
    const EmbreeScene g(s);
    return cache_may_block(g, {0, 0, 0}, {0, 1, 0}, distance, 0);
}

// From the top of a unit ball, a ray tilted below the tangent plane by α re-enters the ball
// and leaves it at t = 2·sin α: the terminator's shadow rays.
bool may_block_from_the_top(double chord, double distance) {
    Scene s;
    s.materials.push_back(Material{});
    s.objects.push_back(Object{"ball", 0, Sphere{{0, 0, 0}, 1}});
    const EmbreeScene g(s);
    const double sin_a = chord / 2;
    return cache_may_block(g, {0, 1, 0}, {std::sqrt(1 - sin_a * sin_a), -sin_a, 0}, distance, 0);
}

TEST(CacheMayBlock, ABlockerBetweenTheTwoDepthLimitsIsAmbiguous) {
    EXPECT_TRUE(may_block_from_the_top(5e-4, 10));  // 1e-4 ≤ t ≤ 1e-3: only the cache blocks it
    EXPECT_TRUE(may_block_from_the_top(2e-4, INFINITY));
    EXPECT_FALSE(may_block_from_the_top(1e-2, 10));  // blocked by both rules
    EXPECT_FALSE(may_block_from_the_top(5e-5, 10));  // under 1e-4: blocked by neither
}

TEST(CacheMayBlock, BlockersBeyondTheLightAreNot) {
    EXPECT_FALSE(may_block_upwards(20, 10));
}

TEST(CacheMayBlock, ABlockerJustShortOfThePointLightIsAmbiguous) {
    // The ball's lowest point at t = 1 − 5e-4: within d_light − ε ≤ t < d_light.
    EXPECT_TRUE(may_block_upwards(1 - 5e-4, 1));
    EXPECT_FALSE(may_block_upwards(1 - 5e-3, 1));
}

Scene canonical(const char* name, void (*edit)(nlohmann::json&) = nullptr) {
    const auto file = kAmbiguityScenes / (std::string(name) + ".json");
    nlohmann::json j = nlohmann::json::parse(read_file_bytes(file));
    if (edit) edit(j);
    return parse_scene(j.dump(), file);
}

long long nonzero_pixels(const Image& image) {
    long long n = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
        n += image.pixels[i] != 0 || image.pixels[i + 1] != 0 || image.pixels[i + 2] != 0;
    }
    return n;
}

// The grid light's sub-lights seen grazing past the ball's terminator are the only ambiguous
// rays: a few pixels, each bounded by the light's whole contribution there.
TEST(ShadowCacheBound, AreaLightSceneIsBoundedOnTheTerminatorOnly) {
    const Scene scene = canonical("area-light-soft-shadows");
    const Image bound = shadow_cache_bound(scene);
    const long long n = nonzero_pixels(bound);
    EXPECT_GT(n, 0);
    EXPECT_LT(n, 50);
    for (std::size_t i = 0; i < bound.pixels.size(); ++i) {
        EXPECT_GE(bound.pixels[i], 0.f);
        // At most 1/16 of the light (the heaviest sub-light) per pixel here: a fraction of it.
        EXPECT_LE(bound.pixels[i], 0.1f);
    }
    RenderOptions one_thread;
    one_thread.threads = 1;
    EXPECT_EQ(nonzero_pixels(shadow_cache_bound(scene, one_thread)), n);
}

TEST(ShadowCacheBound, IsZeroWithoutShadowsAndForTransparentScenes) {
    const Scene unshadowed = canonical(
        "area-light-soft-shadows", [](nlohmann::json& j) { j["lights"][0]["shadows"] = false; });
    EXPECT_EQ(nonzero_pixels(shadow_cache_bound(unshadowed)), 0);
    EXPECT_EQ(nonzero_pixels(shadow_cache_bound(canonical("glass-sphere"))), 0);
}

}  // namespace
}  // namespace cc
