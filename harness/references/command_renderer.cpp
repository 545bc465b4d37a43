#include "harness/references/command_renderer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "image/image_io.h"
#include "scene/scene_writer.h"

namespace cc {
namespace {

constexpr std::string_view kScene = "{scene}";
constexpr std::string_view kOut = "{out}";

void replace_all(std::string& text, std::string_view what, const std::string& with) {
    for (auto at = text.find(what); at != std::string::npos;
         at = text.find(what, at + with.size())) {
        text.replace(at, what.size(), with);
    }
}

// A failure's stderr, for a program that exited successfully.
std::string stderr_part(const ProcessResult& r) {
    return r.stderr_text.empty() ? "" : "; stderr:\n" + r.stderr_text;
}

// The reason a renderer gives for declining a scene: its stderr's first non-empty line.
std::string first_line(const std::string& text) {
    std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start == std::string::npos) return "the renderer under test gave no reason";
    const std::size_t end = text.find_first_of("\r\n", start);
    return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace

void validate_command_template(const std::string& command) {
    if (command.find(kScene) == std::string::npos || command.find(kOut) == std::string::npos) {
        throw std::invalid_argument("got \"" + command +
                                    "\", expected a command with {scene} and {out} in it");
    }
}

Image render_with_command(const CommandRenderer& renderer, const std::filesystem::path& scene_file,
                          int width, int height) {
    validate_command_template(renderer.command);
    const WorkDir dir("renderer-under-test");
    const auto out = dir.path() / "out.exr";
    std::string command = renderer.command;
    // Quoted for the shell: a path is one word whatever it holds.
    replace_all(command, kScene, shell_quote({std::filesystem::absolute(scene_file).string()}));
    replace_all(command, kOut, shell_quote({out.string()}));
    ProcessSpec spec;
    spec.argv = {"/bin/sh", "-c", command};
    spec.working_directory = dir.path();
    spec.env = {{"HOME", dir.path().string()}, {"TMPDIR", dir.path().string()}};
    spec.writable_only_under = dir.path();
    spec.timeout = renderer.timeout;
    const ProcessResult r = run_process(spec);
    // Outside its folder every file system is mounted read-only for it: a write there fails with
    // EROFS, which a program that goes on regardless still names on stderr.
    if (r.stderr_text.find(std::strerror(EROFS)) != std::string::npos) {
        throw RendererFailure(
            "the renderer under test tried to write outside its work folder (refused); it " +
            r.describe());
    }
    if (r.outcome == ProcessResult::Outcome::kExited && r.exit_code == kExitNotSupported) {
        throw RendererNotSupported(first_line(r.stderr_text));
    }
    if (!r.ok()) throw RendererFailure("the renderer under test " + r.describe());
    if (!std::filesystem::exists(out)) {
        throw RendererFailure(
            "the renderer under test exited successfully but wrote no image at {out}" +
            stderr_part(r));
    }
    Image image;
    try {
        image = read_image(out, ImageLimits::at_most_pixels_of(width, height));
    } catch (const std::exception& e) {
        throw RendererFailure(std::string("the renderer under test wrote an unreadable image: ") +
                              e.what() + stderr_part(r));
    }
    if (image.width != width || image.height != height) {
        throw RendererFailure("the renderer under test wrote a " + std::to_string(image.width) +
                              "x" + std::to_string(image.height) + " image; the scene's image is " +
                              std::to_string(width) + "x" + std::to_string(height) +
                              stderr_part(r));
    }
    return image;
}

std::vector<Image> render_scenes_with_command(const CommandRenderer& renderer,
                                              const std::vector<const Scene*>& scenes) {
    const WorkDir dir("renderer-under-test-scenes");
    std::vector<Image> images;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        Scene s = *scenes[i];
        // A variant's material may keep no term; the format wants one, and a black diffuse
        // adds nothing.
        for (Material& m : s.materials) {
            if (!m.ambient && !m.diffuse && !m.highlight && !m.glossy && !m.mirror && !m.measured) {
                m.diffuse = Rgb{0, 0, 0};
            }
        }
        const auto file =
            dir.path() / (s.source.stem().string() + ".variant-" + std::to_string(i + 1) + ".json");
        write_scene(s, file);
        images.push_back(render_with_command(renderer, file, s.image.width, s.image.height));
    }
    return images;
}

}  // namespace cc
