// Reads a scene file (JSON, docs/scene-format.md) into the validated scene model.
// Every rejection names the file, the JSON path (RFC 6901 pointer), the value and what was
// expected; nothing is assumed for an absent key except "off".
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/scene.h"
#include "scene/scene_error.h"

namespace cc {

struct LoadOptions {
    // Mesh files must lie inside the scene file's folder unless this is set.
    bool allow_paths_outside_scene_dir = false;
    // Meshes larger than this are rejected rather than exhausting memory.
    std::size_t max_triangles = std::size_t{1} << 24;
    // MERL tables the caller holds in memory, by the "file" a measured lobe names (as written):
    // such a lobe takes its table from here, and no file is read. A measured twin's tables
    // (harness/compare/measured_twin.h) are made by the engine and handed over as they are; the
    // inputs hash notes the name as provided, not the table's bytes.
    std::map<std::string, std::shared_ptr<const MerlTable>> merl_tables;
};

Scene load_scene(const std::filesystem::path& file, const LoadOptions& options = {});

// Parses scene text; `file` is used for messages and to resolve relative mesh paths.
Scene parse_scene(std::string_view text, const std::filesystem::path& file,
                  const LoadOptions& options = {});

}  // namespace cc
