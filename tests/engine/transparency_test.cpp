// Transparency (engine/transparency.h, engine/transparency_rules.h): the rules one by one, and
// analytic images where a closed form exists. The per-pixel match with POV-Ray is in the
// canonical scenes (scenes/glass-sphere.json and the others with transmission).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/integrator.h"
#include "engine/transparency_rules.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

using json = nlohmann::json;

Scene transparency_scene(const json& j) {
    return parse_scene(j.dump(), "/nonexistent/transparency_test.json");
}

double pixel_channel(const Image& image, int x, int y, int c) {
    return image.pixels[image.index(x, y) + static_cast<std::size_t>(c)];
}

json transmission(const Rgb& color, double filter, double transmit) {
    return {{"color", {color.r, color.g, color.b}},
            {"filter", filter},
            {"transmit", transmit},
            {"conserve_energy", false}};
}

json sheet(const std::string& name, double z, const char* material, double ior = 1) {
    return {{"name", name}, {"type", "plane"},      {"normal", {0, 0, 1}},
            {"offset", z},  {"material", material}, {"interior", {{"ior", ior}}}};
}

// An orthographic camera looking down −z at sheets z = offset, against a background.
json sheets_scene(const json& materials, const json& objects, int max_trace_level) {
    return {{"crosscheck_scene", 2},
            {"image", {{"width", 4}, {"height", 4}}},
            {"camera",
             {{"type", "orthographic"},
              {"position", {0, 0, 5}},
              {"look_at", {0, 0, 0}},
              {"up", {0, 1, 0}},
              {"view_width", 1}}},
            {"background", {0.2, 0.5, 0.8}},
            {"max_trace_level", max_trace_level},
            {"lights", json::array()},
            {"materials", materials},
            {"objects", objects}};
}

// The image holds float32: `want` is rounded to float before the comparison.
void expect_every_pixel(const Image& image, const Rgb& want, double tolerance = 0) {
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(pixel_channel(image, x, y, c), static_cast<float>(want[c]), tolerance)
                    << "pixel " << x << ", " << y << " channel " << c;
            }
        }
    }
}

const Rgb kBackground{0.2, 0.5, 0.8};

// ---------------------------------------------------------------------------------------------
// Analytic images.

TEST(TransparencyRender, TransmitOneSheetOfIorOneLeavesTheBackgroundUnchanged) {
    const json m = {{"clear", {{"transmission", transmission({0.3, 0.6, 0.9}, 0, 1)}}}};
    const Image image =
        render(transparency_scene(sheets_scene(m, json::array({sheet("a", 0, "clear")}), 2)));
    expect_every_pixel(image, kBackground);
}

TEST(TransparencyRender, FilterTintsByTheColourAndTransmitAddsUntinted) {
    const Rgb P{1.0, 0.5, 0.25};
    const json m = {{"tint", {{"transmission", transmission(P, 0.6, 0.3)}}}};
    const Image image =
        render(transparency_scene(sheets_scene(m, json::array({sheet("a", 0, "tint")}), 2)));
    // filCol = P·f + t (docs/povray-facts.md §7).
    expect_every_pixel(image, (P * 0.6 + Rgb{0.3, 0.3, 0.3}) * kBackground, 1e-7);
}

TEST(TransparencyRender, OrthographicRaysStartingInsideASphereCrossItsInteriorOnce) {
    // The image plane cuts a sphere of ior 1 (filter 1, colour P; Beer–Lambert fade of distance
    // fd and colour fc): a ray whose origin (x, y, 0) lies inside it starts in its interior and
    // leaves it at z = −d, d = √(r² − x² − y²), through one surface: P·exp(−(1 − fc)·d/fd)·
    // background (docs/povray-facts.md §7, §11). A ray starting outside misses it: the background.
    const Rgb P{0.9, 0.6, 0.3}, fc{0.5, 0.25, 0};
    const double r = 1.2, fd = 0.8;
    json j = sheets_scene(
        {{"glass", {{"transmission", transmission(P, 1, 0)}}}},
        json::array(
            {{{"name", "ball"},
              {"type", "sphere"},
              {"center", {0, 0, 0}},
              {"radius", r},
              {"material", "glass"},
              {"interior",
               {{"ior", 1},
                {"fade", {{"distance", fd}, {"power", 1000}, {"color", {fc.r, fc.g, fc.b}}}}}}}}),
        2);
    j["image"] = {{"width", 8}, {"height", 8}};
    j["camera"]["position"] = {0, 0, 0};
    j["camera"]["look_at"] = {0, 0, -1};
    j["camera"]["view_width"] = 4;
    const Image image = render(transparency_scene(j));
    int inside = 0;
    for (int py = 0; py < 8; ++py) {
        for (int px = 0; px < 8; ++px) {
            const double x = (px + 0.5) / 8 * 4 - 2, y = 2 - (py + 0.5) / 8 * 4;
            const double r2 = r * r - x * x - y * y;
            // Outside: the background; inside: faded and tinted once.
            const double d = r2 > 0 ? std::sqrt(r2) : 0;
            if (r2 > 0) ++inside;
            double want[3];
            for (int c = 0; c < 3; ++c) {
                want[c] = r2 > 0 ? P[c] * std::exp(-(1 - fc[c]) * d / fd) * kBackground[c]
                                 : kBackground[c];
            }
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(pixel_channel(image, px, py, c), static_cast<float>(want[c]), 1e-6)
                    << "pixel " << px << ", " << py << " channel " << c;
            }
        }
    }
    EXPECT_EQ(inside, 16);  // the 4 × 4 centre pixels, at |x|, |y| ≤ 0.75
}

