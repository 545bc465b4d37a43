// The bench's choice of the cheapest setting within a scene's tolerance (harness/bench/cheapest.h),
// on small synthetic sweeps, and the tolerance it applies (harness/bench/tolerance.h) on small
// images. No bench is run, no time is measured.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "engine/integrator.h"
#include "harness/bench/bench.h"
#include "harness/bench/cheapest.h"
#include "harness/bench/tolerance.h"
#include "scene/scene_loader.h"
#include "scene/scene_writer.h"

namespace cc {
namespace {

BenchPoint point(const std::string& config, double seconds, double rms, bool within,
                 bool stated = false, const std::string& method = "engine") {
    BenchPoint b;
    b.scene = "s";
    b.method = method;
    b.config = config;
    b.median_seconds = b.min_seconds = b.max_seconds = seconds;
    b.rms_error = rms;
    b.within_tolerance = within;
    b.stated = stated;
    return b;
}

BenchChoice choose(const std::vector<BenchPoint>& points, const std::string& reason = "") {
    return choose_cheapest("s", points, "z-test", "z-test, RMS at most the stated's", 0.01, reason);
}

TEST(BenchCheapest, TheFastestPointWithinTheToleranceIsChosen) {
    const std::vector<BenchPoint> sweep = {
        point("4 paths", 0.1, 0.03, false),  // faster, not within
        point("16 paths", 0.4, 0.009, true),
        point("64 paths", 1.6, 0.004, true, true),
        point("32 paths", 0.8, 0.006, true),
    };
    const BenchChoice c = choose(sweep);
    EXPECT_TRUE(c.found);
    EXPECT_EQ(c.cheapest, "16 paths");
    EXPECT_DOUBLE_EQ(c.cheapest_seconds, 0.4);
    EXPECT_DOUBLE_EQ(c.cheapest_rms, 0.009);
    EXPECT_TRUE(c.has_stated);
    EXPECT_EQ(c.stated, "64 paths");
    EXPECT_TRUE(c.stated_within);
    EXPECT_DOUBLE_EQ(c.factor, 4.0);
    EXPECT_EQ(c.verdict, StatedVerdict::kCostlier);
    EXPECT_TRUE(c.needs_reason());
    const BenchChoice kept = choose(sweep, "sharper z-test");
    EXPECT_EQ(kept.verdict, StatedVerdict::kCostlier);
    EXPECT_FALSE(kept.needs_reason());
    EXPECT_NE(kept.summary().find("sharper z-test"), std::string::npos) << kept.summary();
    EXPECT_NE(kept.summary().find("4x the cheapest"), std::string::npos) << kept.summary();
}

TEST(BenchCheapest, NoPointWithinTheTolerance) {
    const BenchChoice c =
        choose({point("1 path", 0.1, 0.2, false, true), point("64 paths", 2.0, 0.02, false)});
    EXPECT_FALSE(c.found);
    EXPECT_EQ(c.verdict, StatedVerdict::kNoneWithin);
    EXPECT_DOUBLE_EQ(c.factor, 0);
    EXPECT_FALSE(c.needs_reason());
    EXPECT_NE(c.summary().find("no engine setting within"), std::string::npos);
}

TEST(BenchCheapest, TheStatedSettingIsTheCheapest) {
    const BenchChoice c =
        choose({point("spp 1x1", 0.01, 0.05, false), point("spp 2x2", 0.03, 0.005, true, true),
                point("spp 4x4", 0.1, 0.001, true)});
    EXPECT_EQ(c.cheapest, "spp 2x2");
    EXPECT_EQ(c.verdict, StatedVerdict::kCheapest);
    EXPECT_DOUBLE_EQ(c.factor, 1.0);
    EXPECT_FALSE(c.needs_reason());
}

TEST(BenchCheapest, AStatedPointWhoseTimesOverlapTheCheapestsIsTheCheapest) {
    BenchPoint fastest = point("spp 2x2, area 3x3", 0.030, 0.005, true);
    fastest.min_seconds = 0.028;
    fastest.max_seconds = 0.034;
    BenchPoint stated = point("spp 2x2, robust on", 0.031, 0.005, true, true);
    stated.min_seconds = 0.029;
    stated.max_seconds = 0.036;
    const BenchChoice c = choose({fastest, stated});
    EXPECT_EQ(c.cheapest, "spp 2x2, area 3x3");
    EXPECT_EQ(c.verdict, StatedVerdict::kCheapest) << "not measurably slower";
    stated.min_seconds = 0.035;
    EXPECT_EQ(choose({fastest, stated}).verdict, StatedVerdict::kCostlier);
}

// Embree's ROBUST flag is the engine's, not a setting a scene can state: a faster point with it
// off is no cheaper setting of the scene.
TEST(BenchCheapest, ARobustOffPointIsNoSettingOfTheScene) {
    const BenchChoice c = choose({point("spp 1x1, robust off", 0.01, 0.001, true),
                                  point("spp 1x1, robust on", 0.02, 0.001, true, true)});
    EXPECT_EQ(c.cheapest, "spp 1x1, robust on");
    EXPECT_EQ(c.verdict, StatedVerdict::kCheapest);
    EXPECT_FALSE(scene_can_state(point("spp 1x1, robust off", 0, 0, true)));
    EXPECT_FALSE(scene_can_state(point("+AM1", 0, 0, true, false, "povray")));
}

// With `against` the choice's errors are the points' scene_rms, the chart's axis.
TEST(BenchCheapest, TheErrorsAreAgainstTheScenesReferenceWhenGiven) {
    BenchPoint stated = point("spp 1x1", 0.01, 0.008, true, true);
    stated.scene_rms = 2e-6;
    const BenchChoice c = choose_cheapest("s", {stated}, "per pixel", "t", 4e-5, "",
                                          "the committed povray reference");
    EXPECT_DOUBLE_EQ(c.stated_rms, 2e-6);
    EXPECT_DOUBLE_EQ(c.cheapest_rms, 2e-6);
    EXPECT_EQ(c.against, "the committed povray reference");
    EXPECT_DOUBLE_EQ(stated.chart_error(), 2e-6);
    stated.scene_rms = -1;
    EXPECT_DOUBLE_EQ(stated.chart_error(), 0.008);
}

TEST(BenchCheapest, AStatedSettingOutsideTheToleranceMissesIt) {
    const BenchChoice c =
        choose({point("spp 1x1", 0.01, 0.05, false, true), point("spp 8x8", 0.5, 0.001, true)});
    EXPECT_EQ(c.verdict, StatedVerdict::kMisses);
    EXPECT_FALSE(c.stated_within);
    EXPECT_DOUBLE_EQ(c.factor, 0.02);
    EXPECT_FALSE(c.needs_reason());
}

TEST(BenchCheapest, OnlyTheScenesEnginePointsCount) {
    std::vector<BenchPoint> sweep = {point("256 samples", 0.05, 0.001, true, false, "cycles"),
                                     point("spp 8x8", 0.5, 0.002, true, true)};
    BenchPoint other = point("spp 1x1", 0.001, 0, true);
    other.scene = "another";
    sweep.push_back(other);
    sweep.push_back(point("8 segments", 0.2, 0.003, true, false, "engine-tessellation"));
    const BenchChoice c = choose(sweep);
    EXPECT_EQ(c.cheapest, "8 segments");
    EXPECT_DOUBLE_EQ(c.factor, 2.5);
}

TEST(BenchCheapest, NoToleranceNoChoiceAndVerdictNamesReadBack) {
    const BenchChoice c = choose_cheapest("s", {point("spp 1x1", 0.01, 0, false, true)}, "none",
                                          "the scene states no tolerance", 0, "");
    EXPECT_EQ(c.verdict, StatedVerdict::kNoTolerance);
    for (const auto v :
         {StatedVerdict::kCheapest, StatedVerdict::kCostlier, StatedVerdict::kMisses,
          StatedVerdict::kNoneWithin, StatedVerdict::kNoStated, StatedVerdict::kNoTolerance}) {
        EXPECT_EQ(stated_verdict_from_name(stated_verdict_name(v)), v);
    }
    EXPECT_THROW((void)stated_verdict_from_name("cheap"), std::invalid_argument);
}

// bench --perf's table carries each choice: the cheapest's time, the stated one's, their factor.
TEST(BenchCheapest, ThePerfTableHasARowPerChoice) {
    const BenchChoice c =
        choose({point("16 paths", 0.4, 0.009, true), point("64 paths", 1.6, 0.004, true, true)});
    const auto rows = choice_figures({c});
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].group, kChoiceGroup);
    EXPECT_EQ(rows[0].what, "s");
    EXPECT_DOUBLE_EQ(rows[0].engine_seconds, 0.4);
    EXPECT_DOUBLE_EQ(rows[0].other_seconds, 1.6);
    EXPECT_DOUBLE_EQ(rows[0].ratio, 4.0);
    EXPECT_EQ(rows[0].note, c.summary());
}

