#include "harness/bench/chart.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "harness/common/gnuplot.h"
#include "harness/process/work_dir.h"

namespace cc {
namespace {

struct MethodStyle {
    const char* method;
    const char* title;
    const char* style;
};

constexpr MethodStyle kMethodStyles[] = {
    {"engine", "engine", "pt 7 ps 0.8 lc rgb '#1f77b4'"},
    {"engine-tessellation", "engine, meshed sphere", "pt 9 ps 0.9 lc rgb '#2ca02c'"},
    {"povray", "POV-Ray", "pt 5 ps 0.9 lc rgb '#d62728'"},
    {"cycles", "Cycles", "pt 13 ps 1.0 lc rgb '#ff7f0e'"},
};

}  // namespace

std::vector<std::string> bench_chart_scenes(const std::vector<BenchPoint>& points) {
    std::vector<std::string> scenes;
    for (const auto& b : points) {
        if (std::find(scenes.begin(), scenes.end(), b.scene) == scenes.end())
            scenes.push_back(b.scene);
    }
    return scenes;
}

std::string bench_chart_svg(const std::string& scene, const std::vector<BenchPoint>& points) {
    if (!gnuplot_available()) return "<p>gnuplot not found: no chart</p>";
    const WorkDir dir("chart");
    std::vector<BenchPoint> f;
    std::map<std::string, std::ostringstream> data;
    std::string reference;
    for (const auto& b : points) {
        if (b.scene != scene) continue;
        data[b.method] << b.median_seconds << " " << std::max(b.rms_error, 1e-9) << "\n";
        reference = b.reference;
        if (b.pareto) f.push_back(b);
    }
    std::sort(f.begin(), f.end(), [](const BenchPoint& a, const BenchPoint& b) {
        return a.median_seconds < b.median_seconds;
    });
    std::ostringstream front;
    for (const auto& b : f) front << b.median_seconds << " " << std::max(b.rms_error, 1e-9) << "\n";
    write_text_file(dir.path() / "front.dat", front.str());
    std::ostringstream plot;
    plot << "set terminal svg size 520,360 font 'sans,10'\nset output 'chart.svg'\n"
         << "set logscale xy\nset format xy '%g'\nset xlabel 'time (s, median)'\nset ylabel "
         << gnuplot_quoted("RMS error vs " + reference) << " noenhanced\nset title "
         << gnuplot_quoted(scene) << " noenhanced\nset key bottom left\nset grid\n"
         << "plot 'front.dat' with lines lw 2 lc rgb '#999999' title 'Pareto front'";
    for (const MethodStyle& m : kMethodStyles) {
        const auto it = data.find(m.method);
        if (it == data.end()) continue;
        const std::string file = std::string(m.method) + ".dat";
        write_text_file(dir.path() / file, it->second.str());
        plot << ", '" << file << "' with points " << m.style << " title '" << m.title << "'";
    }
    plot << "\n";
    write_text_file(dir.path() / "plot.gp", plot.str());
    return run_gnuplot_svg(dir.path());
}

}  // namespace cc
