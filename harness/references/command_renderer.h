// A renderer under test that is another program: run as a command line once per scene, its
// output image taking the engine's place in a comparison.
//
// The command is a template with two placeholders, {scene} (the scene file's path) and {out}
// (where it must write a linear float image, EXR), run through /bin/sh in a fresh work folder,
// confined as the reference renderers are (it can write only in that folder; HOME and TMPDIR
// point there), and killed after the timeout. A program that is missing, crashes, hangs, writes
// no readable image of the scene's size, or tries to write outside its folder (its stderr
// naming the refusal, "Read-only file system") fails with its stderr: never a pass. A program
// that exits with status 3 declares it cannot render the scene (a feature it does not have), the
// first line of its stderr saying why: not supported, which is not a failure.
#pragma once

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <vector>

#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct CommandRenderer {
    std::string command;  // e.g. "./myrenderer {scene} -o {out}"
    std::chrono::seconds timeout{300};
};

// The exit status by which a renderer under test declines a scene it cannot render.
inline constexpr int kExitNotSupported = 3;

// The renderer under test declined the scene; what() is its one-line reason.
struct RendererNotSupported : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws std::invalid_argument unless the template has both placeholders.
void validate_command_template(const std::string& command);

// The image `renderer` makes of the scene in `scene_file`, which must be width × height (the
// scene's image size). Throws RendererFailure, or RendererNotSupported.
Image render_with_command(const CommandRenderer& renderer, const std::filesystem::path& scene_file,
                          int width, int height);

// The images `renderer` makes of scene models (error attribution's variants): each is written as
// a scene file (scene/scene_writer.h) and rendered in turn. Throws as render_with_command does.
std::vector<Image> render_scenes_with_command(const CommandRenderer& renderer,
                                              const std::vector<const Scene*>& scenes);

}  // namespace cc
