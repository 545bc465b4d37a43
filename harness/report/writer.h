// The report's outputs: a self-contained index.html (images inlined, no network), results.json
// (the rows, mergeable across shards) and JUnit XML (one testcase per comparison).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/report/entry.h"
#include "harness/stability/charts.h"

namespace cc {

struct ReportSummary {
    int pass = 0, warn = 0, fail = 0;  // missing and error count as fail
    int not_supported = 0;
};

ReportSummary summarize(const std::vector<ReportEntry>& entries);

// Failures first, then warnings, then passes; by scene name within each.
void sort_for_report(std::vector<ReportEntry>& entries);

void write_results_json(const std::vector<ReportEntry>& entries, const std::filesystem::path& file);
std::vector<ReportEntry> read_results_json(const std::filesystem::path& file);

void write_junit(const std::vector<ReportEntry>& entries, const std::filesystem::path& file);

// `stability`: the stability section's charts (harness/stability/charts.h), after the table.
// `bench`: the speed-against-accuracy section's HTML (report_bench_section.h), after that.
void write_html(const std::vector<ReportEntry>& entries, const std::filesystem::path& file,
                const std::vector<StabilityChart>& stability = {}, const std::string& bench = "",
                const std::string& local_global = "");

// The row's one-line cause, shown first: the term and light carrying the difference, "edge
// shift" when most differing pixels are edges, "explained by bound" when pixels over the fail
// threshold stay within the scene's stated allowance, or the message of a row without metrics
// (after its attribution, for a statistical row). Isolated pixels come first, apart from the rest
// (harness/report/outliers.h).
std::string row_cause(const ReportEntry& e);

// "1 isolated pixel at (30, 35), off by up to …; elsewhere …", or "" for none.
std::string outliers_text(const ReportEntry& e);

}  // namespace cc
