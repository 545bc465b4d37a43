// compare_images against idiff's rules (OpenImageIO 2.4.7.1's idiff.cpp
// and imagebufalgo_compare.cpp) on small synthetic images, and write_difference_map.
#include "harness/compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "temp_dir.h"

namespace cc {
namespace {

Image filled(int w, int h, float v) {
    Image image(w, h);
    for (float& p : image.pixels) p = v;
    return image;
}

float& value(Image& image, int x, int y, int c) {
    return image.pixels[image.index(x, y) + static_cast<std::size_t>(c)];
}

CompareThresholds thresholds(double fail, double warn) {
    CompareThresholds t;
    t.fail = fail;
    t.warn = warn;
    return t;
}

// 4×4 = 16 pixels: one pixel is 6.25 % of the image.
constexpr int kW = 4, kH = 4;

TEST(CompareTest, IdenticalImagesPassWithZeroError) {
    const Image a = filled(kW, kH, 0.25f);
    const CompareResult r = compare_images(a, a, CompareThresholds{});
    EXPECT_EQ(r.verdict, Verdict::kPass);
    EXPECT_EQ(r.n_fail, 0);
    EXPECT_EQ(r.n_warn, 0);
    EXPECT_EQ(r.n_pixels, kW * kH);
    EXPECT_EQ(r.max_error, 0);
    EXPECT_EQ(r.mean_error, 0);
    EXPECT_EQ(r.rms_error, 0);
    // OIIO: PSNR = 20·log10(maxval / 0) = +inf.
    EXPECT_TRUE(std::isinf(r.psnr) && r.psnr > 0) << r.psnr;
    EXPECT_STREQ(verdict_name(r.verdict), "pass");
}

TEST(CompareTest, OnePixelOverFailWithZeroPercentFailsAndReportsWhere) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 3, 2, 1) = 0.51f;
    const CompareResult r = compare_images(a, b, thresholds(1e-3, 1e-3));
    EXPECT_EQ(r.verdict, Verdict::kFail);
    EXPECT_STREQ(verdict_name(r.verdict), "fail");
    EXPECT_EQ(r.n_fail, 1);
    EXPECT_EQ(r.n_warn, 1);
    EXPECT_DOUBLE_EQ(r.max_error, static_cast<double>(0.51f) - static_cast<double>(0.5f));
    EXPECT_EQ(r.max_x, 3);
    EXPECT_EQ(r.max_y, 2);
    EXPECT_EQ(r.max_channel, 1);
    EXPECT_DOUBLE_EQ(r.fail_fraction(), 1.0 / 16);
}

TEST(CompareTest, DifferenceEqualToTheThresholdDoesNotFail) {
    // A value fails when |A − B| > fail, strictly.
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 0, 0, 0) = 0.75f;
    const CompareResult r = compare_images(a, b, thresholds(0.25, 0.25));
    EXPECT_EQ(r.n_fail, 0);
    EXPECT_EQ(r.n_warn, 0);
    EXPECT_EQ(r.verdict, Verdict::kPass);
}

TEST(CompareTest, FailPercentLetsAFewFailingPixelsPass) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 1, 1, 0) = 0.51f;
    CompareThresholds t = thresholds(1e-3, 1e-3);
    t.fail_percent = 10;  // 1.6 pixels
    t.warn_percent = 10;
    CompareResult r = compare_images(a, b, t);
    EXPECT_EQ(r.n_fail, 1);
    EXPECT_EQ(r.verdict, Verdict::kPass);

    t.fail_percent = 5;  // 0.8 pixels: one failing pixel is too many
    r = compare_images(a, b, t);
    EXPECT_EQ(r.verdict, Verdict::kFail);
}

TEST(CompareTest, HardFailFailsEvenWithinFailPercent) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 1, 1, 0) = 0.51f;
    CompareThresholds t = thresholds(1e-3, 1e-3);
    t.fail_percent = 10;
    t.warn_percent = 10;
    t.hard_fail = 0.005;
    const CompareResult r = compare_images(a, b, t);
    EXPECT_EQ(r.verdict, Verdict::kFail);

    t.hard_fail = 0.02;
    EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::kPass);
}

