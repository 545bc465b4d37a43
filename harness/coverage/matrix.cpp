#include "harness/coverage/matrix.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness/coverage/probe.h"
#include "harness/references/reference_renderer.h"
#include "harness/references/suite.h"
#include "harness/store/reference_store.h"
#include "scene/scene_features.h"

namespace cc {
// Named, not anonymous: a unity build may join this file with others of the same helpers.
namespace coverage_matrix {

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

// Whether the committed reference is a sampled one (its provenance's "statistical"); nullopt
// when the scene has no committed reference.
std::optional<bool> committed_statistical(const std::filesystem::path& references,
                                          const std::string& renderer, const std::string& scene) {
    const std::filesystem::path sidecar = reference_paths(references, renderer, scene).sidecar;
    std::ifstream in(sidecar);
    if (!in) return std::nullopt;
    const nlohmann::json provenance = nlohmann::json::parse(in, nullptr, false);
    if (provenance.is_discarded()) return std::nullopt;
    return provenance.value("statistical", false);
}

// The scene's measured twin as the model sees it: each glossy lobe a measured lobe of the twin's
// lookup with the lobe's weight (harness/compare/measured_twin.h; the table is not read here).
Scene measured_twin_model(const Scene& scene) {
    Scene twin = scene;
    twin.meta.measured_twin.reset();
    for (Material& m : twin.materials) {
        if (!m.glossy) continue;
        m.measured = Measured{{}, nullptr, *scene.meta.measured_twin, m.glossy->weight};
        m.glossy.reset();
    }
    return twin;
}

struct Rows {
    std::map<std::string, CoverageRow*> by_id;

    void add_reference(const Scene& scene, const std::string& renderer, const ReferenceScene& r) {
        for (Feature f : scene_features(scene).list()) {
            by_id.at(std::string(feature_info(f).id))->references[renderer].push_back(r);
        }
        for (const FeaturePair& p : scene_pairs(scene)) {
            by_id.at(pair_id(p))->references[renderer].push_back(r);
        }
    }
};

}  // namespace coverage_matrix

using namespace coverage_matrix;

bool CoverageRow::referenced() const {
    return std::any_of(references.begin(), references.end(),
                       [](const auto& r) { return !r.second.empty(); });
}

std::string CoverageRow::verdict() const {
    if (!accepted()) return "refused by the loader";
    if (referenced()) return "reference";
    if (std::any_of(claims.begin(), claims.end(),
                    [](const Claim& c) { return c.kind == "exact relation"; })) {
        return "exact relation";
    }
    return claims.empty() ? "nothing" : "closed form";
}

std::vector<const CoverageRow*> CoverageMatrix::unvalidated() const {
    std::vector<const CoverageRow*> out;
    for (const auto* rows : {&features, &pairs}) {
        for (const CoverageRow& r : *rows) {
            if (r.verdict() == "nothing") out.push_back(&r);
        }
    }
    return out;
}

CoverageMatrix build_coverage_matrix(const CoverageInputs& inputs) {
    CoverageMatrix m;
    const std::filesystem::path& root = inputs.source_dir;
    m.registry = read_test_registry(root / "tests" / "coverage" / "registry.json");
    for (const ReferenceRendererKind& k : reference_renderer_kinds()) {
        m.renderers.emplace_back(k.name);
    }
    const auto registered = [&](const std::string& test, const std::string& what) {
        if (!inputs.ctest_names || inputs.ctest_names->count(test)) return true;
        m.problems.push_back(what + ": the test " + test + " is not registered (ctest -N)");
        return false;
    };

    // The probes: the loader's and the exporters' word on each feature and pair.
    const ProbeFolder folder;
    const auto probe = [&](CoverageRow& row, std::vector<Feature> features) {
        const ProbeOutcome o = probe_features(features, folder);
        row.loader_refusal = o.loader_refusal;
        row.exporter_refusals = o.exporter_refusals;
        for (Feature f : features) {
            if (o.accepted() && !o.features.has(f)) {
                m.problems.push_back("the probe of " + row.id + " does not use " +
                                     std::string(feature_info(f).id));
            }
        }
    };
    for (const FeatureInfo& f : feature_table()) {
        CoverageRow row;
        row.id = f.id;
        row.title = f.title;
        row.section = f.section;
        probe(row, {f.feature});
        if (!row.accepted()) {
            m.problems.push_back("the probe of " + row.id + " is refused: " + row.loader_refusal);
        }
        m.features.push_back(std::move(row));
    }
    for (const FeaturePair& p : interacting_pairs()) {
        CoverageRow row;
        row.id = pair_id(p);
        row.title = std::string(feature_info(p.first).title) + " × " +
                    std::string(feature_info(p.second).title);
        row.why = p.why;
        probe(row, {p.first, p.second});
        m.pairs.push_back(std::move(row));
    }
    Rows rows;
    for (auto* list : {&m.features, &m.pairs}) {
        for (CoverageRow& r : *list) rows.by_id[r.id] = &r;
    }

    // The reference scenes of every suite.
    const std::filesystem::path references = root / "references";
    for (const SceneSuite& suite : m.registry.suites) {
        for (const std::filesystem::path& file : list_scenes(root / suite.folder)) {
            const Scene scene = load_suite_scene(file);
            const std::string stem = scene_name(file);
            const std::vector<std::string> renderers =
                suite.renderer.empty() ? scene.meta.references
                                       : std::vector<std::string>{suite.renderer};
            for (const std::string& renderer : renderers) {
                const std::string test =
                    replace_all(replace_all(suite.test, "{renderer}", renderer), "{scene}", stem);
                if (!registered(test, stem)) continue;
                ReferenceScene r{stem, test, false, suite.mark};
                if (suite.renderer.empty()) {
                    // Compared with the committed reference, whose provenance says how.
                    const std::optional<bool> statistical =
                        committed_statistical(references, renderer, stem);
                    if (!statistical) {
                        m.problems.push_back(stem + ": no committed " + renderer + " reference");
                        continue;
                    }
                    r.statistical = *statistical;
                }
                rows.add_reference(scene, renderer, r);
                if (!scene.meta.measured_twin) continue;
                const auto twin_test = m.registry.measured_twin_tests.find(stem);
                if (twin_test == m.registry.measured_twin_tests.end()) {
                    m.problems.push_back(stem + ": its measured twin has no test in the registry");
                    continue;
                }
                if (!registered(twin_test->second, stem + "'s measured twin")) continue;
                rows.add_reference(measured_twin_model(scene), renderer,
                                   {stem, twin_test->second, r.statistical, "measured twin"});
            }
        }
    }

    // The claims of exact relations and closed forms.
    for (const Claim& c : m.registry.claims) {
        if (!registered(c.test, "a claim")) continue;
        for (const std::string& id : c.validates) rows.by_id.at(id)->claims.push_back(c);
    }
    return m;
}

}  // namespace cc
