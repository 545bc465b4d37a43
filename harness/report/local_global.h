// The report's "Local and global illumination" section: for each scene with global_illumination
// in a folder (the canonical suite), the engine's local image (the lecture's model: the same scene
// without global_illumination, direct light with shadows), its global image (path-traced), the
// Cycles reference where one is committed, and the difference global − local as a heat map, with
// its share of the global image's energy,
//   share = Σ_pixels Σ_c (global − local) / Σ_pixels Σ_c global,
// what local illumination misses: indirect light and colour bleeding.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct LocalGlobal {
    std::string scene;  // the file's stem
    std::string description;
    int bounces = 0;
    Image local, global;
    std::optional<Image> cycles;  // the committed Blender reference, if any
    double missing_share = 0;     // of the global image's energy, the part local leaves out
};

// Renders both images of every scene with global_illumination in `dir` (none: empty), showing
// progress on a terminal, and reads their Blender references from `references`. A global image
// in `rendered` (by scene name: the engine's render with its default options, as the report's
// rows make it) is taken as it is.
std::vector<LocalGlobal> render_local_global(const std::filesystem::path& dir,
                                             const std::filesystem::path& references = {},
                                             const std::map<std::string, Image>& rendered = {});

// The section's HTML (empty for no scenes).
std::string local_global_section_html(const std::vector<LocalGlobal>& rows);

}  // namespace cc