// A lit sheet under a sun at N·L = 0.8, filter 0.3 and transmit 0.2 of colour P.
const Rgb kP{0.8, 0.4, 0.2}, kRhoD{0.4, 0.2, 0.1}, kRhoA{0.1, 0.05, 0.025}, kIa{0.5, 0.5, 0.5};
Scene lit_sheet() {
    json j = sheets_scene({{"lit",
                            {{"ambient", {kRhoA.r, kRhoA.g, kRhoA.b}},
                             {"diffuse", {kRhoD.r, kRhoD.g, kRhoD.b}},
                             {"transmission", transmission(kP, 0.3, 0.2)}}}},
                          json::array({sheet("a", 0, "lit")}), 2);
    j["ambient_light"] = {kIa.r, kIa.g, kIa.b};
    j["lights"] = {{{"name", "sun"},
                    {"type", "directional"},
                    {"direction", {0, -0.6, -0.8}},
                    {"intensity", {1, 1, 1}},
                    {"shadows", true}}};
    return transparency_scene(j);
}

TEST(TransparencyRender, AmbientAndDiffuseAreScaledByOneMinusFilterMinusTransmit) {
    // att·(ρa·Ia + ρd·⟨N·L⟩·I) + filCol·background, att = 1 − f − t.
    const double att = 1 - 0.3 - 0.2, n_dot_l = 0.8;
    const Rgb filtered = (kP * 0.3 + Rgb{0.2, 0.2, 0.2}) * kBackground;
    expect_every_pixel(render(lit_sheet()), (kRhoA * kIa + kRhoD * n_dot_l) * att + filtered, 1e-7);
    // An injected fault (the report's self-check) scales one light's diffuse here too.
    RenderOptions faulty;
    faulty.fault = {FaultInjection::Kind::kScaleTerm, kTermDiffuse, "sun", 2};
    expect_every_pixel(render(lit_sheet(), faulty),
                       (kRhoA * kIa + kRhoD * (2 * n_dot_l)) * att + filtered, 1e-7);
}

TEST(TransparencyRender, ASurfaceAtTheTraceLimitSeesBlackThroughItself) {
    // Shaded at level max_trace_level = 1, every child ray is black, even one of ior 1
    // (docs/povray-facts.md §12).
    const json m = {{"clear", {{"transmission", transmission({1, 1, 1}, 0, 1)}}}};
    const Image image =
        render(transparency_scene(sheets_scene(m, json::array({sheet("a", 0, "clear")}), 1)));
    expect_every_pixel(image, {0, 0, 0});
}

TEST(TransparencyRender, ContinuedRaysUseNoTraceLevel) {
    // Three ior-1 sheets below max_trace_level 2: each crossing continues the ray at the same
    // level, so the background is seen through all three.
    const json m = {{"clear", {{"transmission", transmission({1, 1, 1}, 0, 1)}}}};
    const json objects = {sheet("a", 0, "clear"), sheet("b", -1, "clear"), sheet("c", -2, "clear")};
    expect_every_pixel(render(transparency_scene(sheets_scene(m, objects, 2))), kBackground);
    // With refraction (a different ior behind each surface) each crossing takes a level; a
    // perpendicular ray is not bent, so the result is black only from the trace limit.
    const json refracting = {sheet("a", 0, "clear", 1.5), sheet("b", -1, "clear", 1.2)};
    expect_every_pixel(render(transparency_scene(sheets_scene(m, refracting, 2))), {0, 0, 0});
    expect_every_pixel(render(transparency_scene(sheets_scene(m, refracting, 3))), kBackground,
                       1e-7);
}

