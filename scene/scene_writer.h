// Writes the scene model back as a scene file (docs/scene-format.md): the inverse of
// scene_loader.h. Loading what it writes gives the same model: every field is written, numbers
// in their shortest exact form, world-space geometry with no transforms, meshes inline, an
// environment's map and a measured table by their absolute paths (a written scene lives in another
// folder: load it with LoadOptions::allow_paths_outside_scene_dir).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/scene.h"

namespace cc {

// The scene file's JSON document, for a caller that changes it before writing (the bench writes
// its meshes as OBJ files beside it).
nlohmann::json scene_json(const Scene& scene);

std::string write_scene_text(const Scene& scene);

// Writes atomically (core/atomic_file.h).
void write_scene(const Scene& scene, const std::filesystem::path& file);

}  // namespace cc