Image flat_image(float v, int size = 10) {
    Image im;
    im.width = size;
    im.height = size;
    im.pixels.assign(std::size_t(size) * size * 3, v);
    return im;
}

// A per-pixel tolerance of a scene with a deterministic reference of encoding step 1e-3: fail
// 1e-3, at most 1 % of the pixels over it (one of 100), none over 0.1 × the reference's maximum.
struct PerPixelCase {
    Scene scene;
    BenchTolerance t;
    PerPixelCase() {
        scene.source = "synthetic.json";
        scene.meta.tolerance = Tolerance{1, 1, 0.1, "synthetic"};
        t.criterion = BenchCriterion::kPerPixel;
        t.renderer = "povray";
        t.reference = {flat_image(0.5f), {{"encoding_step", 1e-3}}};
        t.thresholds = thresholds_for(*scene.meta.tolerance, t.reference);
    }
};

TEST(BenchTolerance, PerPixelIsChecksComparisonWithTheCommittedReference) {
    const PerPixelCase c;
    EXPECT_TRUE(per_pixel_test(c.t, c.scene, c.t.reference.image).pass);
    EXPECT_DOUBLE_EQ(per_pixel_test(c.t, c.scene, c.t.reference.image).rms, 0);
    Image one = c.t.reference.image;
    one.pixels[0] += 0.02f;  // one pixel over fail, under hard_fail
    EXPECT_TRUE(per_pixel_test(c.t, c.scene, one).pass);
    Image two = one;
    two.pixels[3] += 0.02f;  // a second pixel: 2 % > 1 %
    const ToleranceTest failed = per_pixel_test(c.t, c.scene, two);
    EXPECT_FALSE(failed.pass);
    EXPECT_NEAR(failed.rms, std::sqrt(2 * 0.02 * 0.02 / 300), 1e-6);
    EXPECT_NE(failed.note.find("2 pixels over"), std::string::npos) << failed.note;
    Image hard = c.t.reference.image;
    hard.pixels[0] += 0.2f;  // over hard_fail
    EXPECT_FALSE(per_pixel_test(c.t, c.scene, hard).pass);
}

