// Reads back a bench run's bench.json (written by write_bench, harness/bench/bench.h) so that the
// report can embed its figures without re-running it. The format:
//   {"crosscheck_bench": 1,
//    "provenance": {"date", "command", "threads", "runs", "crosscheck_version"},
//    "points": [{"scene", "method", "config", "reference", "runs", "median_s", "min_s", "max_s",
//                "rms_error", "max_error", "pareto", "note", "frame_s", "within_tolerance",
//                "stated", "scene_rms"}, …],
//    "skips": [{"scene", "method", "reason"}, …],
//    "perf": [{"group", "what", "engine_s", "other_s", "ratio", "note"}, …],
//    "choices": [{"scene", "criterion", "tolerance", "tolerance_rms", "against", "reason", "found",
//                 "cheapest", "cheapest_s", "cheapest_rms", "has_stated", "stated", "stated_s",
//                 "stated_rms", "stated_within", "factor", "verdict"}, …]}
// (harness/bench/cheapest.h). A bench.json without "choices" or the points' last four keys is
// read without them: no choice, no tolerance line, no point marked; without "scene_rms" and
// "against", its charts plot rms_error.
// A bench.json from before the report embedded it has no version, provenance or skips, and its
// points only scene, method, config, median_s, min_s, max_s, rms_error, max_error and pareto: it
// is read, with what it lacks marked. Every key that is there must have its type: otherwise
// SceneError names the file, the JSON pointer, the value found and what was expected.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "harness/bench/bench.h"

namespace cc {

struct BenchRecord {
    std::filesystem::path file;
    BenchResult result;
    bool has_provenance = false;  // false: an older bench.json
    bool has_skips = false;
    std::string modified;  // the file's modification time, UTC ISO 8601
};

inline constexpr int kBenchFormatVersion = 1;

// DIR/bench.json, or nullopt when there is none. Throws SceneError when it is malformed.
std::optional<BenchRecord> read_bench_results(const std::filesystem::path& dir);

}  // namespace cc
