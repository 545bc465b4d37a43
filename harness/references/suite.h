// The canonical scene suite: scene files in a folder, named by their file stem.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace cc {

// Every *.json directly in `dir`, sorted by name.
std::vector<std::filesystem::path> list_scenes(const std::filesystem::path& dir);

// The scene in `file`, loaded and validated, and checked against the renderers it names in
// meta.references: one that cannot reproduce it exactly is a SceneError at
// /meta/references/<i> naming the feature.
Scene load_suite_scene(const std::filesystem::path& file);

inline std::string scene_name(const std::filesystem::path& file) {
    return file.stem().string();
}

}  // namespace cc
