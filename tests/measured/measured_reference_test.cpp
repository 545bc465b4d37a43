// A transitive cross-validation of measured materials against Cycles: Cycles renders the analytic
// lobe (the committed reference of blender-ggx-ramp or blender-beckmann), the engine renders the
// scene's measured twin, whose tables it tabulated from that lobe. The two are compared under the
// analytic scene's tolerance after each difference is reduced by the tabulation bound B:
//   |E_twin − R| ≤ |E_twin − E_analytic| + |E_analytic − R| ≤ B + the tolerance,
// the first from the bound (tests/measured/measured_twin_test.cpp), the second the canonical
// check. A table 1 % off in scale fails.
#include <gtest/gtest.h>

#include "harness/compare/scene_check.h"
#include "harness/store/reference_store.h"
#include "tests/measured/measured_twin.h"

namespace cc {
namespace {

// The reference with each value moved towards the engine's by up to the bound: what is left is
// the difference the bound does not account for.
Reference beyond_bound(const Reference& reference, const Image& engine, const Image& bound) {
    Reference r = reference;
    for (std::size_t i = 0; i < r.image.pixels.size(); ++i) {
        const double d = double(reference.image.pixels[i]) - engine.pixels[i];
        const double left = std::max(std::abs(d) - double(bound.pixels[i]), 0.0);
        r.image.pixels[i] = static_cast<float>(engine.pixels[i] + std::copysign(left, d));
    }
    return r;
}

struct Transitive {
    SceneCheck plain;    // the twin against the reference, no bound
    SceneCheck bounded;  // beyond the bound
};

Transitive check_transitive(MeasuredTwin& twin, const Scene& measured, const Reference& reference,
                            const char* label) {
    const Image engine = render(measured);
    const Image& bound = twin.bound();
    Transitive t;
    t.plain = check_against(twin.analytic, engine, reference);
    t.bounded = check_against(twin.analytic, engine, beyond_bound(reference, engine, bound));
    std::printf(
        "%s: against Cycles %s (max error %.3g, %lld pixels over %.3g); beyond the bound %s "
        "(max error %.3g, %lld pixels over)\n",
        label, verdict_name(t.plain.result.verdict), t.plain.result.max_error,
        t.plain.result.n_fail, t.plain.thresholds.fail, verdict_name(t.bounded.result.verdict),
        t.bounded.result.max_error, t.bounded.result.n_fail);
    return t;
}

void expect_transitive(const std::string& name) {
    const auto file = canonical_scene(name);
    const auto twin = make_measured_twin(file, measured_twin_json(file, "trilinear"));
    const ReferencePaths paths = reference_paths(
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "references", "blender", name);
    const Reference reference = *read_reference(paths);
    // The analytic scene passes its canonical check: the second inequality's premise.
    EXPECT_EQ(check_against(twin->analytic, render(twin->analytic), reference).result.verdict,
              Verdict::kPass);
    EXPECT_EQ(
        check_transitive(*twin, twin->measured, reference, name.c_str()).bounded.result.verdict,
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
        EXPECT_EQ(check_transitive(*twin, scaled, reference, label.c_str()).bounded.result.verdict,
                  Verdict::kFail);
    }
}

TEST(MeasuredAgainstCycles, GgxRampThroughItsAnalyticReference) {
    expect_transitive("blender-ggx-ramp");
}

TEST(MeasuredAgainstCycles, BeckmannThroughItsAnalyticReference) {
    expect_transitive("blender-beckmann");
}

}  // namespace
}  // namespace cc
