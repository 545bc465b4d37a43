// A generated bench scene as files, for --perf's process-to-process pair, which runs
// `crosscheck render` on a scene file: the JSON (scene/scene_writer.h) and, for each mesh, a
// binary glTF file beside it (scene/glb_mesh.h), which is read in milliseconds where an OBJ of
// 10⁶ triangles takes about a second. Only what the generated scenes hold is accepted (a
// perspective camera, point lights without falloff, ambient, diffuse and highlight materials,
// spheres, planes and meshes); anything else throws std::logic_error naming it.
#pragma once

#include <filesystem>

#include "scene/scene.h"

namespace cc {

// Writes `<dir>/<stem>.json` (and `<dir>/<stem>-<object>.glb` per mesh) and returns the JSON's
// path. Positions and normals are written as float32 values: the engine and POV-Ray use float
// positions, so the scene loaded back renders `scene`'s image to within float rounding of its
// normals.
std::filesystem::path write_bench_scene_file(const Scene& scene, const std::filesystem::path& dir,
                                             const std::string& stem);

}  // namespace cc
