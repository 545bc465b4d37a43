// A canonical scene's committed statistical Blender reference (its mean and the variance of that
// mean), as `crosscheck check` reads them, for the statistical tests of this folder.
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/sha256.h"
#include "harness/compare/statistical.h"
#include "harness/store/reference_store.h"
#include "image/image.h"
#include "scene/scene_loader.h"

namespace cc {

struct CommittedStatisticalReference {
    Reference reference;
    Image variance;
};

inline CommittedStatisticalReference committed_blender_reference(const std::string& scene) {
    const ReferencePaths paths = reference_paths(
        std::filesystem::path(CROSSCHECK_SOURCE_DIR) / "references", "blender", scene);
    CommittedStatisticalReference out;
    out.reference = *read_reference(paths);
    out.variance = read_variance(paths, out.reference.provenance);
    return out;
}

// The first seed of stability set k: sets of kEngineSeeds consecutive seeds from 1, disjoint.
inline unsigned seed_set_start(unsigned k) {
    return 1 + kEngineSeeds * k;
}

// The scene file with `edit` applied to its JSON, the engine's kEngineSeeds-seed estimate, z-tested
// against `reference` as `crosscheck check` tests it; the summary is printed, for the docs'
// figures.
inline ZTestResult z_test_edited(const std::filesystem::path& scene_file,
                                 const CommittedStatisticalReference& reference,
                                 const std::function<void(nlohmann::json&)>& edit,
                                 const char* label) {
    nlohmann::json j = nlohmann::json::parse(read_file_bytes(scene_file));
    edit(j);
    const MeanVariance m = seeded_engine_estimate(parse_scene(j.dump(), scene_file));
    const ZTestResult r = z_test(m.mean, m.variance, reference.reference.image, reference.variance);
    std::printf("%s: %s\n", label, r.summary().c_str());
    return r;
}

}  // namespace cc
