// Isolated outlier pixels apart from systematic differences (harness/report/outliers.h): an over
// pixel is isolated when none of its 8 neighbours is over, pixels outside the image not over.
#include "harness/report/outliers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace cc {
namespace {

constexpr double kThreshold = 0.01;

Image flat(float v) {
    Image image(8, 6);
    for (float& p : image.pixels) p = v;
    return image;
}

// b with each listed pixel's green channel raised by `by`.
Image with_pixels(const std::vector<std::pair<int, int>>& at, float by) {
    Image image = flat(0.5f);
    for (const auto& [x, y] : at) {
        image.pixels[3 * (static_cast<std::size_t>(y) * 8 + static_cast<std::size_t>(x)) + 1] += by;
    }
    return image;
}

TEST(Outliers, OneOverPixelIsIsolatedAndTheRestIsMeasuredApart) {
    Image a = flat(0.5f);
    a.pixels[0] += 0.004f;  // (0, 0): under the threshold, the largest difference elsewhere
    const Outliers o = find_outliers(with_pixels({{3, 2}}, 0.5f), a, kThreshold);
    EXPECT_EQ(o.isolated, 1);
    ASSERT_EQ(o.at.size(), 1u);
    EXPECT_EQ(o.at[0], std::make_pair(3, 2));
    EXPECT_NEAR(o.isolated_max_error, 0.5, 1e-6);
    EXPECT_EQ(o.systematic, 0);
    EXPECT_NEAR(o.elsewhere_max_error, 0.004, 1e-6);
}

TEST(Outliers, ADiagonalNeighbourOverMakesBothSystematic) {
    const Outliers o = find_outliers(with_pixels({{3, 2}, {4, 3}}, 0.5f), flat(0.5f), kThreshold);
    EXPECT_EQ(o.isolated, 0);
    EXPECT_EQ(o.systematic, 2);
    EXPECT_NEAR(o.elsewhere_max_error, 0.5, 1e-6);
}

TEST(Outliers, CornersAreIsolatedAndAGapOfOnePixelSeparates) {
    // (0, 0) and (7, 5): the pixels outside the image are not over. (2, 2) and (4, 2): one
    // pixel apart, neither is the other's neighbour.
    const Outliers o =
        find_outliers(with_pixels({{0, 0}, {7, 5}, {2, 2}, {4, 2}}, 0.5f), flat(0.5f), kThreshold);
    EXPECT_EQ(o.isolated, 4);
    EXPECT_EQ(o.systematic, 0);
    // The first kOutliersListed, row by row.
    ASSERT_EQ(o.at.size(), kOutliersListed);
    EXPECT_EQ(o.at[0], std::make_pair(0, 0));
    EXPECT_EQ(o.at[1], std::make_pair(2, 2));
    EXPECT_EQ(o.at[2], std::make_pair(4, 2));
}

TEST(Outliers, TheThresholdItselfIsNotOverAndNaNIs) {
    const Outliers at_threshold = find_outliers(with_pixels({{3, 2}}, 0.25f), flat(0.5f), 0.25);
    EXPECT_EQ(at_threshold.isolated + at_threshold.systematic, 0);
    const Outliers nan = find_outliers(with_pixels({{3, 2}}, NAN), flat(0.5f), kThreshold);
    EXPECT_EQ(nan.isolated, 1);
    EXPECT_TRUE(std::isinf(nan.isolated_max_error));
}

}  // namespace
}  // namespace cc
