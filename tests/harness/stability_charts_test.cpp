// The report's stability section: one charted series per regime of the stability tests
// (issue 7 item 1), each with finite values, a verdict naming its assertion, and a chart.
#include "harness/stability/charts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "harness/common/gnuplot.h"

namespace cc {
namespace {

bool all_finite(const std::vector<double>& v) {
    for (double d : v) {
        if (!std::isfinite(d)) return false;
    }
    return true;
}

TEST(StabilityCharts, OneFiniteSeriesPerRegime) {
    const std::vector<StabilitySeries> all = run_stability_series();
    // A word of each regime's title, in the order of issue 7's list of failure regimes.
    const std::vector<std::string> regimes = {
        "Grazing",     "exponent",   "Blinn-Phong", "Light approaching",
        "Spot",        "Area light", "Degenerate",  "Coincident",
        "shared mesh", "scale",      "terminator",  "Mirror facing"};
    ASSERT_EQ(all.size(), regimes.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        const StabilitySeries& s = all[i];
        SCOPED_TRACE(s.regime);
        EXPECT_NE(s.regime.find(regimes[i]), std::string::npos) << regimes[i];
        EXPECT_GE(s.x.size(), 5u);
        EXPECT_EQ(s.y.size(), s.x.size());
        EXPECT_TRUE(s.y2.empty() || s.y2.size() == s.x.size());
        EXPECT_TRUE(all_finite(s.x) && all_finite(s.y) && all_finite(s.y2));
        EXPECT_TRUE(s.y2.empty() || !s.key2.empty());
        EXPECT_FALSE(s.verdict.empty());
        EXPECT_TRUE(!s.break_x || !s.break_label.empty());
    }
}

TEST(StabilityCharts, ChartIsAnSvgWithTheBreakAndBothCurvesEvenWithQuotes) {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH";
    StabilitySeries s;
    s.regime = "test";
    s.x_label = "x";
    s.y_label = "y";
    s.x = {1, 2, 3};
    s.y = {1, 4, 9};
    s.key = "first curve";
    s.y2 = {2, 3, 4};
    s.key2 = "second curve";
    s.break_x = 2.5;
    s.break_label = "the method's break";  // a quote in a gnuplot string
    const std::string svg = stability_chart_svg(s);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 200);
    EXPECT_NE(svg.find("break"), std::string::npos);
    EXPECT_NE(svg.find("first curve"), std::string::npos);
    EXPECT_NE(svg.find("second curve"), std::string::npos);
}

}  // namespace
}  // namespace cc
