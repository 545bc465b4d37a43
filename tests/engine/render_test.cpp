// Analytic images (pbrt-style): scenes whose every pixel has a closed form, and identities that
// must hold between renders (linearity in the lights, determinism, supersampling).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "engine/integrator.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

Scene scene_from(const json& j) {
    return parse_scene(j.dump(), "/nonexistent/render_test.json");
}

double channel(const Image& image, int x, int y, int c) {
    return image.pixels[image.index(x, y) + static_cast<std::size_t>(c)];
}

// ---------------------------------------------------------------------------------------------
// (a) A Lambert sphere under a directional light, orthographic camera: every pixel against
// ρd·max(0, N·L)·I with N computed from the ray/sphere intersection in closed form.

TEST(RenderTest, LambertSphereUnderDirectionalLightMatchesClosedForm) {
    const int W = 32, H = 24;
    const double view_width = 2.4, view_height = view_width * H / W;
    const Vec3 c{0.1, -0.05, 0};
    const double radius = 0.8;
    const Vec3 light_dir = normalize(Vec3{-1, -2, -1.5});
    const Rgb rho{0.7, 0.5, 0.3}, I{1.0, 0.8, 0.6}, background{0.05, 0.1, 0.15};
    const json j = {
        {"crosscheck_scene", 1},
        {"image", {{"width", W}, {"height", H}}},
        {"camera",
         {{"type", "orthographic"},
          {"position", {0, 0, 5}},
          {"look_at", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"view_width", view_width}}},
        {"background", {background.r, background.g, background.b}},
        {"lights",
         {{{"name", "sun"},
           {"type", "directional"},
           {"direction", {-1, -2, -1.5}},
           {"intensity", {I.r, I.g, I.b}},
           {"shadows", true}}}},
        {"materials", {{"matte", {{"diffuse", {rho.r, rho.g, rho.b}}}}}},
        {"objects",
         {{{"name", "ball"},
           {"type", "sphere"},
           {"center", {c.x, c.y, c.z}},
           {"radius", radius},
           {"material", "matte"}}}},
    };
    RenderOptions options;
    options.threads = 2;
    const Image image = render(scene_from(j), options);
    ASSERT_EQ(image.width, W);
    ASSERT_EQ(image.height, H);

    double max_error = 0;
    int hits = 0, misses = 0;
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            // The ray: origin (x0·w, y0·h, 5), direction −z.
            const double px = ((x + 0.5) / W - 0.5) * view_width;
            const double py = (0.5 - (y + 0.5) / H) * view_height;
            const double r2 = (px - c.x) * (px - c.x) + (py - c.y) * (py - c.y);
            Rgb want;
            if (r2 < radius * radius - 1e-6) {
                const double z = c.z + std::sqrt(radius * radius - r2);
                const Vec3 N = (Vec3{px, py, z} - c) / radius;
                const double n_dot_l = std::max(0.0, dot(N, -light_dir));
                want = rho * I * n_dot_l;
                ++hits;
            } else if (r2 > radius * radius + 1e-6) {
                want = background;
                ++misses;
            } else {
                continue;  // too close to the silhouette to call
            }
            for (int k = 0; k < 3; ++k) {
                max_error = std::max(max_error, std::abs(channel(image, x, y, k) - want[k]));
            }
        }
    }
    EXPECT_GT(hits, 200);
    EXPECT_GT(misses, 100);
    EXPECT_LE(max_error, 1e-5);
}

// ---------------------------------------------------------------------------------------------
// (b) An ambient-only plane is ρa·Ia exactly, wherever it is seen and whatever the lights.

json ambient_plane_scene(const json& camera) {
    return {
        {"crosscheck_scene", 1},
        {"image", {{"width", 16}, {"height", 12}}},
        {"camera", camera},
        {"ambient_light", {0.5, 1.0, 0.25}},
        {"lights",
         {{{"name", "sun"},
           {"type", "directional"},
           {"direction", {0, -1, 0}},
           {"intensity", {1, 1, 1}},
           {"shadows", false}}}},
        {"materials", {{"glow", {{"ambient", {0.3, 0.6, 0.9}}}}}},
        {"objects",
         {{{"name", "ground"},
           {"type", "plane"},
           {"normal", {0, 1, 0}},
           {"offset", 0},
           {"material", "glow"}}}},
    };
}

