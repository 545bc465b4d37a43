#include "harness/references/command_renderer.h"

#include <stdexcept>

#include "engine/image_io.h"
#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "harness/references/povray_renderer.h"  // RendererFailure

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

}  // namespace

void validate_command_template(const std::string& command) {
    if (command.find(kScene) == std::string::npos || command.find(kOut) == std::string::npos) {
        throw std::invalid_argument("got \"" + command +
                                    "\", expected a command with {scene} and {out} in it");
    }
}

Image render_with_command(const CommandRenderer& renderer,
                          const std::filesystem::path& scene_file) {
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
    if (!r.ok()) throw RendererFailure("the renderer under test " + r.describe());
    if (!std::filesystem::exists(out)) {
        throw RendererFailure(
            "the renderer under test exited successfully but wrote no image at "
            "{out}; stderr:\n" +
            r.stderr_text);
    }
    try {
        return read_image(out);
    } catch (const std::exception& e) {
        throw RendererFailure(std::string("the renderer under test wrote an unreadable image: ") +
                              e.what());
    }
}

}  // namespace cc
