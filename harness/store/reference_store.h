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
// reference (sampled lights), the per-pixel variance of its mean and the image of its first
// seeded run alone. A renderer that is deterministic per seed reproduces that run exactly, so a
// drift check re-renders only it (a fraction of the reference's cost).
struct RenderedReference {
    Reference reference;
    std::optional<Image> variance;
    std::optional<Image> first_run;
};

// A reference, or why a renderer could not make it.
struct ReferenceOutcome {
    std::optional<RenderedReference> reference;
    std::string failure;  // when there is no reference
};

// references/<renderer>/<scene>.variance.exr beside the reference image (and <scene>.run1.exr,
// the first-run image).
std::filesystem::path variance_path(const ReferencePaths& paths);

// Writes the variance and first-run images (if any) and then the reference (atomically each;
// the reference's provenance names each companion image's hash, so a stale set is detected on
// reading).
void write_rendered_reference(const ReferencePaths& paths, const RenderedReference& ref);

// The variance image and the first-run image of a statistical reference; each throws if the
// image is missing or does not match the hash recorded in the provenance.
Image read_variance(const ReferencePaths& paths, const nlohmann::json& provenance);
Image read_first_run(const ReferencePaths& paths, const nlohmann::json& provenance);

// Rewrites the sidecar from the embedded provenance if the two differ (after a kill between
// the two renames of write_reference). Returns true if it rewrote it.
bool repair_sidecar(const ReferencePaths& paths);

}  // namespace cc
