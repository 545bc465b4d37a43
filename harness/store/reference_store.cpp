#include "harness/store/reference_store.h"

#include <stdexcept>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "image/image_io.h"

namespace cc {

ReferencePaths reference_paths(const std::filesystem::path& root, const std::string& renderer,
                               const std::string& scene_name) {
    const auto dir = root / renderer;
    return {dir / (scene_name + ".exr"), dir / (scene_name + ".json")};
}

std::optional<nlohmann::json> read_provenance(const ReferencePaths& paths) {
    if (!std::filesystem::exists(paths.image)) return std::nullopt;
    ImageMetadata metadata;
    try {
        metadata = read_exr_metadata(paths.image);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("unreadable reference ") + e.what());
    }
    const std::string text = metadata["crosscheck:provenance"];
    if (text.empty()) {
        throw std::runtime_error(paths.image.string() + ": reference has no provenance");
    }
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(paths.image.string() + ": malformed provenance: " + e.what());
    }
}

std::optional<Reference> read_reference(const ReferencePaths& paths) {
    auto provenance = read_provenance(paths);
    if (!provenance) return std::nullopt;
    return Reference{read_image(paths.image), std::move(*provenance)};
}

void write_reference(const ReferencePaths& paths, const Reference& reference) {
    std::filesystem::create_directories(paths.image.parent_path());
    const std::string text = reference.provenance.dump(2) + "\n";
    write_image(reference.image, paths.image, {{"crosscheck:provenance", text}});
    write_text_file(paths.sidecar, text);
}

bool repair_sidecar(const ReferencePaths& paths) {
    const auto embedded = read_provenance(paths);
    if (!embedded) return false;
    const std::string text = embedded->dump(2) + "\n";
    std::string current;
    try {
        current = read_file_bytes(paths.sidecar);
    } catch (const std::exception&) {
    }
    if (current == text) return false;
    write_text_file(paths.sidecar, text);
    return true;
}

namespace {

// A statistical reference's companion images: references/<renderer>/<scene>.<kind>.exr, their
// hash in the provenance as "<kind>_sha256", and what they hold (for the error messages).
struct Companion {
    const char* kind;
    const char* what;
};
constexpr Companion kVariance{"variance", "variance image"};
constexpr Companion kFirstRun{"run1", "first-run image"};

std::filesystem::path companion_path(const ReferencePaths& paths, const Companion& c) {
    auto p = paths.image;
    p.replace_extension(std::string(".") + c.kind + ".exr");
    return p;
}

void write_companion(const ReferencePaths& paths, const Companion& c, const Image& image,
                     nlohmann::json& provenance) {
    std::filesystem::create_directories(paths.image.parent_path());
    const auto path = companion_path(paths, c);
    write_image(image, path);
    provenance[std::string(c.kind) + "_sha256"] = sha256_hex(read_file_bytes(path));
}

Image read_companion(const ReferencePaths& paths, const Companion& c,
                     const nlohmann::json& provenance) {
    const auto path = companion_path(paths, c);
    std::string bytes;
    try {
        bytes = read_file_bytes(path);
    } catch (const std::exception&) {
        throw std::runtime_error(path.string() + ": the statistical reference's " + c.what +
                                 " is missing; regenerate with crosscheck refs --force");
    }
    if (sha256_hex(bytes) != provenance.value(std::string(c.kind) + "_sha256", "")) {
        throw std::runtime_error(
            path.string() + ": " + c.what +
            " does not match its reference; regenerate with crosscheck refs --force");
    }
    return read_image(path);
}

}  // namespace

std::filesystem::path variance_path(const ReferencePaths& paths) {
    return companion_path(paths, kVariance);
}

void write_rendered_reference(const ReferencePaths& paths, const RenderedReference& ref) {
    Reference copy = ref.reference;
    if (ref.variance) write_companion(paths, kVariance, *ref.variance, copy.provenance);
    if (ref.first_run) write_companion(paths, kFirstRun, *ref.first_run, copy.provenance);
    write_reference(paths, copy);
}

Image read_variance(const ReferencePaths& paths, const nlohmann::json& provenance) {
    return read_companion(paths, kVariance, provenance);
}

Image read_first_run(const ReferencePaths& paths, const nlohmann::json& provenance) {
    return read_companion(paths, kFirstRun, provenance);
}

}  // namespace cc
