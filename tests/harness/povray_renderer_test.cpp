// render_povray_reference end to end with the installed POV-Ray (skipped when it is absent), and
// its failures with a missing or failing executable (which need no POV-Ray).
#include "harness/references/povray_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "core/atomic_file.h"
#include "harness/process/subprocess.h"
#include "scene/scene_loader.h"
#include "temp_dir.h"

namespace cc {
namespace {

using json = nlohmann::json;

// An 8×6 orthographic view of a plane filling the image, lit only by the ambient light:
// every pixel is ρa·Ia.
Scene ambient_scene(double ambient_light, double rho_a) {
    const json j = {
        {"crosscheck_scene", 1},
        {"image", {{"width", 8}, {"height", 6}}},
        {"camera",
         {{"type", "orthographic"},
          {"position", {0, 0, 5}},
          {"look_at", {0, 0, 0}},
          {"up", {0, 1, 0}},
          {"view_width", 2}}},
        {"ambient_light", {ambient_light, ambient_light, ambient_light}},
        {"lights", json::array()},
        {"materials", {{"glow", {{"ambient", {rho_a, rho_a, rho_a}}}}}},
        {"objects", json::array({{{"name", "wall"},
                                  {"type", "plane"},
                                  {"normal", {0, 0, 1}},
                                  {"offset", 0},
                                  {"material", "glow"}}})},
    };
    return parse_scene(j.dump(), "/nonexistent/povray_renderer_test.json");
}

bool have_povray() {
    return find_executable("povray").has_value();
}

PovrayOptions options() {
    PovrayOptions o;
    o.threads = 2;
    o.timeout = std::chrono::seconds(120);
    return o;
}

// Every value of `image` within `tolerance` of `want`; reports the worst.
void expect_everywhere_near(const Image& image, double want, double tolerance) {
    double worst = 0;
    for (float v : image.pixels) worst = std::max(worst, std::abs(static_cast<double>(v) - want));
    EXPECT_LE(worst, tolerance) << "largest |value − " << want << "| = " << worst;
}

TEST(PovrayRendererTest, AmbientPlaneMatchesWithinOneEncodingStep) {
    if (!have_povray()) GTEST_SKIP() << "POV-Ray (povray) is not installed on PATH";
    const Reference ref = render_povray_reference(ambient_scene(1, 0.3), options());
    ASSERT_EQ(ref.image.width, 8);
    ASSERT_EQ(ref.image.height, 6);

    const json& p = ref.provenance;
    ASSERT_TRUE(p.contains("renderer_version")) << p.dump(2);
    const std::string version = p["renderer_version"].get<std::string>();
    EXPECT_TRUE(std::regex_match(version, std::regex(R"([0-9]+\.[0-9]+\.[0-9]+(\.[0-9]+)?)")))
        << version;
    EXPECT_EQ(p["renderer"], "povray");
    ASSERT_TRUE(p.contains("light_scale_k"));
    ASSERT_TRUE(p.contains("encoding_step"));
    const double k = p["light_scale_k"].get<double>();
    EXPECT_EQ(k, 1);
    EXPECT_DOUBLE_EQ(p["encoding_step"].get<double>(), k / 65535);
    EXPECT_EQ(p["commands"].size(), 2u);
    EXPECT_TRUE(p["approximations"].is_array());

    expect_everywhere_near(ref.image, 0.3, k / 65535);
}

TEST(PovrayRendererTest, BrightSceneIsScaledByAPowerOfTwo) {
    if (!have_povray()) GTEST_SKIP() << "POV-Ray (povray) is not installed on PATH";
    // ρa·Ia = 0.8 × 3.5 = 2.8: out of a PNG's [0, 1] unless the lights are scaled by 1/4.
    const Reference ref = render_povray_reference(ambient_scene(3.5, 0.8), options());
    const double k = ref.provenance["light_scale_k"].get<double>();
    EXPECT_EQ(k, 4);
    EXPECT_DOUBLE_EQ(ref.provenance["encoding_step"].get<double>(), k / 65535);
    expect_everywhere_near(ref.image, 2.8, k / 65535);
}

// A drift check's render at the committed k is one POV-Ray run, and the same image bit for bit.
TEST(PovrayRendererTest, RenderAtAGivenScaleSkipsThePrePass) {
    if (!have_povray()) GTEST_SKIP() << "POV-Ray (povray) is not installed on PATH";
    const Scene scene = ambient_scene(3.5, 0.8);
    const Reference found = render_povray_reference(scene, options());
    ASSERT_EQ(found.provenance["commands"].size(), 2u);  // the pre-pass, then the render
    const double k = found.provenance["light_scale_k"].get<double>();
    const Reference given = render_povray_reference(scene, options(), k);
    EXPECT_EQ(given.provenance["commands"].size(), 1u);
    EXPECT_EQ(given.provenance["light_scale_k"].get<double>(), k);
    EXPECT_EQ(given.image.pixels, found.image.pixels);
}

TEST(PovrayRendererTest, MissingExecutableIsARendererFailureSayingNotFound) {
    PovrayOptions o = options();
    o.executable = "/nonexistent/povray";
    try {
        render_povray_reference(ambient_scene(1, 0.3), o);
        FAIL() << "no RendererFailure";
    } catch (const RendererFailure& e) {
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
    }
}

// An executable shell script in `dir` with the given body.
std::filesystem::path script(const test::TempDir& dir, const std::string& name,
                             const std::string& body) {
    const auto path = dir.path() / name;
    write_text_file(path, "#!/bin/sh\n" + body);
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
    return path;
}

TEST(PovrayRendererTest, FailingExecutableIsARendererFailureWithItsStderr) {
    const test::TempDir dir;
    PovrayOptions o = options();
    o.executable = script(dir, "fake-povray", "echo boom >&2\nexit 1\n").string();
    try {
        render_povray_reference(ambient_scene(1, 0.3), o);
        FAIL() << "no RendererFailure";
    } catch (const RendererFailure& e) {
        EXPECT_NE(std::string(e.what()).find("boom"), std::string::npos) << e.what();
    }
}

TEST(PovrayRendererTest, RenderFailureAfterTheVersionCheckCarriesStderrAndStatus) {
    // Answers --version like POV-Ray, then fails the render itself.
    const test::TempDir dir;
    PovrayOptions o = options();
    o.executable = script(dir, "fake-povray",
                          "if [ \"$1\" = --version ]; then echo 'POV-Ray 3.7.0.10'; exit 0; fi\n"
                          "echo 'boom: cannot render' >&2\nexit 1\n")
                       .string();
    EXPECT_EQ(povray_version(o), "3.7.0.10");
    try {
        render_povray_reference(ambient_scene(1, 0.3), o);
        FAIL() << "no RendererFailure";
    } catch (const RendererFailure& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("boom: cannot render"), std::string::npos) << m;
        EXPECT_NE(m.find("status 1"), std::string::npos) << m;
    }
}

TEST(PovrayRendererTest, SuccessWithoutAnImageIsARendererFailure) {
    const test::TempDir dir;
    PovrayOptions o = options();
    o.executable = script(dir, "fake-povray",
                          "if [ \"$1\" = --version ]; then echo 'POV-Ray 3.7.0.10'; fi\n"
                          "echo 'wrote nothing' >&2\nexit 0\n")
                       .string();
    try {
        render_povray_reference(ambient_scene(1, 0.3), o);
        FAIL() << "no RendererFailure";
    } catch (const RendererFailure& e) {
        EXPECT_NE(std::string(e.what()).find("wrote no image"), std::string::npos) << e.what();
    }
}

TEST(PovrayRendererTest, BoxFilterAveragesBlocks) {
    Image image(4, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) image.set(x, y, Rgb{double(x), double(y), double(x * y)});
    }
    const Image out = box_filter(image, 2);
    ASSERT_EQ(out.width, 2);
    ASSERT_EQ(out.height, 1);
    const Rgb left = out.at(0, 0), right = out.at(1, 0);
    EXPECT_DOUBLE_EQ(left.r, 0.5);
    EXPECT_DOUBLE_EQ(left.g, 0.5);
    EXPECT_DOUBLE_EQ(left.b, 0.25);
    EXPECT_DOUBLE_EQ(right.r, 2.5);
    EXPECT_DOUBLE_EQ(right.g, 0.5);
    EXPECT_DOUBLE_EQ(right.b, 1.25);
    EXPECT_EQ(box_filter(image, 1).pixels, image.pixels);
}

}  // namespace
}  // namespace cc
