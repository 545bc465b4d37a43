// The sphere-tessellation sweep: the bench's tessellation scene with its sphere meshed at a
// series of UV levels, each rendered by the engine and measured against the analytic sphere's
// converged reference. Method "engine-tessellation".
#pragma once

#include <string>
#include <vector>

#include "harness/bench/point.h"
#include "image/image.h"

namespace cc {

class Progress;

struct TessellationSweep {
    std::vector<int> segments = {8, 16, 32, 64, 128, 256};  // around; half as many pole to pole
    std::vector<int> spp = {1, 8};  // 8×8: the tessellation error alone; 1×1: beside aliasing
    int runs = 5;
    int threads = 0;
};

// Points for make_tessellation_scene(segments, width, height), every level × spp, in that order.
std::vector<BenchPoint> tessellation_points(int width, int height, const Image& reference,
                                            const std::string& reference_label,
                                            const TessellationSweep& sweep, Progress& progress);

}  // namespace cc
