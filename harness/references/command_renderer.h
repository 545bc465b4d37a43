// A renderer under test that is another program: run as a command line once per scene, its
// output image taking the engine's place in a comparison.
//
// The command is a template with two placeholders, {scene} (the scene file's path) and {out}
// (where it must write a linear float image, EXR), and an optional third, {seed} (a positive
// integer: runs with distinct seeds are independent draws, for the statistical test of sampled
// references, harness/references/command_estimate.h), run through /bin/sh in a fresh work folder,
// confined as the reference renderers are (it can write only in that folder; HOME and TMPDIR
// point there; every process it starts ends with it), and killed after the timeout. {scene} is a
// copy, in the work folder, of the scene and of every file it names; the scene's folder, the
// references and the project are hidden from it (docs/testing-your-renderer.md, "What the
// renderer sees"). A program that is missing, crashes, hangs, or writes no readable image of the
// scene's size (a regular file at {out}) fails with its stderr: never a pass. A program that
// exits with status 3 declares it cannot render the scene (a feature it does not have), the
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
    // Folders the program must not see besides those render_with_command finds itself (the
    // scene's folder, the project around it): `check` and `report` name their references
    // folder here, and report its scenes folder.
    std::vector<std::filesystem::path> hidden = {};
    // Against a statistical reference, the runs with seeds 1..runs when the command has {seed}
    // (report and check --runs); one image otherwise.
    int runs = 8;
    bool seeded() const;
};

// The exit status by which a renderer under test declines a scene it cannot render.
inline constexpr int kExitNotSupported = 3;

// The renderer under test declined the scene; what() is its one-line reason.
struct RendererNotSupported : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws std::invalid_argument unless the template has both {scene} and {out}.
void validate_command_template(const std::string& command);

// `command` with each {scene}, {out} and {seed} replaced in one pass: a replacement is never
// scanned again, so a path holding "{out}" stays as it is.
std::string substitute_command(const std::string& command, const std::string& scene,
                               const std::string& out, const std::string& seed = "1");

// The folders a renderer under test must not see for `scene_file`: its folder, `also`, and the
// project around each of them, around crosscheck's current folder and around its executable (the
// nearest folder up with a .git entry, or with both scenes/ and references/; for a git checkout,
// every checkout of its repository and the repository itself).
std::vector<std::filesystem::path> folders_to_hide(const std::filesystem::path& scene_file,
                                                   const std::vector<std::filesystem::path>& also);

// The image `renderer` makes of the scene in `scene_file`, which must be width × height (the
// scene's image size), {seed} being `seed`. Throws RendererFailure, or RendererNotSupported.
Image render_with_command(const CommandRenderer& renderer, const std::filesystem::path& scene_file,
                          int width, int height, int seed = 1);

// Writes a scene model (an attribution variant) as the scene file DIR/NAME.variant-(index+1).json
// for a renderer under test, a material left with no term given a black diffuse.
std::filesystem::path write_variant_scene(const Scene& scene, const std::filesystem::path& dir,
                                          std::size_t index);

// The images `renderer` makes of scene models (error attribution's variants): each is written as
// a scene file (scene/scene_writer.h) and rendered in turn. Throws as render_with_command does.
std::vector<Image> render_scenes_with_command(const CommandRenderer& renderer,
                                              const std::vector<const Scene*>& scenes);

}  // namespace cc