// The reference darker than the image on two pixels, within a one-sided bound: explained, as
// `check` explains them. Brighter on two: no one-sided bound can explain them, and the bound is not
// computed.
TEST(BenchTolerance, AOneSidedBoundIsAskedForOnlyWhenItCouldBringTheImageWithin) {
    const PerPixelCase c;
    int asked = 0;
    const DifferenceBound bound = [&] {
        ++asked;
        return ComputedBound{flat_image(0.05f), false, "a synthetic bound"};
    };
    Image brighter = c.t.reference.image;
    brighter.pixels[0] += 0.03f;
    brighter.pixels[3] += 0.03f;
    const ToleranceTest explained = per_pixel_test(c.t, c.scene, brighter, bound);
    EXPECT_TRUE(explained.pass) << explained.note;
    EXPECT_EQ(asked, 1);
    EXPECT_NE(explained.note.find("2 pixels explained by a synthetic bound"), std::string::npos)
        << explained.note;
    EXPECT_DOUBLE_EQ(explained.rms, 0) << "the explained pixels are left out of its error";
    Image darker = c.t.reference.image;
    darker.pixels[0] -= 0.03f;
    darker.pixels[3] -= 0.03f;
    EXPECT_FALSE(per_pixel_test(c.t, c.scene, darker, bound).pass);
    EXPECT_EQ(asked, 1) << "a bound that cannot explain the failing pixels is not computed";
    EXPECT_TRUE(per_pixel_test(c.t, c.scene, c.t.reference.image, bound).pass);
    EXPECT_EQ(asked, 1) << "nor is it for an image that passes without it";
}

// Eight seeded runs of an unbiased estimate with standard deviation 0.01 per value, against a
// reference of mean 0.5 whose mean has the variance of 8 such runs: the z-test passes; the same
// runs biased by 0.02 fail it. The RMS condition then holds a point to the stated one's error.
TEST(BenchTolerance, TheZTestOfTheSeededRunsAndTheStatedSettingsRms) {
    BenchTolerance t;
    t.criterion = BenchCriterion::kZTest;
    t.reference = {flat_image(0.5f, 16), {{"statistical", true}}};
    t.variance = flat_image(float(0.01 * 0.01 / 8), 16);
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0, 0.01f);
    std::vector<Image> runs, biased;
    for (int r = 0; r < 8; ++r) {
        Image im = flat_image(0.5f, 16);
        for (float& v : im.pixels) v += noise(rng);
        runs.push_back(im);
        for (float& v : im.pixels) v += 0.02f;
        biased.push_back(im);
    }
    const ToleranceTest unbiased = z_test_of_runs(t, runs);
    EXPECT_TRUE(unbiased.pass) << unbiased.note;
    EXPECT_NEAR(unbiased.rms, 0.01, 0.001) << "the first run's RMS error";
    EXPECT_NE(unbiased.note.find("8 seeded runs"), std::string::npos) << unbiased.note;
    const ToleranceTest off = z_test_of_runs(t, biased);
    EXPECT_FALSE(off.pass) << off.note;
    EXPECT_TRUE(within_z_tolerance(unbiased, unbiased.rms)) << "the stated point is within";
    EXPECT_TRUE(within_z_tolerance(unbiased, unbiased.rms * 1.5));
    EXPECT_FALSE(within_z_tolerance(unbiased, unbiased.rms * 0.9)) << "noisier than the stated";
    EXPECT_FALSE(within_z_tolerance(off, 1.0)) << "a biased point is never within";
}

