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

}  // namespace

nlohmann::json to_json(const ReportEntry& e) {
    const auto& m = e.metrics;
    const auto& t = e.thresholds;
    return {
        {"scene", e.scene},
        {"scene_file", e.scene_file},
        {"description", e.description},
        {"renderer", e.renderer},
        {"renderer_version", e.renderer_version},
        {"status", e.status},
        {"message", e.message},
        {"metrics",
         {{"mean_error", m.mean_error},
          {"rms_error", m.rms_error},
          {"psnr", finite_or_null(m.psnr)},
          {"max_error", m.max_error},
          {"max_x", m.max_x},
          {"max_y", m.max_y},
          {"max_channel", m.max_channel},
          {"n_fail", m.n_fail},
          {"n_warn", m.n_warn},
          {"n_pixels", m.n_pixels}}},
        {"explained",
         {{"pixels", e.explained_pixels},
          {"max_error", e.explained_max_error},
          {"by", e.explained_by}}},
        {"thresholds",
         {{"fail", t.fail},
          {"fail_percent", t.fail_percent},
          {"hard_fail", finite_or_null(t.hard_fail)},
          {"warn", t.warn},
          {"warn_percent", t.warn_percent}}},
        {"tolerance_reason", e.tolerance_reason},
        {"reference_max", e.reference_max},
        {"encoding_step", e.encoding_step},
        {"engine_seconds", e.engine_seconds},
        {"under_test", e.under_test},
        {"image_width", e.image_width},
        {"edge_pixels", e.edge_pixels},
        {"shading_pixels", e.shading_pixels},
        {"attribution", e.attribution},
        {"attribution_detail", e.attribution_detail},
        {"diff_full_scale", e.diff_full_scale},
        {"images",
         {{"engine", e.images.engine},
          {"reference", e.images.reference},
          {"diff", e.images.diff},
          {"edges", e.images.edges}}},
    };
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
    e.metrics.mean_error = m.at("mean_error");
    e.metrics.rms_error = m.at("rms_error");
    e.metrics.psnr = from_finite_or_null(m.at("psnr"));
    e.metrics.max_error = m.at("max_error");
    e.metrics.max_x = m.at("max_x");
    e.metrics.max_y = m.at("max_y");
    e.metrics.max_channel = m.at("max_channel");
    e.metrics.n_fail = m.at("n_fail");
    e.metrics.n_warn = m.at("n_warn");
    e.metrics.n_pixels = m.at("n_pixels");
    if (j.contains("explained")) {
        e.explained_pixels = j["explained"].at("pixels");
        e.explained_max_error = j["explained"].at("max_error");
        e.explained_by = j["explained"].value("by", "");
    }
    const auto& t = j.at("thresholds");
    e.thresholds.fail = t.at("fail");
    e.thresholds.fail_percent = t.at("fail_percent");
    e.thresholds.hard_fail = from_finite_or_null(t.at("hard_fail"));
    e.thresholds.warn = t.at("warn");
    e.thresholds.warn_percent = t.at("warn_percent");
    e.tolerance_reason = j.at("tolerance_reason");
    e.reference_max = j.at("reference_max");
    e.encoding_step = j.at("encoding_step");
    e.engine_seconds = j.at("engine_seconds");
    e.under_test = j.value("under_test", "engine");
    e.image_width = j.at("image_width");
    e.edge_pixels = j.at("edge_pixels");
    e.shading_pixels = j.at("shading_pixels");
    e.attribution = j.at("attribution");
    e.attribution_detail = j.at("attribution_detail");
    e.diff_full_scale = j.at("diff_full_scale");
    const auto& im = j.at("images");
    e.images = {im.at("engine"), im.at("reference"), im.at("diff"), im.at("edges")};
    return e;
}

}  // namespace cc
