// One point of the bench's speed-against-accuracy charts, and a method the bench could not run
// on a scene (with the renderer's or exporter's own reason).
#pragma once

#include <string>

namespace cc {

struct BenchPoint {
    std::string scene;
    std::string method;     // "engine", "engine-tessellation", "povray" or "cycles"
    std::string config;     // e.g. "spp 4, robust on", "+AM1 +R3", "64 samples, box 1 px"
    std::string reference;  // what the error is measured against, e.g. "POV-Ray 8x8"
    int runs = 0;           // timed runs behind the median, min and max
    double median_seconds = 0, min_seconds = 0, max_seconds = 0;
    double rms_error = 0, max_error = 0;  // against the converged reference
    bool pareto = false;  // on the scene's front: no point faster and better (chart_error)
    std::string note;     // e.g. Blender's own frame time within the wall time
    // Cycles: Blender's own frame time (summed over the lights), beside median_seconds, which is
    // its whole process; 0 for the others.
    double frame_seconds = 0;
    // RMS error against the committed reference the scene's own test compares with, which the
    // tolerance judges (harness/bench/tolerance.h); negative when the scene has none.
    double scene_rms = -1;
    // The error the scene's chart plots: scene_rms when measured, else rms_error.
    double chart_error() const { return scene_rms >= 0 ? scene_rms : rms_error; }
    bool within_tolerance = false;  // meets the scene's own tolerance (harness/bench/tolerance.h)
    bool stated = false;            // the scene's settings as its file states them
};

struct BenchSkip {
    std::string scene;
    std::string method;  // "povray", "cycles", or "scene" when no reference could be made
    std::string reason;  // the exporter's refusal, or why the method was not run
};

}  // namespace cc
