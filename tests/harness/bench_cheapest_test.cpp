// The bench's choice of the cheapest setting within a scene's tolerance (harness/bench/cheapest.h),
// on small synthetic sweeps, and the tolerance it applies (harness/bench/tolerance.h) on small
// images. No bench is run, no time is measured.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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
    return choose_cheapest("s", points, "noise", "noise: RMS at most 0.01", 0.01, reason);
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
    BenchPoint fastest = point("spp 2x2, robust off", 0.030, 0.005, true);
    fastest.min_seconds = 0.028;
    fastest.max_seconds = 0.034;
    BenchPoint stated = point("spp 2x2, robust on", 0.031, 0.005, true, true);
    stated.min_seconds = 0.029;
    stated.max_seconds = 0.036;
    const BenchChoice c = choose({fastest, stated});
    EXPECT_EQ(c.cheapest, "spp 2x2, robust off");
    EXPECT_EQ(c.verdict, StatedVerdict::kCheapest) << "not measurably slower";
    stated.min_seconds = 0.035;
    EXPECT_EQ(choose({fastest, stated}).verdict, StatedVerdict::kCostlier);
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

Image flat(float v) {
    Image im;
    im.width = 10;
    im.height = 10;
    im.pixels.assign(300, v);
    return im;
}

TEST(BenchTolerance, PerPixelIsTheScenesIdiffVerdictAndNoiseIsTheRms) {
    BenchTolerance t;
    t.criterion = BenchCriterion::kPerPixel;
    t.thresholds.fail = 1e-3;
    t.thresholds.warn = 5e-4;
    t.thresholds.fail_percent = 1;  // one pixel of 100
    t.thresholds.warn_percent = 1;
    t.thresholds.hard_fail = 0.1;
    const Image ref = flat(0.5f);
    Image one = ref;
    one.pixels[0] += 0.05f;  // one pixel over fail, under hard_fail
    EXPECT_TRUE(meets_tolerance(t, one, ref, 0));
    Image two = one;
    two.pixels[3] += 0.05f;  // a second pixel: 2 % > 1 %
    EXPECT_FALSE(meets_tolerance(t, two, ref, 0));
    Image hard = ref;
    hard.pixels[0] += 0.2f;  // over hard_fail
    EXPECT_FALSE(meets_tolerance(t, hard, ref, 0));
    t.criterion = BenchCriterion::kNoise;
    t.line_rms = 0.01;
    EXPECT_TRUE(meets_tolerance(t, two, ref, 0.01));
    EXPECT_FALSE(meets_tolerance(t, ref, ref, 0.0101));
    t.criterion = BenchCriterion::kNone;
    EXPECT_FALSE(meets_tolerance(t, ref, ref, 0));
}

// The criterion the scene's comparison uses: a POV-Ray reference is per pixel with the scene's
// meta.tolerance at its encoding step; a statistical Cycles reference is its own noise.
TEST(BenchTolerance, TheCriterionFollowsTheScenesCommittedReference) {
    const std::filesystem::path root(CROSSCHECK_SOURCE_DIR);
    const Scene delta = load_scene(root / "scenes" / "area-light-soft-shadows.json");
    const Image image = flat(1.0f);
    const BenchTolerance d = bench_tolerance(delta, image, root / "references", "povray");
    ASSERT_EQ(d.criterion, BenchCriterion::kPerPixel) << d.description;
    EXPECT_GT(d.thresholds.fail, 0);
    EXPECT_DOUBLE_EQ(d.thresholds.hard_fail, delta.meta.tolerance->hard_fail * 1.0);
    EXPECT_GT(d.line_rms, d.thresholds.fail * 0.99);
    const Scene sampled = load_scene(root / "scenes" / "cornell-box-1.json");
    const BenchTolerance n = bench_tolerance(sampled, image, root / "references", "blender");
    ASSERT_EQ(n.criterion, BenchCriterion::kNoise) << n.description;
    EXPECT_GT(n.line_rms, 0);
    EXPECT_LT(n.line_rms, 0.01);
    const BenchTolerance none = bench_tolerance(delta, image, root / "no-references", "povray");
    EXPECT_EQ(none.criterion, BenchCriterion::kNone);
    EXPECT_NE(none.description.find("no committed reference"), std::string::npos);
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
