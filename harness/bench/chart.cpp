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
    const char* series;  // data file's name
    const char* title;
    const char* style;
};

// Engine points within the tolerance are filled (pt 7), the others open (pt 6).
constexpr MethodStyle kMethodStyles[] = {
    {"engine-within", "engine, within tolerance", "pt 7 ps 0.8 lc rgb '#1f77b4'"},
    {"engine", "engine", "pt 6 ps 0.8 lc rgb '#1f77b4'"},
    {"engine-tessellation-within", "engine, meshed sphere, within", "pt 9 ps 0.9 lc rgb '#2ca02c'"},
    {"engine-tessellation", "engine, meshed sphere", "pt 8 ps 0.9 lc rgb '#2ca02c'"},
    {"povray", "POV-Ray", "pt 5 ps 0.9 lc rgb '#d62728'"},
    {"cycles-frame", "Cycles, its frame time", "pt 12 ps 1.1 lc rgb '#ff7f0e'"},
    {"cycles", "Cycles, its process", "pt 13 ps 1.1 lc rgb '#ff7f0e'"},
};

std::string xy(double seconds, double rms) {
    std::ostringstream s;
    s << seconds << " " << std::max(rms, 1e-9);
    return s.str();
}

}  // namespace

std::vector<std::string> bench_chart_scenes(const std::vector<BenchPoint>& points) {
    std::vector<std::string> scenes;
    for (const auto& b : points) {
        if (std::find(scenes.begin(), scenes.end(), b.scene) == scenes.end())
            scenes.push_back(b.scene);
    }
    return scenes;
}

std::vector<BenchPoint> bench_chart_points(const std::string& scene,
                                           const std::vector<BenchPoint>& points) {
    std::vector<BenchPoint> out;
    for (const auto& b : points) {
        if (b.scene == scene) out.push_back(b);
    }
    return out;
}

std::string bench_chart_svg(const std::string& scene, const std::vector<BenchPoint>& points,
                            const BenchChoice* choice) {
    if (!gnuplot_available()) return "<p>gnuplot not found: no chart</p>";
    const WorkDir dir("chart");
    const std::vector<BenchPoint> mine = bench_chart_points(scene, points);
    std::vector<BenchPoint> f;
    std::map<std::string, std::ostringstream> data;
    std::ostringstream labels, stated, cheapest, span;
    std::string reference;
    for (std::size_t i = 0; i < mine.size(); ++i) {
        const BenchPoint& b = mine[i];
        const bool engine = b.method.rfind("engine", 0) == 0;
        const std::string series = engine && b.within_tolerance ? b.method + "-within" : b.method;
        data[series] << xy(b.median_seconds, b.chart_error()) << "\n";
        labels << xy(b.median_seconds, b.chart_error()) << " " << i + 1 << "\n";
        if (b.frame_seconds > 0) {
            data["cycles-frame"] << xy(b.frame_seconds, b.chart_error()) << "\n";
            span << xy(b.frame_seconds, b.chart_error()) << "\n"
                 << xy(b.median_seconds, b.chart_error()) << "\n\n";
        }
        if (b.stated) stated << xy(b.median_seconds, b.chart_error()) << "\n";
        if (choice && choice->found && engine && b.config == choice->cheapest) {
            cheapest << xy(b.median_seconds, b.chart_error()) << "\n";
        }
        reference =
            b.scene_rms >= 0 && choice && !choice->against.empty() ? choice->against : b.reference;
        if (b.pareto) f.push_back(b);
    }
    std::sort(f.begin(), f.end(), [](const BenchPoint& a, const BenchPoint& b) {
        return a.median_seconds < b.median_seconds;
    });
    std::ostringstream front;
    for (const auto& b : f) front << xy(b.median_seconds, b.chart_error()) << "\n";
    write_text_file(dir.path() / "front.dat", front.str());
    write_text_file(dir.path() / "labels.dat", labels.str());
    std::ostringstream plot;
    plot << "set terminal svg size 640,440 font 'sans,10'\nset output 'chart.svg'\n"
         << "set logscale xy\nset format xy '%g'\nset xlabel 'time (s, median)'\nset ylabel "
         << gnuplot_quoted("RMS error vs " + reference) << " noenhanced\nset title "
         << gnuplot_quoted(scene) << " noenhanced\nset key outside right top font ',8'\n"
         << "set grid\nset offsets graph 0.02, graph 0.08, graph 0.08, graph 0.08\n"
         << "plot 'front.dat' with lines lw 2 lc rgb '#bbbbbb' title 'Pareto front'";
    if (choice && choice->tolerance_rms > 0) {
        plot << ", " << choice->tolerance_rms << " with lines dt 2 lw 2 lc rgb '#2ca02c' title "
             << gnuplot_quoted("tolerance (" + choice->criterion + ")") << " noenhanced";
    }
    if (!span.str().empty()) {
        write_text_file(dir.path() / "cycles-span.dat", span.str());
        plot << ", 'cycles-span.dat' with lines lw 1 lc rgb '#ff7f0e' notitle";
    }
    for (const MethodStyle& m : kMethodStyles) {
        const auto it = data.find(m.series);
        if (it == data.end()) continue;
        const std::string file = std::string(m.series) + ".dat";
        write_text_file(dir.path() / file, it->second.str());
        plot << ", '" << file << "' with points " << m.style << " title '" << m.title << "'";
    }
    if (!stated.str().empty()) {
        write_text_file(dir.path() / "stated.dat", stated.str());
        plot << ", 'stated.dat' with points pt 4 ps 2.2 lw 1.5 lc rgb '#9467bd' title 'stated'";
    }
    if (!cheapest.str().empty()) {
        write_text_file(dir.path() / "cheapest.dat", cheapest.str());
        plot << ", 'cheapest.dat' with points pt 6 ps 2.8 lw 2.5 lc rgb '#000000' title "
                "'cheapest within'";
    }
    plot << ", 'labels.dat' using 1:2:3 with labels offset char 0.7,0.5 font ',7' tc rgb "
            "'#444444' notitle\n";
    write_text_file(dir.path() / "plot.gp", plot.str());
    return run_gnuplot_svg(dir.path());
}

}  // namespace cc