TEST(TransparencyRender, ShadowThroughATransmitHalfSphereIsAQuarter) {
    // The shadow ray crosses both surfaces of a transmit-0.5 sphere: 0.5² (docs/povray-facts.md
    // §10), never refracted (ior 1.5). The camera looks straight down at the middle of the shadow.
    const Rgb rho_d{0.6, 0.6, 0.6};
    const json j = {
        {"crosscheck_scene", 2},
        {"image", {{"width", 4}, {"height", 4}}},
        {"camera",
         {{"type", "orthographic"},
          {"position", {-1, 5, 0}},
          {"look_at", {-1, 0, 0}},
          {"up", {0, 0, -1}},
          {"view_width", 0.2}}},
        {"max_trace_level", 2},
        {"lights",
         {{{"name", "sun"},
           {"type", "directional"},
           {"direction", {-1, -1, 0}},
           {"intensity", {1, 1, 1}},
           {"shadows", true}}}},
        {"materials",
         {{"floor", {{"diffuse", {rho_d.r, rho_d.g, rho_d.b}}}},
          {"glass", {{"transmission", transmission({1, 1, 1}, 0, 0.5)}}}}},
        {"objects",
         {{{"name", "floor"},
           {"type", "plane"},
           {"normal", {0, 1, 0}},
           {"offset", 0},
           {"material", "floor"}},
          {{"name", "ball"},
           {"type", "sphere"},
           {"center", {0, 1, 0}},
           {"radius", 0.5},
           {"material", "glass"},
           {"interior", {{"ior", 1.5}}}}}},
    };
    expect_every_pixel(render(transparency_scene(j)), rho_d * (std::sqrt(0.5) * 0.25), 1e-7);
}

TEST(TransparencyRender, ImageDoesNotDependOnTheThreadCount) {
    // Nested Fresnel spheres, a faded one and a lit floor, in perspective.
    json j = sheets_scene(
        {{"glass",
          {{"transmission", transmission({0.9, 1, 0.9}, 0.3, 0.6)},
           {"fresnel_mirror", {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}}}}},
         {"floor", {{"diffuse", {0.6, 0.6, 0.6}}}}},
        {{{"name", "outer"},
          {"type", "sphere"},
          {"center", {0, 0, 0}},
          {"radius", 1},
          {"material", "glass"},
          {"interior", {{"ior", 1.33}}}},
         {{"name", "inner"},
          {"type", "sphere"},
          {"center", {0.2, 0, 0}},
          {"radius", 0.4},
          {"material", "glass"},
          {"interior",
           {{"ior", 2}, {"fade", {{"distance", 0.3}, {"power", 2}, {"color", {1, 0.5, 0}}}}}}},
         {{"name", "floor"},
          {"type", "plane"},
          {"normal", {0, 1, 0}},
          {"offset", -1},
          {"material", "floor"}}},
        8);
    j["image"] = {{"width", 48}, {"height", 32}};
    j["camera"] = {{"type", "perspective"},
                   {"position", {0, 1, 4}},
                   {"look_at", {0, 0, 0}},
                   {"up", {0, 1, 0}},
                   {"fov_degrees", 50}};
    j["lights"] = {{{"name", "key"},
                    {"type", "point"},
                    {"position", {2, 4, 3}},
                    {"intensity", {1, 1, 1}},
                    {"falloff", {{"type", "none"}}},
                    {"shadows", true}}};
    const Scene scene = transparency_scene(j);
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_EQ(render(scene, one).pixels, render(scene, two).pixels);
}

// ---------------------------------------------------------------------------------------------
// The rules.

double ior_table(int object) {
    static const double kIor[] = {1.5, 2.0, 1.33};
    return kIor[object];
}

