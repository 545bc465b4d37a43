// The report's rows: the one-line cause each row opens with, and the page's order (the cause
// before the images) and heat-map scale label. The browser test checks the same page in Chromium.
#include "harness/report/writer.h"

#include <gtest/gtest.h>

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
    e.metrics.n_pixels = 1000;
    e.metrics.n_fail = n_fail;
    e.metrics.max_error = 0.484;
    e.thresholds.fail = 6.1e-5;
    e.thresholds.fail_percent = 0.1;
    e.thresholds.hard_fail = 1e-3;
    e.edge_pixels = edge;
    e.shading_pixels = shading;
    e.attribution = attribution;
    return e;
}

const std::string kSpot = "diffuse of light 'spot' (100% of the difference by term, 100% by light)";

TEST(ReportCause, AFailingRowNamesTheTermAndLight) {
    EXPECT_EQ(row_cause(compared("fail", 500, 100, 400, kSpot)), kSpot);
}

TEST(ReportCause, MostlyEdgePixelsIsAnEdgeShiftBeforeTheAttribution) {
    const std::string c = row_cause(compared("fail", 500, 400, 100, kSpot));
    EXPECT_EQ(c.rfind("edge shift (400 edge, 100 shading pixels)", 0), 0u) << c;
    EXPECT_NE(c.find(kSpot), std::string::npos) << c;
}

TEST(ReportCause, WithoutAttributionTheSplitIsTheCause) {
    EXPECT_EQ(row_cause(compared("fail", 500, 100, 400)),
              "shading (100 edge, 400 shading pixels); term and light not attributed");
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

}  // namespace
}  // namespace cc
