// next_double_up/down agree with std::nextafter bit for bit, edges included.
#include "engine/next_double.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace cc {
namespace {

TEST(NextDouble, MatchesNextafterEverywhere) {
    using L = std::numeric_limits<double>;
    std::vector<double> values = {0.0,
                                  -0.0,
                                  L::denorm_min(),
                                  -L::denorm_min(),
                                  L::min(),
                                  -L::min(),
                                  L::max(),
                                  -L::max(),
                                  L::infinity(),
                                  -L::infinity(),
                                  1.0,
                                  -1.0,
                                  1e-3,
                                  1e-300,
                                  3.5e7,
                                  -2.75};
    for (int e = -40; e <= 40; ++e) values.push_back(std::ldexp(1.0, e) * 1.37);
    for (double x : values) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(next_double_up(x)),
                  std::bit_cast<std::uint64_t>(std::nextafter(x, L::infinity())))
            << x;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(next_double_down(x)),
                  std::bit_cast<std::uint64_t>(std::nextafter(x, -L::infinity())))
            << x;
    }
    EXPECT_TRUE(std::isnan(next_double_up(L::quiet_NaN())));
}

}  // namespace
}  // namespace cc
