#include "harness/bench/bench.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "harness/bench/chart.h"
#include "harness/bench/choice_html.h"
#include "harness/common/html.h"

namespace cc {
namespace {

std::string csv_field(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

void write_bench(const BenchResult& r, const std::filesystem::path& out) {
    std::filesystem::create_directories(out);
    std::ostringstream csv;
    csv << "scene,method,config,reference,runs,median_s,min_s,max_s,rms_error,max_error,pareto,"
           "note,frame_s,within_tolerance,stated,scene_rms\n";
    const BenchProvenance& pv = r.provenance;
    nlohmann::json j = {{"crosscheck_bench", 1},
                        {"provenance",
                         {{"date", pv.date},
                          {"command", pv.command},
                          {"threads", pv.threads},
                          {"runs", pv.runs},
                          {"crosscheck_version", pv.crosscheck_version}}},
                        {"points", nlohmann::json::array()},
                        {"skips", nlohmann::json::array()},
                        {"perf", nlohmann::json::array()},
                        {"choices", nlohmann::json::array()}};
    for (const auto& b : r.points) {
        csv << b.scene << "," << b.method << "," << csv_field(b.config) << ","
            << csv_field(b.reference) << "," << b.runs << "," << b.median_seconds << ","
            << b.min_seconds << "," << b.max_seconds << "," << b.rms_error << "," << b.max_error
            << "," << (b.pareto ? 1 : 0) << "," << csv_field(b.note) << "," << b.frame_seconds
            << "," << (b.within_tolerance ? 1 : 0) << "," << (b.stated ? 1 : 0) << ","
            << b.scene_rms << "\n";
        j["points"].push_back({{"scene", b.scene},
                               {"method", b.method},
                               {"config", b.config},
                               {"reference", b.reference},
                               {"runs", b.runs},
                               {"median_s", b.median_seconds},
                               {"min_s", b.min_seconds},
                               {"max_s", b.max_seconds},
                               {"rms_error", b.rms_error},
                               {"max_error", b.max_error},
                               {"pareto", b.pareto},
                               {"note", b.note},
                               {"frame_s", b.frame_seconds},
                               {"within_tolerance", b.within_tolerance},
                               {"stated", b.stated},
                               {"scene_rms", b.scene_rms}});
    }
    for (const auto& c : r.choices) {
        j["choices"].push_back({{"scene", c.scene},
                                {"criterion", c.criterion},
                                {"tolerance", c.tolerance},
                                {"tolerance_rms", c.tolerance_rms},
                                {"against", c.against},
                                {"reason", c.reason},
                                {"found", c.found},
                                {"cheapest", c.cheapest},
                                {"cheapest_s", c.cheapest_seconds},
                                {"cheapest_rms", c.cheapest_rms},
                                {"has_stated", c.has_stated},
                                {"stated", c.stated},
                                {"stated_s", c.stated_seconds},
                                {"stated_rms", c.stated_rms},
                                {"stated_within", c.stated_within},
                                {"factor", c.factor},
                                {"verdict", stated_verdict_name(c.verdict)}});
    }
    std::ostringstream skips_csv;
    skips_csv << "scene,method,reason\n";
    for (const auto& k : r.skips) {
        skips_csv << k.scene << "," << k.method << "," << csv_field(k.reason) << "\n";
        j["skips"].push_back({{"scene", k.scene}, {"method", k.method}, {"reason", k.reason}});
    }
    for (const auto& c : r.choices) {
        std::printf("%-45s %-28s %s\n", kChoiceGroup, c.scene.c_str(), c.summary().c_str());
    }
    for (const auto& f : r.perf) {
        j["perf"].push_back({{"group", f.group},
                             {"what", f.what},
                             {"engine_s", f.engine_seconds},
                             {"other_s", f.other_seconds},
                             {"ratio", f.ratio},
                             {"note", f.note}});
        if (f.group == kChoiceGroup) continue;  // printed above, with its summary
        std::printf("%-45s %-28s engine %9.4f s  other %9.4f s  ratio %9.3g  %s\n", f.group.c_str(),
                    f.what.c_str(), f.engine_seconds, f.other_seconds, f.ratio, f.note.c_str());
    }
    write_text_file(out / "bench.csv", csv.str());
    write_text_file(out / "bench-skips.csv", skips_csv.str());
    write_text_file(out / "bench.json", j.dump(1) + "\n");

    std::ostringstream h;
    h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crosscheck "
         "bench</title><style>body{font-family:system-ui,sans-serif;margin:1.2em}"
         ".charts{display:flex;flex-wrap:wrap;gap:1em}.chart-and-points{display:flex;gap:.5em;"
         "flex-wrap:wrap;align-items:flex-start}.chart-and-points svg{flex:none}tr.cheapest "
         "td{background:#eef6ee}table{border-collapse:collapse}"
         "td,th{border-bottom:1px solid #ddd;padding:.3em .6em;font-size:.9em;text-align:left}"
         "</style></head><body>\n<h1>crosscheck bench: speed against accuracy</h1>\n"
         "<p>Error against time: on a scene with a tolerance, the RMS error against the "
         "committed reference its own test compares with (named on its chart); else against the "
         "converged reference (POV-Ray supersampled 8x8, else Cycles 8x8, else the engine's own "
         "8x8), which the tables give beside it for every point. Time: the median of the runs "
         "(see the runs column of bench.csv; Cycles points are timed over fewer runs, one "
         "Blender process per point, its start-up included). Log-log; the grey line is the "
         "Pareto front. "
      << kChartLegend << "</p>\n";
    if (!r.choices.empty()) {
        h << "<h2>The cheapest setting within each scene's tolerance</h2>\n"
          << choices_table_html(r.choices);
    }
    h << "<div class=\"charts\">";
    for (const auto& s : bench_chart_scenes(r.points)) {
        const BenchChoice* c = choice_for(s, r.choices);
        h << "<div class=\"chart-and-points\">" << bench_chart_svg(s, r.points, c)
          << points_table_html(s, r.points, c) << "</div>\n";
    }
    h << "</div>\n";
    if (!r.skips.empty()) {
        h << "<h2>Renderers left out</h2>\n<table><tr><th>scene</th><th>method</th><th>reason"
             "</th></tr>\n";
        for (const auto& k : r.skips) {
            h << "<tr><td>" << html_escape(k.scene) << "</td><td>" << html_escape(k.method)
              << "</td><td>" << html_escape(k.reason) << "</td></tr>\n";
        }
        h << "</table>\n";
    }
    if (!r.perf.empty()) {
        h << "<h2>Side by side (crosscheck bench --perf)</h2>\n<table><tr><th>figure</th><th>what"
             "</th><th>engine s</th><th>other s</th><th>ratio</th><th>note</th></tr>\n";
        for (const auto& f : r.perf) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "<td>%.4f</td><td>%.4f</td><td>%.3g</td>",
                          f.engine_seconds, f.other_seconds, f.ratio);
            h << "<tr><td>" << html_escape(f.group) << "</td><td>" << html_escape(f.what) << "</td>"
              << buf << "<td>" << html_escape(f.note) << "</td></tr>\n";
        }
        h << "</table>\n";
    }
    h << "</body></html>\n";
    write_text_file(out / "index.html", h.str());
}

}  // namespace cc
