// Whole process against whole process (bench --perf): `crosscheck render SCENE -o OUT.exr`
// against `povray` on the exported scene writing its 16-bit PNG, each a fresh process started the
// same way (a fresh work folder, HOME there, writes confined to it), in alternated pairs.
#pragma once

#include <filesystem>
#include <string>

#include "harness/bench/measure.h"
#include "harness/references/povray_renderer.h"

namespace cc {

struct ProcessPair {
    Timing engine, povray, ratio;  // seconds per process; ratio: POV-Ray / engine, per pair
    int pairs = 0;
    double max_error = 0;  // the engine's EXR against POV-Ray's image
    std::string engine_command, povray_command;
};

// `scene_file` rendered by `crosscheck` (the executable) and by POV-Ray at the scene's own size,
// `runs` pairs after one untimed pair, each pair POV-Ray then the engine.
ProcessPair process_to_process(const std::filesystem::path& crosscheck,
                               const std::filesystem::path& scene_file, const PovrayOptions& po,
                               int threads, int runs);

}  // namespace cc
