// A canonical scene's committed statistical Blender reference (its mean and the variance of that
// mean), as `crosscheck check` reads them, for the statistical tests of this folder.
#pragma once

#include <filesystem>
#include <string>

#include "harness/store/reference_store.h"
#include "image/image.h"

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

}  // namespace cc