TEST(TransparencyRules, InteriorListOfNestedAndOverlappingObjects) {
    // Nested A (B B) A: 1/nA, nA/nB, nB/nA, nA/1 (docs/povray-facts.md §8.1).
    Passage p = pass_surface({}, 0, ior_table);
    EXPECT_DOUBLE_EQ(p.eta, 1 / 1.5);
    EXPECT_EQ(p.after, InteriorList{0});
    p = pass_surface(p.after, 1, ior_table);
    EXPECT_DOUBLE_EQ(p.eta, 1.5 / 2.0);
    EXPECT_EQ(p.after, (InteriorList{0, 1}));
    p = pass_surface(p.after, 1, ior_table);
    EXPECT_DOUBLE_EQ(p.eta, 2.0 / 1.5);
    p = pass_surface(p.after, 0, ior_table);
    EXPECT_DOUBLE_EQ(p.eta, 1.5);
    EXPECT_TRUE(p.after.empty());
    // Overlapping A (B A) B: leaving A while B is last continues straight on.
    p = pass_surface({0, 1}, 0, ior_table);
    EXPECT_TRUE(is_continuation(p.eta));
    EXPECT_EQ(p.after, InteriorList{1});
}

TEST(TransparencyRules, FresnelRelativeIorQuirkOnLeavingANestedObject) {
    EXPECT_DOUBLE_EQ(fresnel_relative_ior({}, 0, ior_table), 1.5);
    EXPECT_DOUBLE_EQ(fresnel_relative_ior({0}, 0, ior_table), 1 / 1.5);
    EXPECT_DOUBLE_EQ(fresnel_relative_ior({0}, 1, ior_table), 2.0 / 1.5);
    // Leaving B inside A: n(last)/n(B) with B last, so n = 1 (docs/povray-facts.md §9).
    EXPECT_DOUBLE_EQ(fresnel_relative_ior({0, 1}, 1, ior_table), 1.0);
}

TEST(TransparencyRules, FresnelAtNormalIncidenceAndBeyondTheCriticalAngle) {
    const FresnelMirror f{{0, 0, 0}, {1, 1, 1}};
    const double n = 1.5, r0 = (n - 1) * (n - 1) / ((n + 1) * (n + 1));
    EXPECT_NEAR(fresnel_reflectance(f, n, 1.0).g, r0, 1e-15);
    EXPECT_NEAR(fresnel_reflectance(f, n, 0.0).g, 1.0, 1e-15);  // grazing
    // n < 1 beyond the critical angle (n² + c² − 1 ≤ 0): max.
    EXPECT_EQ(fresnel_reflectance({{0.1, 0.1, 0.1}, {0.7, 0.8, 0.9}}, 0.7, 0.5),
              (Rgb{0.7, 0.8, 0.9}));
    // F between min and max.
    const Rgb mixed = fresnel_reflectance({{0.2, 0.2, 0.2}, {1, 1, 1}}, n, 1.0);
    EXPECT_NEAR(mixed.r, 0.2 + 0.8 * r0, 1e-15);
}

TEST(TransparencyRules, RefractionFollowsSnellAndReflectsTotallyBeyondTheCriticalAngle) {
    const Vec3 N{0, 0, 1};
    const double theta = 0.6, eta = 1 / 1.5;
    const Vec3 D{std::sin(theta), 0, -std::cos(theta)};
    const auto T = refract(D, N, eta);
    ASSERT_TRUE(T.has_value());
    EXPECT_NEAR(T->x, eta * std::sin(theta), 1e-15);  // sin θt = eta·sin θi
    EXPECT_NEAR(length(*T), 1, 1e-15);
    EXPECT_FALSE(refract({std::sin(1.0), 0, -std::cos(1.0)}, N, 1.5).has_value());  // 1.5·sin 1 > 1
}

TEST(TransparencyRules, FadeFormulas) {
    const InteriorFade power2{0.5, 2, {0.2, 0.4, 0.6}};
    // d = fd: fc + (1 − fc)/2.
    EXPECT_NEAR(fade_factor(power2, 0.5).r, 0.2 + 0.8 / 2, 1e-15);
    EXPECT_NEAR(fade_factor(power2, 1.0).b, 0.6 + 0.4 / 5, 1e-15);
    // power ≥ 1000: exp(−(1 − fc)·d/fd), from 1000 itself.
    const InteriorFade exponential{0.5, 1000, {0.2, 0.4, 0.6}};
    EXPECT_NEAR(fade_factor(exponential, 1.0).g, std::exp(-0.6 * 2), 1e-15);
}

TEST(TransparencyRules, FilterColourAndOpacity) {
    const Transmission t{{1.0, 0.5, 0.0}, 0.4, 0.2, false};
    const Rgb f = filter_colour(t);
    EXPECT_DOUBLE_EQ(f.r, 0.6);
    EXPECT_DOUBLE_EQ(f.g, 0.4);
    EXPECT_DOUBLE_EQ(f.b, 0.2);
    EXPECT_DOUBLE_EQ(opacity(t), 1 - 0.4 - 0.2);
}

