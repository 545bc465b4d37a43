// The pixels' Owen-scrambled Sobol sequence (engine/sobol.h): Sobol's first two dimensions with
// their published direction numbers, the (0, m, 2)-net property kept by every scramble and
// shuffle, and points uniform over the seeds (so estimates over them are unbiased).
#include "engine/sobol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

namespace cc {
namespace {

// Index 2^k is the k-th direction number v_k. For the second dimension (primitive polynomial
// x + 1, m_1 = 1) Joe and Kuo's recurrence m_k = 2·m_{k−1} ⊕ m_{k−1} gives m = 1, 3, 5, 15,
// 17, 51, and v_k = m_k / 2^(k+1) (Joe and Kuo 2008, "Constructing Sobol sequences with better
// two-dimensional projections", new-joe-kuo-6.21201, dimension 2).
TEST(Sobol, TheFirstDimensionMirrorsTheBits) {
    EXPECT_EQ(sobol_dimension_0(0), 0U);
    EXPECT_EQ(sobol_dimension_0(1), 0x80000000U);
    EXPECT_EQ(sobol_dimension_0(2), 0x40000000U);
    EXPECT_EQ(sobol_dimension_0(3), 0xc0000000U);
    EXPECT_EQ(sobol_dimension_0(6), 0x60000000U);
    EXPECT_EQ(sobol_dimension_0(0x80000000U), 1U);
}

TEST(Sobol, DirectionNumbersOfTheFirstTwoDimensions) {
    const std::uint32_t m[] = {1, 3, 5, 15, 17, 51};
    for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(sobol_dimension_0(1U << k), 1U << (31 - k)) << k;
        EXPECT_EQ(sobol_dimension_1(1U << k), m[k] << (31 - k)) << k;
    }
    // The byte tables give the bit-by-bit sum.
    for (std::uint32_t k = 0; k < 4096; ++k) {
        const std::uint32_t i = static_cast<std::uint32_t>(splitmix64(k));
        EXPECT_EQ(sobol_dimension_1(i), sobol_dimension_1_by_bits(i)) << i;
    }
    // Linear over GF(2): index a ⊕ b gives the xor of the points.
    for (std::uint32_t a = 0; a < 64; ++a) {
        for (std::uint32_t b = 0; b < 64; ++b) {
            EXPECT_EQ(sobol_dimension_1(a ^ b), sobol_dimension_1(a) ^ sobol_dimension_1(b));
        }
    }
}

// The scrambled point without the reversals that cancel is the header's definition, bit for bit.
TEST(Sobol, TheScrambledPointIsItsDefinition) {
    std::uint64_t state = 99;
    for (int n = 0; n < 200000; ++n) {
        const auto next = [&] {
            return static_cast<std::uint32_t>((state = splitmix64(state)) >> 32);
        };
        const std::uint32_t i = n < 1000 ? static_cast<std::uint32_t>(n) : next();
        const std::uint32_t a = next(), b = next(), c = next();
        const std::uint32_t index = owen_scramble(i, a);
        const SobolPoint p = scrambled_sobol_point(i, a, b, c);
        ASSERT_EQ(p.x, owen_scramble(sobol_dimension_0(index), b)) << i;
        ASSERT_EQ(p.y, owen_scramble(sobol_dimension_1(index), c)) << i;
    }
}

// Every dyadic box of area 2^−m (2^a columns by 2^(m−a) rows) holds one of the points.
bool is_net(const std::vector<Uniform2>& points, int m) {
    for (int a = 0; a <= m; ++a) {
        std::set<std::pair<int, int>> boxes;
        for (const Uniform2& x : points) {
            boxes.insert(
                {static_cast<int>(x.x1 * (1 << a)), static_cast<int>(x.x2 * (1 << (m - a)))});
        }
        if (boxes.size() != points.size()) return false;
    }
    return true;
}

// The second dimension without tables (the superset sums of sobol_dimension_1_reversed) is the
// reversed bit-by-bit sum, and the lanes give each lane's pair, bit for bit.
TEST(Sobol, TheReversedSecondDimensionAndTheLanesAreThePointsOneAtATime) {
    for (std::uint32_t k = 0; k < 65536; ++k) {
        const std::uint32_t i = k < 4096 ? k : static_cast<std::uint32_t>(splitmix64(k));
        ASSERT_EQ(sobol_dimension_1_reversed(i), reverse_bits_32(sobol_dimension_1_by_bits(i)))
            << i;
    }
    // Both forms: the one the processor runs and the loop.
    for (const auto lanes_of : {&scrambled_sobol_lanes, &scrambled_sobol_lanes_by_loop}) {
        const PixelSequence sequence(12345);
        SobolLanes lanes{};
        for (std::uint32_t round = 0; round < 512; ++round) {
            for (int k = 0; k < kLanes; ++k) {
                const auto i = static_cast<std::uint32_t>(splitmix64(round * kLanes + k));
                sequence.set_lane(lanes, k, i, (round + static_cast<std::uint32_t>(k)) % 40);
            }
            lanes_of(lanes);
            for (int k = 0; k < kLanes; ++k) {
                const auto i = static_cast<std::uint32_t>(splitmix64(round * kLanes + k));
                const Uniform2 p = sequence.pair(i, (round + static_cast<std::uint32_t>(k)) % 40);
                ASSERT_EQ(lanes.x[k], p.x1) << round << " " << k;
                ASSERT_EQ(lanes.y[k], p.x2) << round << " " << k;
            }
        }
    }
}

TEST(PixelSequence, EveryAlignedBlockOfEveryPairIsANet) {
    constexpr int m = 6, n = 1 << m;
    for (std::uint64_t seed : {1ULL, 2ULL, 12345ULL}) {
        const PixelSequence sequence(seed);
        for (std::uint32_t d : {0U, 1U, 5U, 17U}) {
            for (std::uint32_t block : {0U, 1U, 7U}) {
                std::vector<Uniform2> points;
                for (std::uint32_t i = 0; i < n; ++i) {
                    const Uniform2 x = sequence.pair(block * n + i, d);
                    ASSERT_GE(x.x1, 0.0);
                    ASSERT_LT(x.x1, 1.0);
                    ASSERT_GE(x.x2, 0.0);
                    ASSERT_LT(x.x2, 1.0);
                    points.push_back(x);
                }
                EXPECT_TRUE(is_net(points, m)) << seed << " " << d << " " << block;
            }
            // The first 2^(m+2) together, as a pixel's 2×2 sub-pixels of n samples each.
            std::vector<Uniform2> all;
            for (std::uint32_t i = 0; i < 4 * n; ++i) all.push_back(sequence.pair(i, d));
            EXPECT_TRUE(is_net(all, m + 2));
        }
    }
}

// Over many pixels (seeds), a fixed sample's pair is uniform on the square: its mean is ½ and
// its 8×8 histogram flat, for a first and a later sample and a first and a later pair; the two
// pairs of one sample are uncorrelated.
TEST(PixelSequence, IsUniformOverSeedsAndPairsAreIndependent) {
    constexpr int kSeeds = 64000;
    for (std::uint32_t i : {0U, 37U}) {
        for (std::uint32_t d : {0U, 3U}) {
            std::vector<int> histogram(64, 0);
            double mean1 = 0, mean2 = 0, cross = 0;
            for (int s = 0; s < kSeeds; ++s) {
                const PixelSequence sequence =
                    pixel_sequence(7, {static_cast<std::uint32_t>(s), 0});
                const Uniform2 x = sequence.pair(i, d);
                const Uniform2 y = sequence.pair(i, d + 1);
                ++histogram[static_cast<int>(x.x1 * 8) * 8 + static_cast<int>(x.x2 * 8)];
                mean1 += x.x1;
                mean2 += x.x2;
                cross += (x.x1 - 0.5) * (y.x1 - 0.5);
            }
            // Standard errors: 1/√(12·S) for a mean, 1/(12·√S) for the covariance.
            EXPECT_NEAR(mean1 / kSeeds, 0.5, 4 / std::sqrt(12.0 * kSeeds));
            EXPECT_NEAR(mean2 / kSeeds, 0.5, 4 / std::sqrt(12.0 * kSeeds));
            EXPECT_NEAR(cross / kSeeds, 0, 4 / (12 * std::sqrt(1.0 * kSeeds)));
            double chi2 = 0;
            const double expected = kSeeds / 64.0;
            for (int c : histogram) chi2 += (c - expected) * (c - expected) / expected;
            // χ² with 63 degrees of freedom: mean 63, standard deviation √126 ≈ 11.2.
            EXPECT_LT(chi2, 63 + 5 * 11.3) << i << " " << d;
        }
    }
}

}  // namespace
}  // namespace cc
