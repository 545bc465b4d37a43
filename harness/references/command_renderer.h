// A renderer under test that is another program: run as a command line once per scene, its
// output image taking the engine's place in a comparison.
//
// The command is a template with two placeholders, {scene} (the scene file's path) and {out}
// (where it must write a linear float image, EXR), run through /bin/sh in a fresh work folder,
// confined as the reference renderers are (it can write only in that folder; HOME and TMPDIR
// point there), and killed after the timeout. A program that is missing, crashes, hangs, or
// writes no readable image fails with its stderr: never a pass.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "engine/image.h"

namespace cc {

struct CommandRenderer {
    std::string command;  // e.g. "./myrenderer {scene} -o {out}"
    std::chrono::seconds timeout{300};
};

// Throws std::invalid_argument unless the template has both placeholders.
void validate_command_template(const std::string& command);

// The image `renderer` makes of the scene in `scene_file`. Throws RendererFailure.
Image render_with_command(const CommandRenderer& renderer, const std::filesystem::path& scene_file);

}  // namespace cc
