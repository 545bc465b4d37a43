// The report's rows: the one-line cause each row opens with, and the page's order (the cause
// before the images) and heat-map scale label. The browser test checks the same page in Chromium.
#include "harness/report/writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace cc {
namespace {

ReportEntry compared(const std::string& status, long long n_fail, long long edge, long long shading,
                     const std::string& attribution = "") {
    ReportEntry e;
    e.scene = "lambert-spot";
    e.renderer = "povray";
    e.status = status;
    e.measured = true;
    e.metrics.n_pixels = 1000;
    e.metrics.n_fail = n_fail;
    e.metrics.max_error = 0.484;
    e.thresholds.fail = 6.1e-5;
    e.thresholds.fail_percent = 0.1;
    e.thresholds.hard_fail = 1e-3;
    e.encoding_step = 3.05e-5;
    e.outliers.systematic = n_fail;
    e.outliers.elsewhere_max_error = e.metrics.max_error;
    e.edge_pixels = edge;
    e.shading_pixels = shading;
    e.attribution = attribution;
    return e;
}

const std::string kSpot = "diffuse of light 'spot' (100% of the difference by term, 100% by light)";

std::string read(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string html_of(const std::vector<ReportEntry>& entries) {
    const test::TempDir dir;
    write_html(entries, dir.path() / "index.html");
    return read(dir.path() / "index.html");
}

// The systematic difference, and how far from passing it is: the share over the threshold beside
// the share allowed, the largest difference in steps and against the hard bound.
TEST(ReportCause, AFailingRowNamesTheTermAndLightThenHowFarFromPassing) {
    EXPECT_EQ(row_cause(compared("fail", 500, 100, 400, kSpot)),
              kSpot +
                  "; 50 % of pixels over 2 steps (0.1 % allowed), max 0.484 (15869 steps), over "
                  "the hard bound 0.001");
}

// One bad pixel: no edge shift, no term, and the rest of the image as near as it is.
TEST(ReportCause, AnIsolatedPixelAloneIsTheWholeCause) {
    ReportEntry e = compared("fail", 1, 1, 0, kSpot);
    e.outliers = {1, {{30, 35}}, 0.484, 0, 1.2e-5};
    EXPECT_EQ(row_cause(e),
              "1 isolated pixel at (30, 35), off by 0.484 (15869 steps), over the hard bound "
              "0.001; elsewhere no pixel over 2 steps, max 1.2e-05 (0.393 steps)");
}

TEST(ReportCause, IsolatedPixelsComeBeforeTheSystematicDifference) {
    ReportEntry e = compared("fail", 175, 10, 165, kSpot);
    e.outliers = {5, {{1, 2}, {3, 4}, {5, 6}}, 0.484, 170, 1.8e-4};
    EXPECT_EQ(row_cause(e),
              "5 isolated pixels at (1, 2), (3, 4), (5, 6), …, off by up to 0.484 (15869 steps), "
              "over the hard bound 0.001; elsewhere 17 % of pixels over 2 steps, max 0.00018 "
              "(5.9 steps); " +
                  kSpot);
}

TEST(ReportCause, MostlyEdgePixelsIsAnEdgeShiftBeforeTheAttribution) {
    const std::string c = row_cause(compared("fail", 500, 400, 100, kSpot));
    EXPECT_EQ(c.rfind("edge shift (400 edge, 100 shading pixels)", 0), 0u) << c;
    EXPECT_NE(c.find(kSpot), std::string::npos) << c;
}

TEST(ReportCause, WithoutAttributionTheSplitIsTheCause) {
    EXPECT_EQ(row_cause(compared("fail", 500, 100, 400)),
              "shading (100 edge, 400 shading pixels); term and light not attributed; 50 % of "
              "pixels over 2 steps (0.1 % allowed), max 0.484 (15869 steps), over the hard "
              "bound 0.001");
}

TEST(ReportCause, PixelsOverFailInAPassingRowAreWithinTheAllowance) {
    const std::string c = row_cause(compared("pass", 1, 0, 1));
    EXPECT_EQ(c.rfind("within the allowance: 1 pixel (0.1 %) over the fail threshold", 0), 0u) << c;
}

TEST(ReportCause, PixelsExplainedByTheShadowCacheBoundAreNamedFirst) {
    ReportEntry e = compared("pass", 0, 0, 0);
    e.explained_pixels = 7;
    e.explained_max_error = 0.0074;
    e.explained_by = "the shadow-cache bound";
    EXPECT_EQ(row_cause(e),
              "explained by the shadow-cache bound: 7 pixels over the fail threshold (largest "
              "difference 0.0074)");
    e.metrics.n_fail = 1;
    EXPECT_EQ(row_cause(e).rfind("explained by the shadow-cache bound: 7 pixels", 0), 0u);
    EXPECT_NE(row_cause(e).find("; within the allowance: 1 pixel"), std::string::npos);
}

TEST(ReportCause, PassingAndMessageRows) {
    EXPECT_EQ(row_cause(compared("pass", 0, 0, 0)), "within tolerance");
    ReportEntry missing = compared("missing", 0, 0, 0);
    missing.message = "no povray reference";
    EXPECT_EQ(row_cause(missing), "no povray reference");
}

TEST(ReportHtml, TheSummaryCountsThePixelsTheBoundExplains) {
    ReportEntry e = compared("pass", 0, 0, 0);
    e.explained_pixels = 7;
    e.explained_max_error = 0.0074;
    e.explained_by = "the shadow-cache bound";
    const test::TempDir dir;
    write_html({e, compared("pass", 0, 0, 0)}, dir.path() / "index.html");
    std::ifstream in(dir.path() / "index.html");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string html = ss.str();
    EXPECT_NE(html.find("7 pixels explained by the shadow-cache bound, in 1 comparison</span>"),
              std::string::npos);
    EXPECT_NE(html.find("<span>explained</span><span>7 px</span>"), std::string::npos);
    // Serialised with the row, so merged shards keep it.
    const ReportEntry back = entry_from_json(to_json(e));
    EXPECT_EQ(back.explained_pixels, 7);
    EXPECT_EQ(back.explained_max_error, 0.0074);
}

TEST(ReportHtml, TheRowOpensWithItsCauseAndItsScaleReadsTheLargestDifference) {
    ReportEntry e = compared("fail", 500, 100, 400, kSpot);
    e.image_width = 2;
    e.diff_full_scale = e.metrics.max_error;
    e.images.engine = e.images.reference = e.images.diff = e.images.edges = "data:image/png;x";
    const test::TempDir dir;
    write_html({e}, dir.path() / "index.html");
    std::ifstream in(dir.path() / "index.html");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string html = ss.str();
    const auto row = html.find("<tr class=\"fail\"");
    ASSERT_NE(row, std::string::npos);
    const auto cause = html.find("<div class=\"cause\">diffuse of light &#39;spot&#39;", row);
    const auto metrics = html.find("<div class=\"metrics\">", row);
    const auto image = html.find("<img class=\"im", row);
    ASSERT_NE(cause, std::string::npos);
    ASSERT_NE(metrics, std::string::npos);
    EXPECT_LT(cause, metrics);
    EXPECT_LT(metrics, image);
    EXPECT_NE(html.find("<span class=\"scale-max\">0.484</span><span>= max</span>", row),
              std::string::npos);
    EXPECT_NE(html.find("linear from 0 to the row&#39;s largest difference", row),
              std::string::npos);
}

// A scene the renderer under test declines is counted apart: neither a failure nor a pass, after
// the warnings, skipped in JUnit.
TEST(ReportSummary, NotSupportedIsCountedApart) {
    ReportEntry declined = compared("not-supported", 0, 0, 0);
    declined.scene = "area-light-soft-shadows";
    declined.message = "not supported by the renderer under test: no grid area lights";
    std::vector<ReportEntry> entries = {declined, compared("pass", 0, 0, 0),
                                        compared("warn", 2, 0, 2), compared("fail", 500, 0, 500)};
    const ReportSummary s = summarize(entries);
    EXPECT_EQ(s.fail, 1);
    EXPECT_EQ(s.warn, 1);
    EXPECT_EQ(s.pass, 1);
    EXPECT_EQ(s.not_supported, 1);
    EXPECT_FALSE(declined.failed());
    sort_for_report(entries);
    EXPECT_EQ(entries[2].status, "not-supported");
    EXPECT_EQ(row_cause(declined), declined.message);
    const test::TempDir dir;
    write_junit(entries, dir.path() / "junit.xml");
    std::ifstream in(dir.path() / "junit.xml");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_NE(ss.str().find("failures=\"1\""), std::string::npos);
    EXPECT_NE(ss.str().find("<skipped message=\"not supported by the renderer under test: no grid "
                            "area lights\"/>"),
              std::string::npos);
}

// In under-test mode every label names the renderer under test; the engine's keep their words.
TEST(ReportHtml, LabelsNameWhatIsUnderTest) {
    ReportEntry e = compared("fail", 500, 100, 400, kSpot);
    e.image_width = 2;
    e.engine_seconds = 0.0125;
    e.images.engine = e.images.reference = e.images.diff = e.images.edges = "data:image/png;x";
    const std::string engine = html_of({e});
    EXPECT_NE(engine.find("<th>engine, reference, |engine - reference|, edges"), std::string::npos);
    EXPECT_NE(engine.find("to swap engine and reference."), std::string::npos);
    EXPECT_NE(engine.find("<div class=\"small\">engine 12.5 ms</div>"), std::string::npos);
    EXPECT_NE(engine.find("<figcaption>|engine - reference|, mean"), std::string::npos);
    e.under_test = "renderer under test";
    const std::string tested = html_of({e});
    EXPECT_NE(tested.find("<th>renderer under test, reference, |renderer under test - "
                          "reference|, edges"),
              std::string::npos);
    EXPECT_NE(tested.find("to swap renderer under test and reference."), std::string::npos);
    EXPECT_NE(tested.find("<div class=\"small\">renderer under test 12.5 ms</div>"),
              std::string::npos);
    EXPECT_NE(tested.find("<figcaption>|renderer under test - reference|, mean"),
              std::string::npos);
    const auto table = tested.find("<table id=\"results\">");
    ASSERT_NE(table, std::string::npos);
    EXPECT_EQ(tested.find("engine", table), std::string::npos);
}

// The renderer under test's failures are its own differences: no regenerate-references advice,
// but its cause and the command that re-runs the scene alone.
TEST(ReportHtml, TheUnderTestBannerSaysWhatTheAuthorCanDo) {
    ReportEntry e = compared("fail", 500, 100, 400, kSpot);
    e.scene_file = "scenes/lambert-spot.json";
    e.under_test = "renderer under test";
    e.under_test_command = "/opt/r {scene} -o {out} --name 'x'";
    const std::string tested = html_of({e});
    EXPECT_EQ(tested.find("refs --renderer"), std::string::npos);
    EXPECT_EQ(tested.find("id=\"banner\""), std::string::npos);
    EXPECT_NE(tested.find("id=\"banner-under-test\""), std::string::npos);
    EXPECT_NE(tested.find("<b>lambert-spot</b> vs povray: diffuse of light &#39;spot&#39;"),
              std::string::npos);
    EXPECT_NE(tested.find("<code>build/bin/crosscheck check scenes/lambert-spot.json --renderer "
                          "povray --renderer-command &#39;/opt/r {scene} -o {out} --name "
                          "&#39;\\&#39;&#39;x&#39;\\&#39;&#39;&#39;</code>"),
              std::string::npos);
    e.under_test = "engine";
    e.under_test_command.clear();
    const std::string engine = html_of({e});
    EXPECT_NE(engine.find("If the engine is right and the references are stale, regenerate only "
                          "the failing ones:<code>build/bin/crosscheck refs --renderer povray "
                          "--force scenes/lambert-spot.json</code>"),
              std::string::npos);
    EXPECT_EQ(engine.find("banner-under-test"), std::string::npos);
}

// A row whose images were not compared has no figures: null in results.json, "—" in the page.
TEST(ReportJson, ARowNotComparedHasNullMetrics) {
    ReportEntry declined;
    declined.scene = "area-light-soft-shadows";
    declined.renderer = "povray";
    declined.status = "not-supported";
    declined.message = "not supported by the renderer under test: no grid area lights";
    declined.under_test = "renderer under test";
    const nlohmann::json j = to_json(declined);
    for (const auto& [name, value] : j.at("metrics").items()) {
        EXPECT_TRUE(value.is_null()) << name;
    }
    for (const char* name : {"fail", "fail_percent", "hard_fail", "warn", "warn_percent"}) {
        EXPECT_TRUE(j.at("thresholds").at(name).is_null()) << name;
    }
    for (const char* name : {"reference_max", "encoding_step", "edge_pixels", "shading_pixels",
                             "diff_full_scale", "outliers"}) {
        EXPECT_TRUE(j.at(name).is_null()) << name;
    }
    EXPECT_TRUE(j.at("explained").at("pixels").is_null());
    const ReportEntry back = entry_from_json(j);
    EXPECT_FALSE(back.measured);
    EXPECT_EQ(back.message, declined.message);
    const std::string html = html_of({back});
    EXPECT_NE(html.find("data-max-error=\"—\""), std::string::npos);
    EXPECT_NE(html.find("<span>max</span><span>—</span>"), std::string::npos);
    // A compared row keeps its figures, an infinite difference (a NaN pixel) included.
    ReportEntry nan = compared("fail", 1, 0, 1);
    nan.metrics.max_error = INFINITY;
    const ReportEntry nan_back = entry_from_json(to_json(nan));
    EXPECT_TRUE(nan_back.measured);
    EXPECT_TRUE(std::isinf(nan_back.metrics.max_error));
    EXPECT_EQ(nan_back.metrics.n_fail, 1);
    EXPECT_EQ(nan_back.outliers.systematic, 1);
}

}  // namespace
}  // namespace cc
