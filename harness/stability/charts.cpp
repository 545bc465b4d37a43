#include "harness/stability/charts.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <tbb/parallel_for.h>

#include "harness/common/gnuplot.h"
#include "harness/process/work_dir.h"
#include "harness/stability/series.h"

namespace cc {

std::vector<StabilitySeries> run_stability_series() {
    using namespace stability;
    return {grazing(),      exponent(),  blinn_opposite(),       light_distance(),
            spot_edge(),    area_size(), degenerate_triangles(), coincident_surfaces(),
            shared_edges(), scale(),     terminator(),           facing_mirrors()};
}

std::vector<StabilityChart> chart_stability_series(std::vector<StabilitySeries> series) {
    std::vector<StabilityChart> charts(series.size());
    tbb::parallel_for(std::size_t{0}, series.size(), [&](std::size_t i) {
        charts[i].svg = stability_chart_svg(series[i]);
        charts[i].series = std::move(series[i]);
    });
    return charts;
}

std::string stability_chart_svg(const StabilitySeries& s) {
    if (!gnuplot_available()) return "<p>gnuplot not found: no chart</p>";
    const WorkDir dir("stability");
    const bool two = !s.y2.empty();
    {
        auto y = [&](double v) { return s.log_y ? std::max(v, 1e-12) : v; };
        std::ofstream data(dir.path() / "data.dat");
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            data << s.x[i] << " " << y(s.y[i]);
            if (two) data << " " << y(s.y2[i]);
            data << "\n";
        }
        std::ofstream plot(dir.path() / "plot.gp");
        // Margins inside the axes: curves at the extremes and breaks at the ends stay visible.
        plot << "set terminal svg size 460," << (two ? 340 : 300)
             << " font 'sans,10'\nset output 'chart.svg'\n"
             << "set offsets graph 0.03, graph 0.03, graph 0.08, graph 0.02\n"
             // gnuplot's default log tics can print 0.00000001: %g prints 1e-08.
             << (s.log_x ? "set logscale x\nset format x '%g'\n" : "")
             << (s.log_y ? "set logscale y\nset format y '%g'\n" : "") << "set xlabel "
             << gnuplot_quoted(s.x_label) << " noenhanced\nset ylabel " << gnuplot_quoted(s.y_label)
             << " noenhanced\nset title " << gnuplot_quoted(s.regime) << " noenhanced\nset grid\n"
             << (two ? "set key below noenhanced\n" : "unset key\n");
        if (s.break_x) {
            // A break in the right half of the x range gets its label on its left.
            const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
            auto at = [&](double v) { return s.log_x ? std::log(v) : v; };
            const bool right = at(*s.break_x) > (at(*lo) + at(*hi)) / 2;
            plot << "set arrow from " << *s.break_x << ", graph 0 to " << *s.break_x
                 << ", graph 1 nohead lc rgb '#d62728' dt 2\nset label "
                 << gnuplot_quoted(s.break_label) << " at " << *s.break_x << ", graph 0.92 "
                 << (right ? "right offset -0.5,0 " : "offset 0.5,0 ")
                 << "tc rgb '#d62728' noenhanced\n";
        }
        plot << "plot 'data.dat' using 1:2 with linespoints pt 7 ps 0.6 lc rgb '#1f77b4'"
             << (two ? " title " + gnuplot_quoted(s.key) : "");
        if (two) {
            plot << ", '' using 1:3 with linespoints pt 5 ps 0.5 dt 2 lc rgb '#ff7f0e' title "
                 << gnuplot_quoted(s.key2);
        }
        plot << "\n";
    }
    return run_gnuplot_svg(dir.path());
}

}  // namespace cc