void expect_ambient_everywhere(const Image& image) {
    const float want[3] = {static_cast<float>(0.3 * 0.5), static_cast<float>(0.6 * 1.0),
                           static_cast<float>(0.9 * 0.25)};
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            for (int k = 0; k < 3; ++k) {
                ASSERT_EQ(image.pixels[image.index(x, y) + static_cast<std::size_t>(k)], want[k])
                    << "pixel " << x << "," << y << " channel " << k;
            }
        }
    }
}

TEST(RenderTest, AmbientOnlyPlaneIsExactlyRhoATimesIa) {
    expect_ambient_everywhere(render(scene_from(ambient_plane_scene({{"type", "orthographic"},
                                                                     {"position", {0, 3, 0}},
                                                                     {"look_at", {0, 0, 0}},
                                                                     {"up", {0, 0, -1}},
                                                                     {"view_width", 4}}))));
    expect_ambient_everywhere(render(scene_from(ambient_plane_scene({{"type", "perspective"},
                                                                     {"position", {1, 3, 2}},
                                                                     {"look_at", {0, 0, 0}},
                                                                     {"up", {0, 1, 0}},
                                                                     {"fov_degrees", 40}}))));
}

// ---------------------------------------------------------------------------------------------
// A scene with a point, a spot and an area light, all casting shadows.

json three_light_scene(bool with_mirror) {
    json materials = {
        {"red",
         {{"ambient", {0.3, 0.1, 0.1}},
          {"diffuse", {0.6, 0.2, 0.2}},
          {"highlight",
           {{"model", "phong"},
            {"weight", {0.4, 0.4, 0.4}},
            {"exponent", 30},
            {"times_n_dot_l", false}}}}},
        {"floor",
         {{"ambient", {0.2, 0.2, 0.2}},
          {"diffuse", {0.5, 0.5, 0.5}},
          {"highlight",
           {{"model", "blinn_phong"},
            {"weight", {0.2, 0.2, 0.2}},
            {"exponent", 20},
            {"times_n_dot_l", true}}}}},
    };
    json j = {
        {"crosscheck_scene", 1},
        {"image", {{"width", 40}, {"height", 30}}},
        {"camera",
         {{"type", "perspective"},
          {"position", {0, 1.5, 5}},
          {"look_at", {0, 0.5, 0}},
          {"up", {0, 1, 0}},
          {"fov_degrees", 50}}},
        {"ambient_light", {0.2, 0.2, 0.2}},
        {"background", {0.05, 0.05, 0.1}},
        {"lights",
         {{{"name", "point"},
           {"type", "point"},
           {"position", {3, 4, 3}},
           {"intensity", {0.6, 0.6, 0.6}},
           {"falloff", {{"type", "povray_fade"}, {"distance", 5}, {"power", 2}}},
           {"shadows", true}},
          {{"name", "spot"},
           {"type", "spot"},
           {"position", {-2, 5, 1}},
           {"point_at", {0, 0, 0}},
           {"intensity", {0.8, 0.7, 0.6}},
           {"falloff", {{"type", "none"}}},
           {"profile",
            {{"type", "povray"},
             {"radius_degrees", 15},
             {"falloff_degrees", 30},
             {"tightness", 2}}},
           {"shadows", true}},
          {{"name", "area"},
           {"type", "grid_area"},
           {"center", {0, 6, -2}},
           {"axis1", {2, 0, 0}},
           {"axis2", {0, 0, 2}},
           {"samples1", 5},
           {"samples2", 3},
           {"intensity", {0.4, 0.4, 0.5}},
           {"falloff", {{"type", "none"}}},
           {"shadows", true}}}},
        {"materials", materials},
        {"objects",
         {{{"name", "ball"},
           {"type", "sphere"},
           {"center", {0, 1, 0}},
           {"radius", 1},
           {"material", "red"}},
          {{"name", "ground"},
           {"type", "plane"},
           {"normal", {0, 1, 0}},
           {"offset", 0},
           {"material", "floor"}},
          {{"name", "shard"},
           {"type", "mesh"},
           {"positions", {{-2, 0.2, -1}, {-1, 2, -1.5}, {-2.5, 1.5, 0}}},
           {"triangles", {{0, 1, 2}}},
           {"material", "red"}}}},
    };
    if (with_mirror) {
        j["materials"]["floor"]["mirror"] = {0.3, 0.3, 0.3};
        j["materials"]["red"]["mirror"] = {0.2, 0.2, 0.2};
        j["max_trace_level"] = 4;
    }
    return j;
}

