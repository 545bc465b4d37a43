#include "harness/references/command_renderer.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/regular_file.h"
#include "core/sha256.h"  // read_file_bytes

#include "harness/process/subprocess.h"
#include "harness/process/work_dir.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "image/image_io.h"
#include "scene/scene_writer.h"

namespace cc {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kScene = "{scene}";
constexpr std::string_view kOut = "{out}";
constexpr std::string_view kSeed = "{seed}";
// Of each output stream, what is kept: more than any message quotes (2000 characters).
constexpr std::size_t kOutputTail = 64 * 1024;

// The reason a renderer gives for declining a scene: its stderr's first non-empty line.
std::string first_line(const std::string& text) {
    std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start == std::string::npos) return "the renderer under test gave no reason";
    const std::size_t end = text.find_first_of("\r\n", start);
    return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// Every string member named "file" in the scene (mesh files, the environment map, MERL tables:
// scene/scene.h's paths), so that a path a later format adds is copied too.
void collect_files(nlohmann::json& j, std::vector<nlohmann::json*>& files) {
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (it.key() == "file" && it->is_string()) {
                files.push_back(&*it);
            } else {
                collect_files(*it, files);
            }
        }
    } else if (j.is_array()) {
        for (auto& e : j) collect_files(e, files);
    }
}

// A copy of the scene file and of every file it names in `dir`, where the program can read it
// with the rest hidden. A path inside the scene's folder keeps its place relative to the scene;
// another (absolute, as in a written variant, or leaving the folder) is copied to inputs/N/ and
// the copy's scene names it there.
struct SceneCopy {
    fs::path file;                 // the copied scene
    std::vector<fs::path> inputs;  // the files it names, where they were copied from
};

SceneCopy copy_scene(const fs::path& scene_file, const fs::path& dir) {
    SceneCopy result;
    const fs::path source = fs::absolute(scene_file);
    const fs::path scene_dir = source.parent_path();
    nlohmann::json scene;
    try {
        scene = nlohmann::json::parse(read_file_bytes(source));
    } catch (const std::exception& e) {
        throw RendererFailure("cannot copy the scene " + source.string() +
                              " for the renderer under test: " + e.what());
    }
    std::vector<nlohmann::json*> files;
    collect_files(scene, files);
    bool renamed = false;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const fs::path given = files[i]->get<std::string>();
        const fs::path normal = given.lexically_normal();
        fs::path to;
        if (!given.is_absolute() && !normal.empty() && *normal.begin() != "..") {
            to = dir / normal;
        } else {
            const fs::path rel = fs::path("inputs") / std::to_string(i) / given.filename();
            *files[i] = rel.generic_string();
            renamed = true;
            to = dir / rel;
        }
        const fs::path from = given.is_absolute() ? given : scene_dir / given;
        result.inputs.push_back(fs::absolute(from));
        std::error_code ec;
        fs::create_directories(to.parent_path(), ec);
        if (!ec) fs::copy_file(from, to, fs::copy_options::skip_existing, ec);
        if (ec) {
            throw RendererFailure("cannot copy " + from.string() + ", which the scene names, for " +
                                  "the renderer under test: " + ec.message());
        }
    }
    result.file = dir / source.filename();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (renamed) {
        write_text_file(result.file, scene.dump(2) + "\n");
    } else if (!ec) {
        fs::copy_file(source, result.file, ec);  // the bytes as they are
    }
    if (ec) {
        throw RendererFailure("cannot copy the scene " + source.string() +
                              " for the renderer under test: " + ec.message());
    }
    return result;
}

std::string read_first_line(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    return line;
}

// The nearest folder from `start` up that holds a project: a .git entry, or both scenes/ and
// references/ (a copy of the project without git).
std::optional<fs::path> project_root(const fs::path& start) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(start, ec), ec);
    if (ec) return std::nullopt;
    for (;; p = p.parent_path()) {
        // Each test with its own error code: is_directory sets it for a missing path.
        std::error_code a, b, c;
        if (fs::exists(p / ".git", a) ||
            (fs::is_directory(p / "scenes", b) && fs::is_directory(p / "references", c))) {
            return p;
        }
        if (p == p.root_path()) return std::nullopt;
    }
}

