// One row of the report: a (scene, reference renderer) comparison and everything shown about it.
// Serialised to results.json, so shards can be merged into one report.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "harness/compare/compare.h"
#include "harness/report/outliers.h"

namespace cc {

struct ReportEntry {
    std::string scene;  // name: the scene file's stem
    std::string scene_file;
    std::string description;
    std::string renderer;  // "povray"
    std::string renderer_version;
    // "pass", "warn", "fail"; "missing" (no reference) and "error" (could not compare) count as
    // failures; "not-supported" (the renderer under test declined the scene) is neither.
    std::string status;
    std::string message;  // for missing/error
    // Whether the images were compared under the tolerance: a row that was not (not supported,
    // missing, error, statistical) has every figure below null in results.json, "—" in the page.
    bool measured = false;
    CompareResult metrics;  // of the pixels a computed bound does not explain
    Outliers outliers;      // of the same pixels, when some are over the fail threshold
    // Pixels over the fail threshold explained by a computed bound (harness/compare/explained.h),
    // and the largest difference among them.
    long long explained_pixels = 0;
    double explained_max_error = 0;
    std::string explained_by;  // the bound's name: "the shadow-cache bound"
    CompareThresholds thresholds;
    std::string tolerance_reason;
    double reference_max = 0;
    double encoding_step = 0;
    double engine_seconds = 0;
    std::string under_test = "engine";  // or "renderer under test" (report --renderer-command)
    std::string under_test_command;     // its --renderer-command, to re-run one scene with check
    int image_width = 0;
    long long edge_pixels = 0;
    long long shading_pixels = 0;
    // For a row judged by the statistical z-test against a renderer under test: {"runs",
    // "seeded", "test"} (harness/references/command_estimate.h); null otherwise, and then left
    // out of results.json.
    nlohmann::json statistical = nullptr;
    // The tolerance a renderer under test is held to when it is not the scene's own
    // (report --tolerance-scale): {"scale", "reason"}; null otherwise, and then left out.
    nlohmann::json tolerance_held = nullptr;
    std::string attribution;  // one line: the term and the light carrying the difference
    nlohmann::json attribution_detail = nlohmann::json::object();
    double diff_full_scale = 0;
    struct Images {
        std::string engine, reference, diff, edges;  // data: URIs
    } images;

    bool failed() const { return status == "fail" || status == "missing" || status == "error"; }
};

nlohmann::json to_json(const ReportEntry& e);
ReportEntry entry_from_json(const nlohmann::json& j);

}  // namespace cc