// (c) Linearity: the full render equals the sum of one render per light (diffuse, highlight and
// mirror terms) plus an ambient render with no lights.
// The background is not a term: every partial render shows it (see the next test), so the
// identity holds for a black background.
void check_linearity(bool with_mirror) {
    json j = three_light_scene(with_mirror);
    j.erase("background");
    const Scene scene = scene_from(j);
    ASSERT_EQ(scene.lights.size(), 3u);
    RenderOptions options;
    options.threads = 2;
    const Image full = render(scene, options);

    std::vector<double> sum(full.pixels.size(), 0.0);
    auto add = [&](const Image& part) {
        ASSERT_EQ(part.pixels.size(), sum.size());
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += part.pixels[i];
    };
    for (std::size_t l = 0; l < 3; ++l) {
        RenderOptions one = options;
        one.lights.assign(3, false);
        one.lights[l] = true;
        one.terms = kTermDiffuse | kTermGlossy | kTermMirror;
        const Image part = render(scene, one);
        // Each light lights something on its own.
        EXPECT_GT(*std::max_element(part.pixels.begin(), part.pixels.end()), 0.05f) << l;
        add(part);
    }
    RenderOptions ambient = options;
    ambient.lights.assign(3, false);
    // With mirrors, the ambient light seen in a reflection belongs to the ambient part: the
    // mirror term carries it.
    ambient.terms = with_mirror ? (kTermAmbient | kTermMirror) : kTermAmbient;
    add(render(scene, ambient));

    double max_diff = 0, max_value = 0;
    for (std::size_t i = 0; i < sum.size(); ++i) {
        max_diff = std::max(max_diff, std::abs(sum[i] - full.pixels[i]));
        max_value = std::max(max_value, static_cast<double>(full.pixels[i]));
    }
    EXPECT_LE(max_diff, 1e-6);
    EXPECT_GT(max_value, 0.3);
}

TEST(RenderTest, LinearityOneLightAtATimePlusAmbientEqualsFull) {
    check_linearity(false);
}

TEST(RenderTest, LinearityHoldsThroughMirrorRecursion) {
    check_linearity(true);
}

TEST(RenderTest, LightMaskOfAllFalseAndNoTermsGivesBackgroundOnly) {
    const Scene scene = scene_from(three_light_scene(true));
    RenderOptions options;
    options.threads = 2;
    options.lights.assign(3, false);
    options.terms = 0;
    const Image image = render(scene, options);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const Rgb p = image.at(x, y);
            // Either a surface (black) or the background.
            EXPECT_TRUE(p.is_black() || (p == Rgb{0.05f, 0.05f, 0.1f})) << x << "," << y;
        }
    }
}