// A git checkout's repository (its common .git folder) and every checkout of it: another
// worktree holds the same references, and the repository their history.
void add_git_checkouts(const fs::path& root, std::vector<fs::path>& out) {
    fs::path git = root / ".git";
    // A worktree's .git is a file: "gitdir: <its folder in the repository>".
    if (std::error_code ec; fs::is_regular_file(git, ec)) {
        const std::string line = read_first_line(git);
        if (line.rfind("gitdir: ", 0) != 0) return;
        git = fs::path(line.substr(8));
        if (git.is_relative()) git = root / git;
        const std::string common = read_first_line(git / "commondir");
        if (!common.empty()) git = fs::path(common).is_relative() ? git / common : fs::path(common);
    }
    std::error_code ec;
    git = fs::weakly_canonical(git, ec);
    if (ec || !fs::is_directory(git, ec)) return;
    out.push_back(git);
    if (git.filename() == ".git") out.push_back(git.parent_path());  // the main checkout
    for (const auto& w : fs::directory_iterator(git / "worktrees", ec)) {
        const fs::path dot_git = read_first_line(w.path() / "gitdir");  // <worktree>/.git
        if (!dot_git.empty()) out.push_back(dot_git.parent_path());
    }
}

// The executables the command names (an absolute path, or a word found on PATH), visible even
// inside a hidden folder: the program under test, and a program a wrapper script is given. The
// words are split as the shell would split plain words and simple quotes.
std::vector<fs::path> named_executables(const std::string& command) {
    std::vector<fs::path> out;
    std::string word;
    char quote = 0;
    const auto flush = [&] {
        if (!word.empty() && word.find('{') == std::string::npos) {
            const bool path_like = word.find('/') != std::string::npos;
            if (!path_like || fs::path(word).is_absolute()) {
                if (const auto exe = find_executable(word)) {
                    std::error_code ec;
                    const fs::path real = fs::canonical(*exe, ec);
                    if (!ec) out.push_back(real);
                }
            }
        }
        word.clear();
    };
    for (const char c : command) {
        if (quote != 0) {
            if (c == quote) {
                quote = 0;
            } else {
                word += c;
            }
        } else if (c == '\'' || c == '"') {
            quote = c;
        } else if (std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '&' ||
                   c == '|' || c == '(' || c == ')') {
            flush();
        } else {
            word += c;
        }
    }
    flush();
    return out;
}

}  // namespace

void validate_command_template(const std::string& command) {
    if (command.find(kScene) == std::string::npos || command.find(kOut) == std::string::npos) {
        throw std::invalid_argument("got \"" + command +
                                    "\", expected a command with {scene} and {out} in it");
    }
}

bool CommandRenderer::seeded() const {
    return command.find(kSeed) != std::string::npos;
}

std::string substitute_command(const std::string& command, const std::string& scene,
                               const std::string& out, const std::string& seed) {
    std::string text;
    for (std::size_t at = 0; at < command.size();) {
        if (command.compare(at, kScene.size(), kScene) == 0) {
            text += scene;
            at += kScene.size();
        } else if (command.compare(at, kOut.size(), kOut) == 0) {
            text += out;
            at += kOut.size();
        } else if (command.compare(at, kSeed.size(), kSeed) == 0) {
            text += seed;
            at += kSeed.size();
        } else {
            text += command[at++];
        }
    }
    return text;
}

std::vector<fs::path> folders_to_hide(const fs::path& scene_file,
                                      const std::vector<fs::path>& also) {
    std::error_code ec;
    std::vector<fs::path> starts{fs::weakly_canonical(fs::absolute(scene_file)).parent_path()};
    starts.insert(starts.end(), also.begin(), also.end());
    starts.push_back(fs::current_path(ec));
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) starts.push_back(self.parent_path());
    std::vector<fs::path> hidden;
    for (const auto& s : starts) {
        if (s.empty()) continue;
        if (&s == &starts.front() || std::find(also.begin(), also.end(), s) != also.end()) {
            hidden.push_back(s);  // the scene's folder and the named ones, project or not
        }
        if (const auto root = project_root(s)) {
            hidden.push_back(*root);
            add_git_checkouts(*root, hidden);
        }
    }
    std::sort(hidden.begin(), hidden.end());
    hidden.erase(std::unique(hidden.begin(), hidden.end()), hidden.end());
    return hidden;
}

