// The numbers of the Monte Carlo estimates (engine/sampling.h): the rotated Hammersley set
// stratifies the unit square for any shift, and is uniform over shifts.
#include "engine/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "engine/lights/light.h"

namespace cc {
namespace {

TEST(RadicalInverse, MirrorsTheBits) {
    EXPECT_EQ(radical_inverse_2(0), 0.0);
    EXPECT_EQ(radical_inverse_2(1), 0.5);
    EXPECT_EQ(radical_inverse_2(2), 0.25);
    EXPECT_EQ(radical_inverse_2(3), 0.75);
    EXPECT_EQ(radical_inverse_2(6), 0.375);
    EXPECT_EQ(radical_inverse_2(0x80000000U), 0x1.0p-32);
}

// For n = 2^m the unshifted set is a (0, m, 2)-net in base 2: every dyadic box of area 1/n
// (2^a columns by 2^(m−a) rows, a = 0…m) holds exactly one point.
TEST(RotatedHammersley, EveryDyadicBoxHoldsOnePointUnshifted) {
    constexpr int m = 6, n = 1 << m;
    for (int a = 0; a <= m; ++a) {
        std::set<std::pair<int, int>> boxes;
        for (std::uint32_t i = 0; i < n; ++i) {
            const Uniform2 x = rotated_hammersley(i, n, {0, 0});
            boxes.insert({static_cast<int>(x.x1 * (1 << a)), static_cast<int>(x.x2 * (n >> a))});
        }
        EXPECT_EQ(boxes.size(), static_cast<std::size_t>(n)) << "a = " << a;
    }
}

TEST(RotatedHammersley, ShiftedPointsStayInTheSquareAndOnePerColumn) {
    for (const std::uint32_t n : {1U, 7U, 25U, 64U}) {
        for (int s = 0; s < 50; ++s) {
            const Uniform2 shift{hash_uniform(2 * s), hash_uniform(2 * s + 1)};
            std::set<int> columns, rows;
            for (std::uint32_t i = 0; i < n; ++i) {
                const Uniform2 x = rotated_hammersley(i, n, shift);
                ASSERT_GE(x.x1, 0.0);
                ASSERT_LT(x.x1, 1.0);
                ASSERT_GE(x.x2, 0.0);
                ASSERT_LT(x.x2, 1.0);
                columns.insert(static_cast<int>(x.x1 * n));
                if ((n & (n - 1)) == 0) rows.insert(static_cast<int>(x.x2 * n));
            }
            EXPECT_EQ(columns.size(), n);
            if ((n & (n - 1)) == 0) {
                EXPECT_EQ(rows.size(), n);
            }
        }
    }
}

// Over uniform shifts, point i is uniform: the mean of x1·x2 (1/4 for a uniform point) over many
// shifts, within 5 standard errors (the product's standard deviation is √(1/9 − 1/16) = 0.22).
TEST(RotatedHammersley, IsUniformOverShifts) {
    constexpr int kShifts = 40000;
    for (const std::uint32_t i : {0U, 3U, 17U}) {
        double sum = 0;
        for (int s = 0; s < kShifts; ++s) {
            const Uniform2 x =
                rotated_hammersley(i, 25, {hash_uniform(2 * s + 7), hash_uniform(2 * s + 8)});
            sum += x.x1 * x.x2;
        }
        EXPECT_NEAR(sum / kShifts, 0.25, 5 * 0.2205 / std::sqrt(kShifts)) << "i = " << i;
    }
}

}  // namespace
}  // namespace cc
