#include "harness/report/bench_section.h"

#include <cstdio>
#include <sstream>

#include "harness/bench/chart.h"
#include "harness/bench/choice_html.h"
#include "harness/common/html.h"
#include "harness/report/data_uri.h"

namespace cc {
namespace {

bool starts_with(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

// The ratio column says what the ratio is in each group (harness/bench/bench.cpp, perf_figures).
std::string ratio_text(const PerfFigure& f) {
    if (starts_with(f.group, "engine vs POV-Ray")) {
        return f.ratio > 0 ? format_number("%.3g", f.ratio) + "&times; faster" : "-";
    }
    if (f.group == kChoiceGroup) {
        return f.ratio > 0 ? format_number("%.3g", f.ratio) + "&times; the cheapest's time" : "-";
    }
    if (starts_with(f.group, "engine vs bare Embree")) {
        return format_number("%.0f", 100 * f.ratio) + " % of bare Embree's rays/s";
    }
    return f.ratio != 0 ? format_number("%.3g", f.ratio) : "-";
}

void provenance(std::ostringstream& h, const BenchRecord& r, const std::filesystem::path& dir) {
    const BenchProvenance& p = r.result.provenance;
    h << "<p class=\"small\" id=\"bench-provenance\">From a separate run, read from <code>"
      << html_escape((dir / "bench.json").string()) << "</code>: ";
    if (r.has_provenance) {
        h << "<code>" << html_escape(p.command) << "</code>, finished " << html_escape(p.date)
          << ", " << p.threads << " threads, " << p.runs << " timed runs per point";
        if (!p.crosscheck_version.empty()) {
            h << ", crosscheck " << html_escape(p.crosscheck_version);
        }
    } else {
        h << "written " << html_escape(r.modified)
          << " by an older <code>crosscheck bench</code> that did not record its command line";
    }
    h << ". The report does not re-run the bench (about 15 minutes); <code>" << kBenchCommand
      << "</code> refreshes it.</p>\n";
}

void perf_table(std::ostringstream& h, const std::vector<PerfFigure>& perf) {
    if (perf.empty()) {
        h << "<p class=\"small\">No side-by-side figures in this run: <code>crosscheck bench "
             "--perf</code> adds them.</p>\n";
        return;
    }
    h << "<h3>Side by side (<code>crosscheck bench --perf</code>)</h3>\n<table id=\"bench-perf\">"
         "<thead><tr><th>figure</th><th>what</th><th>engine s</th><th>other s</th><th>ratio</th>"
         "<th>note</th></tr></thead>\n<tbody>\n";
    for (const auto& f : perf) {
        h << "<tr><td>" << html_escape(f.group) << "</td><td>" << html_escape(f.what) << "</td><td>"
          << format_number("%.4f", f.engine_seconds) << "</td><td>"
          << (f.other_seconds > 0 ? format_number("%.4f", f.other_seconds) : "-") << "</td><td>"
          << ratio_text(f) << "</td><td>" << html_escape(f.note) << "</td></tr>\n";
    }
    h << "</tbody></table>\n";
}

void choices(std::ostringstream& h, const std::vector<BenchChoice>& choices) {
    if (choices.empty()) {
        h << "<p class=\"small\">This bench.json does not record the cheapest setting within "
             "each scene's tolerance.</p>\n";
        return;
    }
    h << "<h3>The cheapest setting within each scene's tolerance</h3>\n"
      << choices_table_html(choices);
}

void charts(std::ostringstream& h, const std::vector<BenchPoint>& points,
            const std::vector<BenchChoice>& choices) {
    const auto scenes = bench_chart_scenes(points);
    h << "<h3>Error against time</h3>\n<p class=\"small\">" << points.size() << " points on "
      << scenes.size() << (scenes.size() == 1 ? " scene." : " scenes.")
      << " RMS error (on a scene with a tolerance, against the committed reference its own test "
         "compares with; else against its converged reference; named on the chart) against the "
         "median time, log-log; the grey line is the Pareto front. "
      << kChartLegend << "</p>\n<div class=\"charts\">";
    for (const auto& scene : scenes) {
        const BenchChoice* c = choice_for(scene, choices);
        const std::string svg = bench_chart_svg(scene, points, c);
        if (!starts_with(svg, "<svg")) {
            h << "<div>" << html_escape(scene) << ": " << svg << "</div>\n";
            continue;
        }
        h << "<figure class=\"chart-and-points\"><img class=\"chart\" alt=\"bench chart "
          << html_escape(scene) << "\" src=\"data:image/svg+xml;base64," << base64(svg) << "\">"
          << points_table_html(scene, points, c) << "</figure>\n";
    }
    h << "</div>\n";
}

void skips_table(std::ostringstream& h, const BenchRecord& r) {
    if (!r.has_skips) {
        h << "<p class=\"small\">This bench.json does not record the renderers it left out.</p>\n";
        return;
    }
    if (r.result.skips.empty()) return;
    h << "<h3>Renderers left out</h3>\n<table id=\"bench-skips\"><thead><tr><th>scene</th><th>"
         "method</th><th>reason</th></tr></thead>\n<tbody>\n";
    for (const auto& k : r.result.skips) {
        h << "<tr><td>" << html_escape(k.scene) << "</td><td>" << html_escape(k.method)
          << "</td><td>" << html_escape(k.reason) << "</td></tr>\n";
    }
    h << "</tbody></table>\n";
}

}  // namespace

std::string bench_section_html(const std::optional<BenchRecord>& record,
                               const std::filesystem::path& dir) {
    std::ostringstream h;
    h << "<h2 id=\"bench\">Speed against accuracy</h2>\n";
    if (!record) {
        h << "<p class=\"small\" id=\"bench-missing\">No bench results: <code>"
          << html_escape((dir / "bench.json").string()) << "</code> does not exist. Run <code>"
          << kBenchCommand << "</code> (about 15 minutes) to make them.</p>\n";
        return h.str();
    }
    provenance(h, *record, dir);
    perf_table(h, record->result.perf);
    choices(h, record->result.choices);
    charts(h, record->result.points, record->result.choices);
    skips_table(h, *record);
    return h.str();
}

}  // namespace cc