// A fault that scales a term of a light the scene does not have is no fault: render() runs the
// scene as without one (engine/integrator.h fault_in), to the same bits; one on a light it has,
// on every light, or behind the surface is kept.
TEST(RenderTest, AFaultOnALightTheSceneLacksIsNoFault) {
    const Scene scene = scene_from(three_light_scene(true));
    const FaultInjection absent{FaultInjection::Kind::kScaleTerm, kTermDiffuse, "no-such-light",
                                1.05};
    EXPECT_EQ(fault_in(scene, absent).kind, FaultInjection::Kind::kNone);
    FaultInjection present = absent;
    present.light = scene.lights[0].name;
    EXPECT_EQ(fault_in(scene, present).light, present.light);
    FaultInjection every = absent;
    every.light.clear();
    EXPECT_EQ(fault_in(scene, every).kind, FaultInjection::Kind::kScaleTerm);
    FaultInjection environment = absent;
    environment.light = std::string(Environment::kLightName);
    EXPECT_EQ(fault_in(scene, environment).kind, FaultInjection::Kind::kNone);  // no map here
    const FaultInjection behind{FaultInjection::Kind::kUnclampedNdotL, 0, "", 1};
    EXPECT_EQ(fault_in(scene, behind).kind, FaultInjection::Kind::kUnclampedNdotL);

    RenderOptions with_absent, with_present;
    with_absent.fault = absent;
    with_present.fault = present;
    const Image plain = render(scene);
    EXPECT_EQ(render(scene, with_absent).pixels, plain.pixels);
    EXPECT_NE(render(scene, with_present).pixels, plain.pixels);
}

// ---------------------------------------------------------------------------------------------
// (d) Determinism: the thread count does not change a single bit.

TEST(RenderTest, OneThreadAndTwoThreadsAreBitIdentical) {
    const Scene scene = scene_from(three_light_scene(true));
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    one.supersampling = two.supersampling = 2;
    RenderStats s1, s2;
    const Image a = render(scene, one, &s1);
    const Image b = render(scene, two, &s2);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_TRUE(a.pixels == b.pixels);
    EXPECT_EQ(s1.primary_rays, 40u * 30u * 4u);
    EXPECT_EQ(s1.primary_rays, s2.primary_rays);
    EXPECT_EQ(s1.shadow_rays, s2.shadow_rays);
    EXPECT_EQ(s1.reflection_rays, s2.reflection_rays);
    // And a second render with the same settings repeats itself.
    EXPECT_TRUE(render(scene, two).pixels == b.pixels);
}

// Bands of rows and the packet observer, what the bench's bare-Embree figure is made of: a band
// is those rows of the whole image, and the observer is shown every ray RenderStats counts.

TEST(RenderTest, BandsOfRowsAreThoseRowsOfTheWholeImage) {
    const Scene scene = scene_from(three_light_scene(true));  // 40×30: tile rows 0-15, 16-29
    const Image whole = render(scene);
    RenderOptions top, bottom;
    top.rows = RowBand{0, 16};
    bottom.rows = RowBand{16, 30};
    const Image a = render(scene, top);
    const Image b = render(scene, bottom);
    for (int y = 0; y < 30; ++y) {
        const Image& band = y < 16 ? a : b;
        for (int x = 0; x < 40; ++x) EXPECT_EQ(band.at(x, y), whole.at(x, y)) << x << "," << y;
    }
}

TEST(RenderTest, BandsThatSplitATileAreRefused) {
    const Scene scene = scene_from(three_light_scene(false));
    for (const RowBand rows : {RowBand{8, 30}, RowBand{0, 20}, RowBand{0, 31}, RowBand{16, 0}}) {
        RenderOptions o;
        o.rows = rows;
        EXPECT_THROW((void)render(scene, o), std::invalid_argument)
            << rows.begin << "-" << rows.end;
    }
}

class CountingObserver final : public PacketObserver {
  public:
    void primary_packet(const Ray*, int count, double t_min, double t_max) override {
        primary += static_cast<std::uint64_t>(count);
        if (count < 1 || count > 16 || t_min != kMinHitDistance || t_max != kMaxDistance) ++odd;
    }
    void shadow_origins(const ShadowOrigins& origins) override {
        if (origins.count < 1 || origins.count > 16) ++odd;
    }
    void shadow_packet(const ShadowTargets& targets, int count) override {
        for (int k = 0; k < count; ++k) shadow += targets.active[k];
        if (count < 1 || count > 16) ++odd;
    }
    std::atomic<std::uint64_t> primary{0}, shadow{0}, odd{0};
};

