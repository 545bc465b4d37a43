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

std::filesystem::path variance_path(const ReferencePaths& paths) {
    auto p = paths.image;
    p.replace_extension(".variance.exr");
    return p;
}

void write_rendered_reference(const ReferencePaths& paths, const RenderedReference& ref) {
    RenderedReference copy = ref;
    if (ref.variance) {
        std::filesystem::create_directories(paths.image.parent_path());
        const auto vp = variance_path(paths);
        write_image(*ref.variance, vp);
        copy.reference.provenance["variance_sha256"] = sha256_hex(read_file_bytes(vp));
    }
    write_reference(paths, copy.reference);
}

Image read_variance(const ReferencePaths& paths, const nlohmann::json& provenance) {
    const auto vp = variance_path(paths);
    std::string bytes;
    try {
        bytes = read_file_bytes(vp);
    } catch (const std::exception&) {
        throw std::runtime_error(vp.string() +
                                 ": the statistical reference's variance image is "
                                 "missing");
    }
    if (sha256_hex(bytes) != provenance.value("variance_sha256", "")) {
        throw std::runtime_error(vp.string() +
                                 ": variance image does not match its reference; regenerate");
    }
    return read_image(vp);
}

}  // namespace cc
