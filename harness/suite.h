// The canonical scene suite: scene files in a folder, named by their file stem.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cc {

// Every *.json directly in `dir`, sorted by name.
std::vector<std::filesystem::path> list_scenes(const std::filesystem::path& dir);

inline std::string scene_name(const std::filesystem::path& file) {
    return file.stem().string();
}

}  // namespace cc