TEST(CompareTest, WarnWhenFailuresAreWithinPercentButWarningsAreNot) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 0, 0, 0) = 0.51f;   // over fail and warn
    value(b, 2, 3, 2) = 0.502f;  // over warn only
    CompareThresholds t = thresholds(0.005, 0.001);
    t.fail_percent = 10;  // 1.6 pixels: the one failure is allowed
    t.warn_percent = 10;  // 1.6 pixels: the two warnings are not
    const CompareResult r = compare_images(a, b, t);
    EXPECT_EQ(r.n_fail, 1);
    EXPECT_EQ(r.n_warn, 2);
    EXPECT_EQ(r.verdict, Verdict::kWarn);
    EXPECT_STREQ(verdict_name(r.verdict), "warn");
    EXPECT_DOUBLE_EQ(r.warn_fraction(), 2.0 / 16);

    t.warn_percent = 15;  // 2.4 pixels
    EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::kPass);
}

TEST(CompareTest, HardWarnWarnsWhenFailuresAreWithinPercent) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 0, 0, 0) = 0.51f;
    CompareThresholds t = thresholds(0.005, 0.005);
    t.fail_percent = 10;
    t.warn_percent = 10;
    t.hard_warn = 0.008;
    EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::kWarn);
}

TEST(CompareTest, NoFailuresMeansPassEvenWhenWarningsExceedTheirPercent) {
    // idiff 2.4 tests nfail <= allowfailures first: with no failure at all the verdict is pass,
    // whatever the warnings.
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    for (int x = 0; x < kW; ++x) value(b, x, 0, 0) = 0.502f;
    CompareThresholds t = thresholds(0.005, 0.001);
    t.hard_warn = 0.0001;
    const CompareResult r = compare_images(a, b, t);
    EXPECT_EQ(r.n_fail, 0);
    EXPECT_EQ(r.n_warn, kW);
    EXPECT_EQ(r.verdict, Verdict::kPass);
}

TEST(CompareTest, AllowFailuresIsCheckedBeforeFailPercentAndHardFail) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 0, 0, 0) = 0.9f;
    value(b, 1, 0, 0) = 0.9f;
    CompareThresholds t = thresholds(1e-3, 1e-3);
    t.hard_fail = 0.01;
    t.allow_failures = 2;
    EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::kPass);
    t.allow_failures = 1;
    EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::kFail);
}

TEST(CompareTest, APixelCountsOnceAcrossChannels) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    for (int c = 0; c < 3; ++c) value(b, 2, 1, c) = 0.6f;
    value(b, 3, 3, 1) = 0.4f;
    const CompareResult r = compare_images(a, b, thresholds(1e-3, 1e-3));
    EXPECT_EQ(r.n_fail, 2);
    EXPECT_EQ(r.n_warn, 2);
    EXPECT_EQ(r.n_pixels, 16);
}

TEST(CompareTest, NanInOneImageFails) {
    const Image a = filled(kW, kH, 0.5f);
    Image b = a;
    value(b, 1, 2, 0) = std::numeric_limits<float>::quiet_NaN();
    const CompareResult r = compare_images(a, b, CompareThresholds{});
    EXPECT_EQ(r.verdict, Verdict::kFail) << "n_fail " << r.n_fail << ", max_error " << r.max_error;
    EXPECT_GE(r.n_fail, 1);
    EXPECT_FALSE(r.max_error <= 1) << r.max_error;  // infinite or NaN, never a small number
    // Either image may hold the NaN.
    EXPECT_EQ(compare_images(b, a, CompareThresholds{}).verdict, Verdict::kFail);
}

TEST(CompareTest, AnAllNanImageFails) {
    const Image a = filled(kW, kH, 0.5f);
    const Image b = filled(kW, kH, std::numeric_limits<float>::quiet_NaN());
    CompareThresholds t;
    t.fail_percent = 50;
    const CompareResult r = compare_images(a, b, t);
    EXPECT_EQ(r.verdict, Verdict::kFail) << "n_fail " << r.n_fail;
    EXPECT_EQ(r.n_fail, kW * kH);
}

