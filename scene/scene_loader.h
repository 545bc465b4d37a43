// Reads a scene file (JSON, docs/scene-format.md) into the validated scene model.
// Every rejection names the file, the JSON path (RFC 6901 pointer), the value and what was
// expected; nothing is assumed for an absent key except "off".
#pragma once

#include <cstddef>
#include <filesystem>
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
};

Scene load_scene(const std::filesystem::path& file, const LoadOptions& options = {});

// Parses scene text; `file` is used for messages and to resolve relative mesh paths.
Scene parse_scene(std::string_view text, const std::filesystem::path& file,
                  const LoadOptions& options = {});

}  // namespace cc
