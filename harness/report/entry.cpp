#include "harness/report/entry.h"

#include <cmath>

namespace cc {
namespace {

// JSON has no infinity: an unbounded threshold is written as null.
nlohmann::json finite_or_null(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}
double from_finite_or_null(const nlohmann::json& j) {
    return j.is_null() ? INFINITY : j.get<double>();
}

// A figure of a row whose images were not compared is null: not measured, not 0.
template <typename T>
nlohmann::json measured_or_null(const ReportEntry& e, T v) {
    return e.measured ? nlohmann::json(v) : nullptr;
}
template <typename T>
T value_or_zero(const nlohmann::json& j) {
    return j.is_null() ? T{} : j.get<T>();
}

nlohmann::json outliers_json(const ReportEntry& e) {
    if (!e.measured) return nullptr;
    const Outliers& o = e.outliers;
    nlohmann::json at = nlohmann::json::array();
    for (const auto& [x, y] : o.at) at.push_back({x, y});
    return {{"isolated", o.isolated},
            {"at", at},
            {"isolated_max_error", finite_or_null(o.isolated_max_error)},
            {"systematic", o.systematic},
            {"elsewhere_max_error", finite_or_null(o.elsewhere_max_error)}};
}

}  // namespace

nlohmann::json to_json(const ReportEntry& e) {
    const auto& m = e.metrics;
    const auto& t = e.thresholds;
    nlohmann::json j = {
        {"scene", e.scene},
        {"scene_file", e.scene_file},
        {"description", e.description},
        {"renderer", e.renderer},
        {"renderer_version", e.renderer_version},
        {"status", e.status},
        {"message", e.message},
        {"metrics",
         {{"mean_error", measured_or_null(e, m.mean_error)},
          {"rms_error", measured_or_null(e, m.rms_error)},
          {"psnr", e.measured ? finite_or_null(m.psnr) : nullptr},
          {"max_error", e.measured ? finite_or_null(m.max_error) : nullptr},
          {"max_x", measured_or_null(e, m.max_x)},
          {"max_y", measured_or_null(e, m.max_y)},
          {"max_channel", measured_or_null(e, m.max_channel)},
          {"n_fail", measured_or_null(e, m.n_fail)},
          {"n_warn", measured_or_null(e, m.n_warn)},
          {"n_pixels", measured_or_null(e, m.n_pixels)}}},
        {"outliers", outliers_json(e)},
        {"explained",
         {{"pixels", measured_or_null(e, e.explained_pixels)},
          {"max_error", measured_or_null(e, e.explained_max_error)},
          {"by", e.explained_by}}},
        {"thresholds",
         {{"fail", measured_or_null(e, t.fail)},
          {"fail_percent", measured_or_null(e, t.fail_percent)},
          {"hard_fail", e.measured ? finite_or_null(t.hard_fail) : nullptr},
          {"warn", measured_or_null(e, t.warn)},
          {"warn_percent", measured_or_null(e, t.warn_percent)}}},
        {"tolerance_reason", e.tolerance_reason},
        {"reference_max", measured_or_null(e, e.reference_max)},
        {"encoding_step", measured_or_null(e, e.encoding_step)},
        {"engine_seconds", e.engine_seconds},
        {"under_test", e.under_test},
        {"under_test_command", e.under_test_command},
        {"image_width", e.image_width},
        {"edge_pixels", measured_or_null(e, e.edge_pixels)},
        {"shading_pixels", measured_or_null(e, e.shading_pixels)},
        {"attribution", e.attribution},
        {"attribution_detail", e.attribution_detail},
        {"diff_full_scale", measured_or_null(e, e.diff_full_scale)},
        {"images",
         {{"engine", e.images.engine},
          {"reference", e.images.reference},
          {"diff", e.images.diff},
          {"edges", e.images.edges}}},
    };
    // Only where they apply: the engine's rows keep the fields they have.
    if (!e.statistical.is_null()) j["statistical"] = e.statistical;
    if (!e.tolerance_held.is_null()) j["tolerance_held"] = e.tolerance_held;
    return j;
}

ReportEntry entry_from_json(const nlohmann::json& j) {
    ReportEntry e;
    e.scene = j.at("scene");
    e.scene_file = j.at("scene_file");
    e.description = j.at("description");
    e.renderer = j.at("renderer");
    e.renderer_version = j.at("renderer_version");
    e.status = j.at("status");
    e.message = j.at("message");
    const auto& m = j.at("metrics");
    // Written before the null figures: every row then held numbers, 0 where nothing was measured.
    // (max_error is null for an infinite difference too: n_pixels tells.)
    e.measured = !m.at("n_pixels").is_null();
    e.metrics.mean_error = value_or_zero<double>(m.at("mean_error"));
    e.metrics.rms_error = value_or_zero<double>(m.at("rms_error"));
    e.metrics.psnr = from_finite_or_null(m.at("psnr"));
    e.metrics.max_error = e.measured ? from_finite_or_null(m.at("max_error")) : 0.0;
    e.metrics.max_x = value_or_zero<int>(m.at("max_x"));
    e.metrics.max_y = value_or_zero<int>(m.at("max_y"));
    e.metrics.max_channel = value_or_zero<int>(m.at("max_channel"));
    e.metrics.n_fail = value_or_zero<long long>(m.at("n_fail"));
    e.metrics.n_warn = value_or_zero<long long>(m.at("n_warn"));
    e.metrics.n_pixels = value_or_zero<long long>(m.at("n_pixels"));
    if (j.contains("outliers") && !j["outliers"].is_null()) {
        const auto& o = j["outliers"];
        e.outliers.isolated = o.at("isolated");
        for (const auto& p : o.at("at")) e.outliers.at.emplace_back(p.at(0), p.at(1));
        e.outliers.isolated_max_error = from_finite_or_null(o.at("isolated_max_error"));
        e.outliers.systematic = o.at("systematic");
        e.outliers.elsewhere_max_error = from_finite_or_null(o.at("elsewhere_max_error"));
    }
    if (j.contains("explained")) {
        e.explained_pixels = value_or_zero<long long>(j["explained"].at("pixels"));
        e.explained_max_error = value_or_zero<double>(j["explained"].at("max_error"));
        e.explained_by = j["explained"].value("by", "");
    }
    const auto& t = j.at("thresholds");
    e.thresholds.fail = value_or_zero<double>(t.at("fail"));
    e.thresholds.fail_percent = value_or_zero<double>(t.at("fail_percent"));
    e.thresholds.hard_fail = from_finite_or_null(t.at("hard_fail"));
    e.thresholds.warn = value_or_zero<double>(t.at("warn"));
    e.thresholds.warn_percent = value_or_zero<double>(t.at("warn_percent"));
    e.tolerance_reason = j.at("tolerance_reason");
    e.reference_max = value_or_zero<double>(j.at("reference_max"));
    e.encoding_step = value_or_zero<double>(j.at("encoding_step"));
    e.engine_seconds = j.at("engine_seconds");
    e.under_test = j.value("under_test", "engine");
    e.under_test_command = j.value("under_test_command", "");
    e.image_width = j.at("image_width");
    e.edge_pixels = value_or_zero<long long>(j.at("edge_pixels"));
    e.shading_pixels = value_or_zero<long long>(j.at("shading_pixels"));
    e.statistical = j.value("statistical", nlohmann::json());
    e.tolerance_held = j.value("tolerance_held", nlohmann::json());
    e.attribution = j.at("attribution");
    e.attribution_detail = j.at("attribution_detail");
    e.diff_full_scale = value_or_zero<double>(j.at("diff_full_scale"));
    const auto& im = j.at("images");
    e.images = {im.at("engine"), im.at("reference"), im.at("diff"), im.at("edges")};
    return e;
}

}  // namespace cc
