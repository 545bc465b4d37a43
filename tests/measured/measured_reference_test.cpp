// A transitive cross-validation of measured materials against Cycles (check_measured_twin,
// harness/compare/measured_twin.h): Cycles renders the analytic lobe (the committed reference of
// blender-ggx-ramp or blender-beckmann), the engine renders the scene's measured twin, whose
// tables it tabulated from that lobe, and the tabulation bound explains what it can. A table 1 %
// off in scale fails.
#include <gtest/gtest.h>

#include "harness/compare/scene_check.h"
#include "harness/report/runner.h"
#include "harness/store/reference_store.h"
#include "tests/measured/measured_twin.h"

namespace cc {
namespace {

SceneCheck check_transitive(MeasuredTwin& twin, const Scene& measured, const Reference& reference,
                            const char* label) {
    const Image engine = render(measured);
    const SceneCheck plain = check_against(twin.analytic, engine, reference);
    const SceneCheck c = check_measured_twin(twin, engine, reference);
    std::printf(
        "%s: against Cycles %s (max error %.3g, %lld pixels over %.3g); with the bound %s "
        "(%lld pixels explained, max error of the rest %.3g, %lld over)\n",
        label, verdict_name(plain.result.verdict), plain.result.max_error, plain.result.n_fail,
        plain.thresholds.fail, verdict_name(c.result.verdict), c.explained.pixels,
        c.result.max_error, c.result.n_fail);
    return c;
}

void expect_transitive(const std::string& name) {
    const auto file = canonical_scene(name);
    const auto twin = make_test_twin(file, measured_twin_json(file, "trilinear"));
    const ReferencePaths paths = reference_paths(
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "references", "blender", name);
    const Reference reference = *read_reference(paths);
    // The analytic scene passes its canonical check: the second inequality's premise.
    EXPECT_EQ(check_against(twin->analytic, render(twin->analytic), reference).result.verdict,
              Verdict::kPass);
    EXPECT_EQ(check_transitive(*twin, twin->measured, reference, name.c_str()).result.verdict,
              Verdict::kPass);
    for (const double k : {1.01, 0.99}) {
        Scene scaled = twin->measured;
        for (Material& m : scaled.materials) {
            if (!m.measured) continue;
            MerlTable t = *m.measured->table;
            for (double& v : t.stored) v *= k;
            m.measured->table = std::make_shared<const MerlTable>(std::move(t));
        }
        const std::string label = name + ", table scale " + std::to_string(k);
        EXPECT_EQ(check_transitive(*twin, scaled, reference, label.c_str()).result.verdict,
                  Verdict::kFail);
    }
}

TEST(MeasuredAgainstCycles, GgxRampThroughItsAnalyticReference) {
    expect_transitive("blender-ggx-ramp");
}

TEST(MeasuredAgainstCycles, BeckmannThroughItsAnalyticReference) {
    expect_transitive("blender-beckmann");
}

// The report states the check: blender-ggx-ramp's meta.measured_twin gives it a row of its own
// against the Cycles reference, passing with the pixels the tabulation bound explains, the bound
// read from the references.
TEST(MeasuredAgainstCycles, TheReportHasTheTransitiveRow) {
    ReportOptions o;
    o.scenes_dir = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "scenes";
    o.references = std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "references";
    o.scene_glob = "blender-ggx-ramp";
    o.attribution = false;
    const std::vector<ReportEntry> entries = run_report(o);
    ASSERT_EQ(entries.size(), 2u);
    const ReportEntry& twin = entries[1];
    EXPECT_EQ(twin.scene, "blender-ggx-ramp measured twin");
    EXPECT_EQ(twin.renderer, "blender");
    EXPECT_EQ(twin.status, "pass") << twin.message;
    EXPECT_EQ(twin.explained_by, "the tabulation bound");
    // The bound recorded with the references (crosscheck twin-bounds), not computed again.
    EXPECT_NE(twin.tolerance_reason.find("the bound recorded in"), std::string::npos)
        << twin.tolerance_reason;
    EXPECT_GT(twin.explained_pixels, 0);
    EXPECT_NE(twin.description.find("transitive"), std::string::npos) << twin.description;
}

}  // namespace
}  // namespace cc
