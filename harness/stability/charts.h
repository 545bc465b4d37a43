// The report's stability section: for each regime where a lighting model or a ray-casting
// method is known to fail, a measurement of the engine against a parameter, charted, with the
// point where the method breaks marked. Engine-only, small images: a few seconds in all.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cc {

struct StabilitySeries {
    std::string regime;  // e.g. "Phong exponent"
    std::string x_label, y_label;
    bool log_x = false, log_y = false;
    std::vector<double> x, y;
    std::string key;                // legend of y, shown when there is a y2
    std::vector<double> y2;         // optional second curve on the same axes (empty: none)
    std::string key2;               // legend of y2
    std::optional<double> break_x;  // where the method breaks (none in this range: nullopt)
    std::string break_label;        // what happens there
    std::string verdict;            // one line: what the test suite asserts there
};

// One series per regime of the stability tests (tests/stability/stability_test.cpp).
std::vector<StabilitySeries> run_stability_series();

// One SVG (gnuplot) per series, with the break marked; a note if gnuplot is missing.
std::string stability_chart_svg(const StabilitySeries& s);

// A series and its chart, as the report's stability section shows them.
struct StabilityChart {
    StabilitySeries series;
    std::string svg;
};

// Each series' chart, one gnuplot process a chart, as many at once as the cores.
std::vector<StabilityChart> chart_stability_series(std::vector<StabilitySeries> series);

}  // namespace cc
