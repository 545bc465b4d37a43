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
    int width = 0;
    double missing_share = 0;  // of the global image's energy, the part local leaves out
    // The images as the page shows them, PNG data URIs: local, global, the committed Blender
    // reference ("" where there is none) and global − local as a heat map.
    std::string local_png, global_png, cycles_png, difference_png;
};

// The PNG data URI of the scene's committed Blender reference in `references`, "" where there
// is none.
std::string cycles_reference_png(const std::filesystem::path& references, const std::string& scene);

// One scene's entry: `global` is its engine render with the default options, `global_png` that
// image's PNG (png_data_uri) and `cycles_png` its Blender reference's ("" when none is
// committed), as the report's rows have them; the local image is rendered here.
LocalGlobal local_global_of(const Scene& scene, const Image& global, std::string global_png,
                            std::string cycles_png);

// The report's rows' entries by scene name: an entry for a scene with global_illumination, or
// nullopt for one without; either way the section neither loads nor renders that scene again.
using LocalGlobalMade = std::map<std::string, std::optional<LocalGlobal>>;

// The entries of every scene with global_illumination in `dir` (none: empty), in name order:
// those in `made` as they are, the others rendered (both images), showing progress on a terminal,
// with their Blender references read from `references`.
std::vector<LocalGlobal> render_local_global(const std::filesystem::path& dir,
                                             const std::filesystem::path& references = {},
                                             const LocalGlobalMade& made = {});

// The section's HTML (empty for no scenes).
std::string local_global_section_html(const std::vector<LocalGlobal>& rows);

}  // namespace cc