TEST(RenderTest, ObserverSeesEveryRayRenderStatsCounts) {
    const Scene scene = scene_from(three_light_scene(false));
    CountingObserver seen;
    RenderOptions o;
    o.threads = 2;
    o.supersampling = 2;
    o.observer = &seen;
    RenderStats stats;
    const Image observed = render(scene, o, &stats);
    EXPECT_EQ(seen.primary.load(), stats.primary_rays);
    EXPECT_EQ(seen.shadow.load(), stats.shadow_rays);
    EXPECT_GT(stats.shadow_rays, 0u);
    EXPECT_EQ(seen.odd.load(), 0u);
    o.observer = nullptr;
    EXPECT_TRUE(render(scene, o).pixels == observed.pixels);  // watching changes nothing
}

// ---------------------------------------------------------------------------------------------
// (e) Mirror recursion. An orthographic camera at z = 5 looks down −z at a mirror plane z = 0
// (ambient a_p, mirror m_p); behind the camera a sphere at z = 10 (ambient a_s, mirror m_s) is
// seen only in the mirror. With Ia = 1, at pixels inside the sphere's reflection:
//   level 1: a_p;   level 2: a_p + m_p·a_s;   level 3: a_p + m_p·(a_s + m_s·a_p)
// and outside it: a_p (level 1), a_p + m_p·background (level ≥ 2).

json mirror_scene(int max_trace_level) {
    return {
        {"crosscheck_scene", 1},
        {"image", {{"width", 9}, {"height", 9}}},
        {"camera",
         {{"type", "orthographic"},
          {"position", {0, 0, 5}},
          {"look_at", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"view_width", 6}}},
        {"ambient_light", {1, 1, 1}},
        {"background", {0.2, 0.4, 0.8}},
        {"max_trace_level", max_trace_level},
        {"lights", json::array()},
        {"materials",
         {{"mirror", {{"ambient", {0.1, 0.2, 0.3}}, {"mirror", {0.5, 0.5, 0.5}}}},
          {"ball", {{"ambient", {0.8, 0.4, 0.2}}, {"mirror", {0.25, 0.25, 0.25}}}}}},
        {"objects",
         {{{"name", "glass"},
           {"type", "plane"},
           {"normal", {0, 0, 1}},
           {"offset", 0},
           {"material", "mirror"}},
          {{"name", "ball"},
           {"type", "sphere"},
           {"center", {0, 0, 10}},
           {"radius", 2},
           {"material", "ball"}}}},
    };
}

void expect_pixel(const Image& image, int x, int y, const Rgb& want) {
    const Rgb got = image.at(x, y);
    EXPECT_NEAR(got.r, want.r, 1e-6) << x << "," << y;
    EXPECT_NEAR(got.g, want.g, 1e-6) << x << "," << y;
    EXPECT_NEAR(got.b, want.b, 1e-6) << x << "," << y;
}

TEST(RenderTest, MirrorRecursionFollowsMaxTraceLevel) {
    RenderOptions options;
    options.threads = 2;
    const Rgb a_p{0.1, 0.2, 0.3}, a_s{0.8, 0.4, 0.2}, bg{0.2, 0.4, 0.8};
    const double m_p = 0.5, m_s = 0.25;
    // Pixel (4, 4) is the image centre (on the axis); (5, 4) is 0.667 off it, still inside the
    // sphere's silhouette (radius 2); (0, 0) is at (−2.67, 2.67), outside.

    RenderStats stats;
    const Image level1 = render(scene_from(mirror_scene(1)), options, &stats);
    expect_pixel(level1, 4, 4, a_p);
    expect_pixel(level1, 5, 4, a_p);
    expect_pixel(level1, 0, 0, a_p);
    EXPECT_EQ(stats.reflection_rays, 0u);

    const Image level2 = render(scene_from(mirror_scene(2)), options, &stats);
    const Rgb one_bounce = a_p + a_s * m_p;  // (0.5, 0.4, 0.4)
    expect_pixel(level2, 4, 4, one_bounce);
    expect_pixel(level2, 5, 4, one_bounce);
    expect_pixel(level2, 0, 0, a_p + bg * m_p);
    EXPECT_EQ(stats.reflection_rays, 81u);  // one per pixel, none from the sphere

    const Image level3 = render(scene_from(mirror_scene(3)), options);
    const Rgb two_bounces = a_p + (a_s + a_p * m_s) * m_p;  // (0.5125, 0.425, 0.4375)
    expect_pixel(level3, 4, 4, two_bounces);
    expect_pixel(level3, 5, 4, two_bounces);
    expect_pixel(level3, 0, 0, a_p + bg * m_p);
}