Image render_with_command(const CommandRenderer& renderer, const std::filesystem::path& scene_file,
                          int width, int height, int seed) {
    validate_command_template(renderer.command);
    const WorkDir dir("renderer-under-test");
    const auto out = dir.path() / "out.exr";
    const SceneCopy scene = copy_scene(scene_file, dir.path() / "scene");
    // Quoted for the shell: a path is one word whatever it holds.
    const std::string command =
        substitute_command(renderer.command, shell_quote({scene.file.string()}),
                           shell_quote({out.string()}), std::to_string(seed));
    ProcessSpec spec;
    spec.argv = {"/bin/sh", "-c", command};
    spec.working_directory = dir.path();
    spec.env = {{"HOME", dir.path().string()}, {"TMPDIR", dir.path().string()}};
    spec.writable_only_under = dir.path();
    std::vector<fs::path> also = renderer.hidden;
    // A written variant names its inputs in the project by absolute paths: their folders, and
    // the project around them, are hidden too.
    for (const auto& input : scene.inputs) also.push_back(input.parent_path());
    spec.hidden = folders_to_hide(scene_file, also);
    spec.visible = named_executables(renderer.command);
    spec.timeout = renderer.timeout;
    spec.output_tail_bytes = kOutputTail;
    const ProcessResult r = run_process(spec);
    if (r.outcome == ProcessResult::Outcome::kExited && r.exit_code == kExitNotSupported) {
        throw RendererNotSupported(first_line(r.stderr_text));
    }
    if (!r.ok()) {
        std::string why = "the renderer under test " + r.outcome_text();
        // Evidence of a refused write, from a program that failed: where it may write.
        if (r.stderr_text.find(std::strerror(EROFS)) != std::string::npos) {
            why +=
                " (it may write only in its work folder, where {out} is: every other file "
                "system is read-only for it)";
        }
        throw RendererFailure(why + r.stderr_tail());
    }
    std::error_code ec;
    const auto type = fs::symlink_status(out, ec).type();
    if (type == fs::file_type::not_found || type == fs::file_type::none) {
        throw RendererFailure(
            "the renderer under test exited successfully but wrote no image at {out}" +
            r.stderr_tail());
    }
    // Not followed: a link could name a file the program cannot read itself (a reference).
    if (type != fs::file_type::regular) {
        throw RendererFailure("the renderer under test wrote " + file_kind_name(type) +
                              " at {out} (" + out.string() + "), expected a regular file" +
                              r.stderr_tail());
    }
    // Its size is checked on the header, before any pixel is decoded (image/image_limits.h).
    try {
        return read_image(out, ImageLimits::exactly(width, height));
    } catch (const ImageSizeMismatch& e) {
        throw RendererFailure("the renderer under test wrote a " + std::to_string(e.width) + "x" +
                              std::to_string(e.height) + " image; the scene's image is " +
                              std::to_string(width) + "x" + std::to_string(height) +
                              r.stderr_tail());
    } catch (const std::exception& e) {
        throw RendererFailure(std::string("the renderer under test wrote an unreadable image: ") +
                              e.what() + r.stderr_tail());
    }
}

std::filesystem::path write_variant_scene(const Scene& scene, const std::filesystem::path& dir,
                                          std::size_t index) {
    Scene s = scene;
    // A variant's material may keep no term; the format wants one, and a black diffuse adds
    // nothing.
    for (Material& m : s.materials) {
        if (!m.ambient && !m.diffuse && !m.highlight && !m.glossy && !m.mirror && !m.measured) {
            m.diffuse = Rgb{0, 0, 0};
        }
    }
    const auto file =
        dir / (s.source.stem().string() + ".variant-" + std::to_string(index + 1) + ".json");
    write_scene(s, file);
    return file;
}

std::vector<Image> render_scenes_with_command(const CommandRenderer& renderer,
                                              const std::vector<const Scene*>& scenes) {
    const WorkDir dir("renderer-under-test-scenes");
    std::vector<Image> images;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const auto file = write_variant_scene(*scenes[i], dir.path(), i);
        images.push_back(
            render_with_command(renderer, file, scenes[i]->image.width, scenes[i]->image.height));
    }
    return images;
}

}  // namespace cc