// The criterion the scene's own test uses: a POV-Ray reference is per pixel with the scene's
// meta.tolerance at its encoding step; a statistical Cycles reference is the z-test.
TEST(BenchTolerance, TheCriterionFollowsTheScenesCommittedReference) {
    const std::filesystem::path root(CROSSCHECK_SOURCE_DIR);
    const Scene delta = load_scene(root / "scenes" / "area-light-soft-shadows.json");
    const BenchTolerance d = bench_tolerance(delta, root / "references", "povray");
    ASSERT_EQ(d.criterion, BenchCriterion::kPerPixel) << d.description;
    EXPECT_EQ(d.renderer, "povray");
    EXPECT_GT(d.thresholds.fail, 0);
    EXPECT_DOUBLE_EQ(d.thresholds.hard_fail,
                     delta.meta.tolerance->hard_fail * max_value(d.reference.image));
    EXPECT_GT(d.line_rms, d.thresholds.fail * 0.99);
    const Scene sampled = load_scene(root / "scenes" / "cornell-box-1.json");
    const BenchTolerance n = bench_tolerance(sampled, root / "references", "blender");
    ASSERT_EQ(n.criterion, BenchCriterion::kZTest) << n.description;
    EXPECT_EQ(n.variance.width, sampled.image.width);
    const BenchTolerance none = bench_tolerance(delta, root / "no-references", "povray");
    EXPECT_EQ(none.criterion, BenchCriterion::kNone);
    EXPECT_NE(none.description.find("no committed reference"), std::string::npos);
}

// A correct exact scene meets its own tolerance as it states itself: lambert-point at one ray per
// pixel (its centre, as its POV-Ray reference) passes; supersampled 4x4, it averages each pixel's
// footprint and fails on the sphere's outline.
TEST(BenchTolerance, AnExactScenesStatedSettingMeetsItsOwnTolerance) {
    const std::filesystem::path root(CROSSCHECK_SOURCE_DIR);
    const Scene scene = load_scene(root / "scenes" / "lambert-point.json");
    const BenchTolerance t = bench_tolerance(scene, root / "references", "povray");
    ASSERT_EQ(t.criterion, BenchCriterion::kPerPixel) << t.description;
    RenderOptions ro;
    ro.threads = 1;
    const ToleranceTest stated = per_pixel_test(t, scene, render(scene, ro));
    EXPECT_TRUE(stated.pass) << stated.note;
    EXPECT_LT(stated.rms, t.line_rms);
    ro.supersampling = 4;
    const ToleranceTest averaged = per_pixel_test(t, scene, render(scene, ro));
    EXPECT_FALSE(averaged.pass) << averaged.note;
    EXPECT_GT(averaged.rms, t.line_rms);
}

// meta.setting_reason is read as stated and written back, and an empty one is refused at its
// pointer.
TEST(BenchCheapest, TheScenesReasonIsReadFromItsMeta) {
    const std::filesystem::path file =
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes" / "lambert-point.json";
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json j = nlohmann::json::parse(text.str());
    EXPECT_TRUE(parse_scene(text.str(), file).meta.setting_reason.empty());
    j["meta"]["setting_reason"] = "its reference's grid";
    const Scene with_reason = parse_scene(j.dump(), file);
    EXPECT_EQ(with_reason.meta.setting_reason, "its reference's grid");
    EXPECT_EQ(parse_scene(write_scene_text(with_reason), file).meta.setting_reason,
              "its reference's grid")
        << "the scene writer keeps it";
    j["meta"]["setting_reason"] = "";
    try {
        (void)parse_scene(j.dump(), file);
        ADD_FAILURE() << "an empty reason is accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.json_path(), "/meta/setting_reason") << e.what();
    }
}

}  // namespace
}  // namespace cc