// ---------------------------------------------------------------------------------------------
// (f) Supersampling N = 2 equals rendering at twice the resolution and box-filtering 2×2 blocks:
// the sub-pixel centres (k + 0.5)/2 of pixel x are the centres of pixels 2x + k.

TEST(RenderTest, SupersamplingEqualsBoxFilteredDoubleResolution) {
    json j = three_light_scene(true);
    j["image"] = {{"width", 20}, {"height", 15}};
    const Scene small = scene_from(j);
    j["image"] = {{"width", 40}, {"height", 30}};
    const Scene large = scene_from(j);
    RenderOptions options;
    options.threads = 2;
    const Image big = render(large, options);
    options.supersampling = 2;
    const Image ss = render(small, options);
    ASSERT_EQ(ss.width, 20);
    ASSERT_EQ(ss.height, 15);

    double max_diff = 0;
    for (int y = 0; y < 15; ++y) {
        for (int x = 0; x < 20; ++x) {
            for (int k = 0; k < 3; ++k) {
                const double box =
                    (channel(big, 2 * x, 2 * y, k) + channel(big, 2 * x + 1, 2 * y, k) +
                     channel(big, 2 * x, 2 * y + 1, k) + channel(big, 2 * x + 1, 2 * y + 1, k)) /
                    4;
                max_diff = std::max(max_diff, std::abs(channel(ss, x, y, k) - box));
            }
        }
    }
    EXPECT_LE(max_diff, 1e-6);

    // The scene's own supersampling setting does the same as the option.
    j["image"] = {{"width", 20}, {"height", 15}, {"supersampling", 2}};
    RenderOptions from_scene;
    from_scene.threads = 2;
    EXPECT_TRUE(render(scene_from(j), from_scene).pixels == ss.pixels);
}

// ---------------------------------------------------------------------------------------------
// (g) Area light shadows use POV-Ray's hierarchical weights: a 5×1 light whose middle sample is
// hidden from a point leaves it 1 − 2/8 = 0.75 of the light (a uniform average would give 0.8).

TEST(RenderTest, AreaLightMiddleOccluderGivesHierarchicalVisibility) {
    for (const int n : {3, 5}) {
        const json j = {
            {"crosscheck_scene", 1},
            {"image", {{"width", 9}, {"height", 9}}},
            {"camera",
             {{"type", "perspective"},
              {"position", {0, 1, 5}},
              {"look_at", {0, 0, 0}},
              {"up", {0, 1, 0}},
              {"fov_degrees", 30}}},
            {"lights",
             {{{"name", "panel"},
               {"type", "grid_area"},
               {"center", {0, 4, 0}},
               {"axis1", {4, 0, 0}},
               {"axis2", {0, 0, 0}},
               {"samples1", n},
               {"samples2", 1},
               {"intensity", {1, 1, 1}},
               {"falloff", {{"type", "none"}}},
               {"shadows", true}}}},
            {"materials", {{"matte", {{"diffuse", {0.5, 0.5, 0.5}}}}}},
            {"objects",
             {{{"name", "ground"},
               {"type", "plane"},
               {"normal", {0, 1, 0}},
               {"offset", 0},
               {"material", "matte"}},
              {{"name", "blocker"},
               {"type", "sphere"},
               {"center", {0, 2, 0}},
               {"radius", 0.3},
               {"material", "matte"}}}},
        };
        RenderOptions options;
        options.threads = 2;
        const Image image = render(scene_from(j), options);
        // The centre pixel sees the origin; L = +y, N·L = 1. Only the middle sample is hidden
        // (the rays to the neighbours pass 0.49 or more from the blocker's centre).
        const double visibility = n == 3 ? 0.5 : 0.75;
        expect_pixel(image, 4, 4, Rgb{0.5, 0.5, 0.5} * visibility);
    }
}

}  // namespace
}  // namespace cc