TEST(CompareTest, MeanRmsAndPsnrMatchHandComputedValues) {
    // 2×2 RGB = 12 values; differences 0.5 and 0.25 (exact in float), everything else equal.
    Image a = filled(2, 2, 0.25f);
    Image b = a;
    value(b, 0, 0, 0) = 0.75f;  // |d| = 0.5
    value(b, 1, 1, 2) = 0.0f;   // |d| = 0.25
    const CompareResult r = compare_images(a, b, thresholds(1e-6, 1e-6));
    const double mean = (0.5 + 0.25) / 12;
    const double rms = std::sqrt((0.25 + 0.0625) / 12);
    EXPECT_DOUBLE_EQ(r.mean_error, mean);
    EXPECT_DOUBLE_EQ(r.rms_error, rms);
    // All values ≤ 1: the peak is 1.
    EXPECT_NEAR(r.psnr, 20 * std::log10(1 / rms), 1e-9);
    EXPECT_DOUBLE_EQ(r.max_error, 0.5);
    EXPECT_EQ(r.max_x, 0);
    EXPECT_EQ(r.max_y, 0);
    EXPECT_EQ(r.max_channel, 0);
}

TEST(CompareTest, PsnrPeakIsTheLargestAbsoluteValueOfEitherImage) {
    // OpenImageIO 2.4.7.1 compare_value(): maxval = max(1, max(|a|, |b|)) over every value,
    // PSNR = 20·log10(maxval / rms).
    Image a = filled(2, 2, 0.25f);
    Image b = a;
    value(b, 0, 0, 0) = 0.75f;  // |d| = 0.5
    value(a, 1, 0, 1) = 4.0f;   // equal in both images: no error, but it is the peak
    value(b, 1, 0, 1) = 4.0f;
    const double rms = std::sqrt(0.25 / 12);
    CompareResult r = compare_images(a, b, thresholds(1e-6, 1e-6));
    EXPECT_DOUBLE_EQ(r.rms_error, rms);
    EXPECT_NEAR(r.psnr, 20 * std::log10(4 / rms), 1e-9);

    // A negative value counts by its magnitude, and B's values count as well as A's.
    value(a, 1, 0, 1) = 0.25f;
    value(b, 1, 0, 1) = 0.25f;
    value(a, 0, 1, 2) = -3.0f;
    value(b, 0, 1, 2) = -3.0f;
    r = compare_images(a, b, thresholds(1e-6, 1e-6));
    EXPECT_NEAR(r.psnr, 20 * std::log10(3 / rms), 1e-9);
    value(a, 0, 1, 2) = 0.25f;
    value(b, 0, 1, 2) = 0.25f;
    value(b, 0, 0, 0) = 2.25f;  // |d| = 2, peak 2.25 in B only
    const double rms2 = std::sqrt(4.0 / 12);
    r = compare_images(a, b, thresholds(1e-6, 1e-6));
    EXPECT_DOUBLE_EQ(r.rms_error, rms2);
    EXPECT_NEAR(r.psnr, 20 * std::log10(2.25 / rms2), 1e-9);
}

TEST(CompareTest, ImagesOfDifferentSizesAreRejected) {
    EXPECT_THROW(compare_images(filled(4, 4, 0), filled(4, 3, 0), {}), std::invalid_argument);
    EXPECT_THROW(compare_images(filled(3, 4, 0), filled(4, 4, 0), {}), std::invalid_argument);
}

TEST(CompareTest, MaxValueIsTheLargestChannelValue) {
    Image a = filled(3, 2, 0.25f);
    value(a, 2, 1, 1) = 2.5f;
    value(a, 0, 0, 0) = -7.0f;
    EXPECT_DOUBLE_EQ(max_value(a), 2.5);
}

TEST(CompareTest, DifferenceMapIsAReadablePngOfTheImageSizeAndLeavesNoTemporaryFile) {
    const test::TempDir dir;
    const int W = 7, H = 5;
    const Image a = filled(W, H, 0.5f);
    Image b = a;
    for (int c = 0; c < 3; ++c) value(b, 6, 4, c) = 0.6f;  // Σ|d| = 0.3 = 3 × full scale
    const auto file = dir.path() / "diff.png";
    write_difference_map(a, b, 0.1, file);
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_EQ(test::list_tree(dir.path()), std::vector<std::string>{"diff.png"});

    const Image map = read_image(file);
    EXPECT_EQ(map.width, W);
    EXPECT_EQ(map.height, H);
    // inferno: near black at 0, pale yellow (≈ 0.99, 1.0, 0.64) at the top.
    const Rgb zero = map.at(0, 0), top = map.at(6, 4);
    EXPECT_LT(zero.r + zero.g + zero.b, 0.1);
    EXPECT_GT(top.r, 0.9);
    EXPECT_GT(top.g, 0.9);

    // Overwriting an existing map also leaves only the map.
    write_difference_map(a, a, 0.1, file);
    EXPECT_EQ(test::list_tree(dir.path()), std::vector<std::string>{"diff.png"});
}

