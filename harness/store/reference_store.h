// References on disk: references/<renderer>/<scene>.exr (linear float) with its provenance both
// embedded in the EXR header (attribute "crosscheck:provenance") and in a readable sidecar
// references/<renderer>/<scene>.json. The image is renamed into place in one step, so the
// embedded provenance is always the image's own; the sidecar is written after it and, should
// the two ever disagree (a kill between the two renames), the embedded copy wins.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "image/image.h"

namespace cc {

struct Reference {
    Image image;
    nlohmann::json provenance;
};

struct ReferencePaths {
    std::filesystem::path image;
    std::filesystem::path sidecar;
};

ReferencePaths reference_paths(const std::filesystem::path& root, const std::string& renderer,
                               const std::string& scene_name);

// nullopt when no reference exists; throws std::runtime_error if one exists but is unreadable.
std::optional<Reference> read_reference(const ReferencePaths& paths);

// Reads only the provenance (embedded copy), or nullopt when there is no reference.
std::optional<nlohmann::json> read_provenance(const ReferencePaths& paths);

void write_reference(const ReferencePaths& paths, const Reference& reference);

// A reference as a renderer delivers it: the image with its provenance and, for a statistical
// reference (sampled lights), the per-pixel variance of its mean.
struct RenderedReference {
    Reference reference;
    std::optional<Image> variance;
};

// A reference, or why a renderer could not make it.
struct ReferenceOutcome {
    std::optional<RenderedReference> reference;
    std::string failure;  // when there is no reference
};

// references/<renderer>/<scene>.variance.exr beside the reference image.
std::filesystem::path variance_path(const ReferencePaths& paths);

// Writes the variance image (if any) and then the reference (atomically each; the reference's
// provenance names the variance image's hash, so a stale pair is detected on reading).
void write_rendered_reference(const ReferencePaths& paths, const RenderedReference& ref);

// The variance image of a statistical reference; throws if it is missing or does not match the
// hash recorded in the provenance.
Image read_variance(const ReferencePaths& paths, const nlohmann::json& provenance);

// Rewrites the sidecar from the embedded provenance if the two differ (after a kill between
// the two renames of write_reference). Returns true if it rewrote it.
bool repair_sidecar(const ReferencePaths& paths);

}  // namespace cc
