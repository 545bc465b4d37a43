// The coverage matrix: for each feature of the scene format and each interacting pair
// (scene/scene_features.h), whether the loader accepts it (its probe scene, probe.h) and what
// validates it: the reference scenes of each renderer that use it (from the scene suites of the
// test registry and their committed references), the exact relations and closed forms the
// registry's claims name, or nothing. Where a renderer has no reference scene, its exporter's
// refusal of the probe says why.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "harness/coverage/registry.h"

namespace cc {

struct ReferenceScene {
    std::string scene;         // the file stem
    std::string test;          // the CTest name that compares it
    bool statistical = false;  // a z-test against a sampled reference, else per pixel
    std::string mark;          // the suite's mark, shown after the scene's name
};

struct CoverageRow {
    std::string id, title, section, why;  // why: for pairs, what the two share
    std::string loader_refusal;           // empty: the loader accepts the probe
    std::map<std::string, std::vector<ReferenceScene>> references;  // renderer → scenes
    std::map<std::string, std::string> exporter_refusals;           // renderer → message
    std::vector<Claim> claims;

    bool accepted() const { return loader_refusal.empty(); }
    bool referenced() const;
    // "reference", "exact relation", "closed form", "nothing", or "refused by the loader".
    std::string verdict() const;
};

struct CoverageMatrix {
    std::vector<std::string> renderers;  // reference_renderer_kinds() order
    std::vector<CoverageRow> features, pairs;
    TestRegistry registry;
    // What does not hold together: a registered test `ctest -N` does not list, a scene of a
    // suite without its committed reference. Each such validation is left out of the rows.
    std::vector<std::string> problems;

    // The rows the loader accepts that nothing validates.
    std::vector<const CoverageRow*> unvalidated() const;
};

struct CoverageInputs {
    std::filesystem::path source_dir;  // the repository: scenes, references, tests/coverage
    // The CTest names to hold the registry to; absent: every registered name is taken as given.
    std::optional<std::set<std::string>> ctest_names;
};

CoverageMatrix build_coverage_matrix(const CoverageInputs& inputs);

}  // namespace cc
