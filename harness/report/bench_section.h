// The report's "Speed against accuracy" section, from the latest bench run's bench.json
// (harness/bench/results.h): when and how it ran, the --perf figures, each scene's error-vs-time
// chart (drawn again from the recorded points, inlined as an SVG data URI) and the renderers left
// out. The bench takes about 15 minutes and is not run by the report: with no bench.json the
// section is one line saying how to make one.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "harness/bench/results.h"

namespace cc {

// The command the section suggests when `dir` has no bench.json.
inline constexpr const char* kBenchCommand = "crosscheck bench --perf --threads 2";

std::string bench_section_html(const std::optional<BenchRecord>& record,
                               const std::filesystem::path& dir);

}  // namespace cc