// ---------------------------------------------------------------------------------------------
// Scene format version 2.

json v2_scene() {
    const json m = {{"glass",
                     {{"transmission", transmission({1, 1, 1}, 0, 0.9)},
                      {"fresnel_mirror", {{"min", {0, 0, 0}}, {"max", {1, 1, 1}}}}}}};
    return sheets_scene(m, json::array({sheet("a", 0, "glass", 1.5)}), 3);
}

void expect_transparency_rejected(const json& j, const std::string& pointer,
                                  const std::string& expected) {
    try {
        transparency_scene(j);
        ADD_FAILURE() << "accepted; expected a rejection at " << pointer;
    } catch (const SceneError& e) {
        EXPECT_EQ(e.json_path(), pointer) << e.what();
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
}

TEST(TransparencyFormat, VersionTwoSceneLoads) {
    json j = v2_scene();
    j["objects"][0]["interior"]["fade"] = {
        {"distance", 0.5}, {"power", 2}, {"color", {0.1, 0.2, 0.3}}};
    const Scene s = transparency_scene(j);
    ASSERT_TRUE(s.materials[0].transmission.has_value());
    EXPECT_EQ(s.materials[0].transmission->transmit, 0.9);
    ASSERT_TRUE(s.materials[0].fresnel_mirror.has_value());
    ASSERT_TRUE(s.objects[0].interior.has_value());
    EXPECT_EQ(s.objects[0].interior->ior, 1.5);
    EXPECT_EQ(s.objects[0].interior->fade->power, 2);
    EXPECT_TRUE(uses_transparency(s));
}

TEST(TransparencyFormat, VersionOneSceneCannotUseVersionTwoKeys) {
    json j = v2_scene();
    j["crosscheck_scene"] = 1;
    expect_transparency_rejected(j, "/materials/glass/transmission",
                                 "a key of scene format version 2");
    j["materials"]["glass"] = {{"diffuse", {0.5, 0.5, 0.5}}};
    expect_transparency_rejected(j, "/objects/0/interior", "a key of scene format version 2");
}

TEST(TransparencyFormat, ATransmittingObjectStatesItsInterior) {
    json j = v2_scene();
    j["objects"][0].erase("interior");
    expect_transparency_rejected(j, "/objects/0/interior", "missing required key \"interior\"");
}

TEST(TransparencyFormat, EveryTransmissionKeyIsRequired) {
    json j = v2_scene();
    j["materials"]["glass"]["transmission"].erase("conserve_energy");
    expect_transparency_rejected(j, "/materials/glass/transmission/conserve_energy",
                                 "missing required key");
    j = v2_scene();
    j["materials"]["glass"]["transmission"]["filter"] = 1.5;
    expect_transparency_rejected(j, "/materials/glass/transmission/filter", "a number in [0, 1]");
    j = v2_scene();
    j["objects"][0]["interior"]["ior"] = 0;
    expect_transparency_rejected(j, "/objects/0/interior/ior",
                                 "got 0, expected a number in [1e-3, 1e3]");
    // 1e160 would square to infinity in the refracted direction (scene/limits.h).
    j["objects"][0]["interior"]["ior"] = 1e160;
    expect_transparency_rejected(j, "/objects/0/interior/ior", "expected a number in [1e-3, 1e3]");
}

TEST(TransparencyFormat, MirrorAndFresnelMirrorAreExclusive) {
    json j = v2_scene();
    j["materials"]["glass"]["mirror"] = {0.5, 0.5, 0.5};
    expect_transparency_rejected(j, "/materials/glass/fresnel_mirror", "are exclusive");
}

TEST(TransparencyFormat, AreaLightsAreRefusedWithTransparency) {
    json j = v2_scene();
    j["lights"] = {{{"name", "panel"},
                    {"type", "grid_area"},
                    {"center", {0, 3, 3}},
                    {"axis1", {1, 0, 0}},
                    {"axis2", {0, 0, 1}},
                    {"samples1", 2},
                    {"samples2", 2},
                    {"intensity", {1, 1, 1}},
                    {"falloff", {{"type", "none"}}},
                    {"shadows", true}}};
    expect_transparency_rejected(j, "/lights/0/type", "an area light in a scene with transmission");
}

}  // namespace
}  // namespace cc