TEST(CompareTest, DifferenceMapWeighsEveryChannelEqually) {
    // The map shows Σ_channels |A − B|: the same difference in R, G or B, or spread over the
    // three, gives the same colour; half the sum gives a darker one.
    const test::TempDir dir;
    const Image a = filled(5, 1, 0.5f);
    Image b = a;
    value(b, 0, 0, 0) = 0.65f;                              // Σ = 0.15 in R
    value(b, 1, 0, 1) = 0.35f;                              // Σ = 0.15 in G
    value(b, 2, 0, 2) = 0.65f;                              // Σ = 0.15 in B
    for (int c = 0; c < 3; ++c) value(b, 3, 0, c) = 0.55f;  // Σ = 0.15 spread
    value(b, 4, 0, 2) = 0.8f;                               // Σ = 0.3, the full scale
    const auto file = dir.path() / "diff.exr";              // float: no 8-bit rounding
    write_difference_map(a, b, 0.1, file);
    const Image map = read_image(file);
    ASSERT_EQ(map.width, 5);
    const Rgb half = map.at(0, 0);
    for (int x = 1; x <= 3; ++x) {
        const Rgb p = map.at(x, 0);
        EXPECT_NEAR(p.r, half.r, 1e-3) << "pixel " << x;
        EXPECT_NEAR(p.g, half.g, 1e-3) << "pixel " << x;
        EXPECT_NEAR(p.b, half.b, 1e-3) << "pixel " << x;
    }
    const Rgb full = map.at(4, 0);
    EXPECT_GT(full.r + full.g + full.b, half.r + half.g + half.b + 0.3);
    EXPECT_GT(half.r + half.g + half.b, 0.3);  // inferno(0.5) is far from black
}

TEST(CompareTest, InMemoryDifferenceMapIsTheMeanOverChannels) {
    const Image a = filled(4, 2, 0.5f);
    Image b = a;
    value(b, 0, 0, 0) = 0.8f;                              // mean 0.1 from R alone
    value(b, 1, 0, 2) = 0.2f;                              // mean 0.1 from B alone
    for (int c = 0; c < 3; ++c) value(b, 2, 0, c) = 0.6f;  // mean 0.1 spread
    const Image map = difference_map(a, b, 0.1);
    ASSERT_EQ(map.width, 4);
    ASSERT_EQ(map.height, 2);
    const Rgb top = map.at(2, 0), zero = map.at(3, 1);
    for (int x = 0; x < 2; ++x) {
        const Rgb p = map.at(x, 0);
        EXPECT_NEAR(p.r, top.r, 1e-3) << "pixel " << x;
        EXPECT_NEAR(p.g, top.g, 1e-3) << "pixel " << x;
        EXPECT_NEAR(p.b, top.b, 1e-3) << "pixel " << x;
    }
    EXPECT_GT(top.r, 0.9);  // inferno's top: pale yellow
    EXPECT_GT(top.g, 0.9);
    EXPECT_LT(zero.r + zero.g + zero.b, 0.1);  // inferno's bottom: near black
    for (float v : map.pixels) {
        EXPECT_GE(v, 0);
        EXPECT_LE(v, 1);
    }
}

TEST(CompareTest, DifferenceMapCanBeWrittenAsExr) {
    const test::TempDir dir;
    const Image a = filled(3, 2, 0.5f);
    const auto file = dir.path() / "diff.exr";
    write_difference_map(a, a, 1.0, file);
    const Image map = read_image(file);
    EXPECT_EQ(map.width, 3);
    EXPECT_EQ(map.height, 2);
    EXPECT_EQ(test::list_tree(dir.path()), std::vector<std::string>{"diff.exr"});
}

}  // namespace
}  // namespace cc
