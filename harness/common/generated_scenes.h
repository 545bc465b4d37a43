// Scenes the bench generates: large enough to measure, built in memory as validated scene
// models (so the POV-Ray exporter writes them too).
#pragma once

#include <vector>

#include "scene/scene.h"

namespace cc {

// A UV-tessellated sphere of about `triangles` triangles (smooth normals) on a plane, lit by
// `lights` coloured point lights with shadows, Lambert + Phong, at width×height.
Scene make_bench_scene(int triangles, int lights, int width, int height);

// The tessellation bench scene "tessellated-sphere": a unit sphere on a plane under one point
// light with shadows, Lambert + Phong, at width×height. segments 0: the analytic sphere (the
// closed form); else uv_sphere(segments) with smooth normals, the same surface meshed.
inline constexpr const char* kTessellationSceneName = "tessellated-sphere";
Scene make_tessellation_scene(int segments, int width, int height);

// The stages of a scene's share of bare Embree (bench --perf): the scene without its lights
// (camera rays, their hits and the ambient term), then with its lights but no shadow rays (their
// arrivals and shading, no ray more). Each is a scene, not an engine switch: the engine computes
// only what a scene has. Named for the bench's rows.
struct StageScene {
    const char* what;
    Scene scene;
};
std::vector<StageScene> share_stage_scenes(const Scene& scene);

// A unit UV sphere around `center`, nu segments around and nu/2 along the `pole` axis (e1, pole,
// e2 orthonormal), with exact per-vertex normals: 2·nu·(nu/2 − 1) triangles.
TriangleMesh uv_sphere(int nu, const Vec3& center, const Vec3& e1, const Vec3& pole,
                       const Vec3& e2);

}  // namespace cc
