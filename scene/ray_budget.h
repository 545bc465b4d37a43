// The cost bound of a render, computed from the scene before any ray is traced, so that a small
// scene file cannot ask for a render that never ends (docs/scene-format.md, "Cost bound").
//
// The estimate counts, per camera sample, the rays the scene's settings ask for:
//   S = Σ over lights of the shadow samples per shading point (1 for a point, spot or
//       directional light; n1·n2 for a grid area light; samples² for a rect_area light;
//       u_cells·v_cells·samples² for a light field) + 2·samples for an environment (one
//       direction per strategy);
//   local model:      L · (1 + S), L = max_trace_level when a material reflects or transmits,
//                     else 1 (one secondary ray per level);
//   path tracing:     samples · (bounces + 1) · (1 + S);
// times width · height · supersampling². A branching Whitted tree (a surface that reflects and
// transmits) and shadow rays through transparent surfaces are bounded while tracing instead:
// kMaxRaysPerCameraSample (engine/transparency.h).
#pragma once

#include <string>

#include "scene/scene.h"

namespace cc {

// A render the estimate puts above this many rays is refused: about 2 to 10 minutes of the
// engine on 2 cores (docs/performance.md gives its rays per second).
inline constexpr double kMaxEstimatedRays = 1.0e10;

struct RayEstimate {
    double per_shading_point = 0;  // S above
    double per_camera_sample = 0;
    double total = 0;
};

// `supersampling` is the per-axis rays per pixel the render uses (the scene's own, or render's
// --spp).
RayEstimate estimate_rays(const Scene& scene, int supersampling);

// Throws SceneError at /image (the file, the estimate and its largest factors) when the estimate
// is above kMaxEstimatedRays.
void require_within_ray_budget(const Scene& scene, int supersampling);

}  // namespace cc
