// Scenes the bench generates: large enough to measure, built in memory as validated scene
// models (so the POV-Ray exporter writes them too).
#pragma once

#include "engine/scene.h"

namespace cc {

// A UV-tessellated sphere of about `triangles` triangles (smooth normals) on a plane, lit by
// `lights` coloured point lights with shadows, Lambert + Phong, at width×height.
Scene make_bench_scene(int triangles, int lights, int width, int height);

}  // namespace cc
