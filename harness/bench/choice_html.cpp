#include "harness/bench/choice_html.h"

#include <sstream>

#include "harness/bench/chart.h"
#include "harness/common/html.h"

namespace cc {
namespace {

std::string verdict_text(const BenchChoice& c) {
    switch (c.verdict) {
        case StatedVerdict::kCheapest:
            return "the stated setting is the cheapest";
        case StatedVerdict::kCostlier:
            return "the stated setting spends " + format_number("%.3g", c.factor) +
                   "&times; the cheapest's time" +
                   (c.reason.empty() ? std::string(": no reason in the scene's meta")
                                     : ": " + html_escape(c.reason));
        case StatedVerdict::kMisses:
            return "the stated setting misses the scene's own tolerance (" +
                   format_number("%.3g", c.factor) + "&times; the cheapest's time)" +
                   (c.reason.empty() ? std::string() : ": " + html_escape(c.reason));
        case StatedVerdict::kNoneWithin:
            return "no engine setting is within the tolerance";
        case StatedVerdict::kNoStated:
            return "no stated point in this run";
        case StatedVerdict::kNoTolerance:
            break;
    }
    return "no tolerance: " + html_escape(c.tolerance);
}

}  // namespace

const BenchChoice* choice_for(const std::string& scene, const std::vector<BenchChoice>& choices) {
    for (const auto& c : choices) {
        if (c.scene == scene) return &c;
    }
    return nullptr;
}

std::string choices_table_html(const std::vector<BenchChoice>& choices) {
    std::ostringstream h;
    h << "<table id=\"bench-cheapest\"><thead><tr><th>scene</th><th>tolerance</th><th>cheapest "
         "within</th><th>its time s</th><th>its RMS</th><th>stated</th><th>its time s</th><th>its "
         "RMS</th><th>stated / cheapest</th><th>verdict</th></tr></thead>\n<tbody>\n";
    for (const auto& c : choices) {
        h << "<tr data-verdict=\"" << html_escape(stated_verdict_name(c.verdict)) << "\"><td>"
          << html_escape(c.scene) << "</td><td>" << html_escape(c.tolerance) << "</td>";
        if (c.found) {
            h << "<td>" << html_escape(c.cheapest) << "</td><td>"
              << format_number("%.4g", c.cheapest_seconds) << "</td><td>"
              << format_number("%.3g", c.cheapest_rms) << "</td>";
        } else {
            h << "<td>-</td><td>-</td><td>-</td>";
        }
        if (c.has_stated) {
            h << "<td>" << html_escape(c.stated) << (c.stated_within ? "" : " (not within)")
              << "</td><td>" << format_number("%.4g", c.stated_seconds) << "</td><td>"
              << format_number("%.3g", c.stated_rms) << "</td>";
        } else {
            h << "<td>-</td><td>-</td><td>-</td>";
        }
        h << "<td>" << (c.factor > 0 ? format_number("%.3g", c.factor) + "&times;" : "-")
          << "</td><td>" << verdict_text(c) << "</td></tr>\n";
    }
    h << "</tbody></table>\n";
    return h.str();
}

std::string points_table_html(const std::string& scene, const std::vector<BenchPoint>& points,
                              const BenchChoice* choice) {
    std::ostringstream h;
    h << "<table class=\"bench-points\" data-scene=\"" << html_escape(scene)
      << "\"><thead><tr><th>#</th><th>method</th><th>setting</th><th>time s</th>"
      << (choice && !choice->against.empty()
              ? "<th>RMS vs " + html_escape(choice->against) + "</th>"
              : std::string())
      << "<th>RMS vs converged</th><th>within</th><th>note</th></tr></thead>\n<tbody>\n";
    const auto numbered = bench_chart_points(scene, points);
    for (std::size_t i = 0; i < numbered.size(); ++i) {
        const BenchPoint& b = numbered[i];
        const bool cheapest = choice && choice->found && b.config == choice->cheapest &&
                              b.method.rfind("engine", 0) == 0;
        std::string time = format_number("%.4g", b.median_seconds);
        if (b.frame_seconds > 0) {
            time = format_number("%.3g", b.frame_seconds) + " frame, " + time + " process";
        }
        h << "<tr" << (cheapest ? " class=\"cheapest\"" : "") << "><td>" << i + 1 << "</td><td>"
          << html_escape(b.method) << "</td><td>" << html_escape(b.config)
          << (b.stated ? " <b>(stated)</b>" : "") << (cheapest ? " <b>(cheapest within)</b>" : "")
          << "</td><td>" << time << "</td><td>";
        if (choice && !choice->against.empty()) {
            h << (b.scene_rms >= 0 ? format_number("%.3g", b.scene_rms) : std::string("-"))
              << "</td><td>";
        }
        h << format_number("%.3g", b.rms_error) << "</td><td>"
          << (b.within_tolerance ? "yes" : "no") << "</td><td>" << html_escape(b.note)
          << "</td></tr>\n";
    }
    h << "</tbody></table>\n";
    return h.str();
}

}  // namespace cc
