// A renderer under test run as a command (harness/references/command_renderer.h): its image is read
// back; a crash, a hang, no image, an unreadable one or one of the wrong size is a RendererFailure
// with its stderr; exit status 3 declines the scene (not supported); it can write only inside its
// own work folder.
#include "harness/references/command_renderer.h"
#include "harness/references/reference_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/integrator.h"
#include "harness/attribution/attribution.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "image/image_io.h"
#include "process_watch.h"
#include "scene/scene_loader.h"
#include "temp_dir.h"

namespace cc {
namespace {

const std::filesystem::path kSource = CROSSCHECK_SOURCE_DIR;
const std::filesystem::path kScene = kSource / "scenes" / "lambert-point.json";
const std::string kReference = (kSource / "references" / "povray" / "lambert-point.exr").string();

// lambert-point's image size.
constexpr int kWidth = 160, kHeight = 120;

// The committed reference, copied outside the repository: the program under test cannot read
// the repository (it is hidden from it), but can read this copy, as any file elsewhere.
class ReferenceCopy {
  public:
    ReferenceCopy() { std::filesystem::copy_file(kReference, path()); }
    std::string path() const { return (dir_.path() / "known.exr").string(); }
    std::string path(const std::string& name) const {
        const auto to = dir_.path() / name;
        if (!std::filesystem::exists(to)) {
            std::filesystem::copy_file(kSource / "references" / "povray" / name, to);
        }
        return to.string();
    }

  private:
    test::TempDir dir_;
};

bool same_pixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

Image render(const std::string& command, int timeout = 30) {
    return render_with_command({command, std::chrono::seconds(timeout)}, kScene, kWidth, kHeight);
}

std::string failure_of(const std::string& command, int timeout = 30) {
    try {
        render(command, timeout);
    } catch (const RendererFailure& e) {
        return e.what();
    }
    return "no failure";
}

TEST(CommandRenderer, ItsImageIsReadBack) {
    // A "renderer" that checks it was given the scene, then copies a known image to {out}.
    const ReferenceCopy known;
    const Image image = render("test -f {scene} && cp '" + known.path() + "' {out}");
    EXPECT_TRUE(same_pixels(image, read_image(kReference)));
}

TEST(CommandRenderer, FailuresAreReportedWithStderr) {
    EXPECT_NE(failure_of("echo 'bad scene' >&2; kill -SEGV $$ # {scene} {out}")
                  .find("killed by signal 11"),
              std::string::npos);
    EXPECT_NE(failure_of("echo 'bad scene' >&2; exit 4 # {scene} {out}").find("bad scene"),
              std::string::npos);
    EXPECT_NE(failure_of("sleep 30 # {scene} {out}", 1).find("timed out"), std::string::npos);
    EXPECT_NE(failure_of("true {scene} {out}").find("wrote no image"), std::string::npos);
    EXPECT_NE(failure_of("echo garbage > {out} # {scene}").find("unreadable image"),
              std::string::npos);
    EXPECT_NE(failure_of("no-such-renderer {scene} {out}").find("not found"), std::string::npos);
}

TEST(CommandRenderer, AnImageOfTheWrongSizeFails) {
    const ReferenceCopy known;
    const std::string other = known.path("phong-ramp.exr");
    EXPECT_NE(failure_of("echo 'odd size' >&2; cp '" + other + "' {out} # {scene}")
                  .find("wrote a 200x80 image; the scene's image is 160x120; stderr:\nodd size"),
              std::string::npos);
}

TEST(CommandRenderer, ExitStatus3DeclinesTheSceneWithItsReason) {
    try {
        render("printf '\\nno spot lights here\\nmore detail\\n' >&2; exit 3 # {scene} {out}");
        ADD_FAILURE() << "no exception";
    } catch (const RendererNotSupported& e) {
        EXPECT_STREQ(e.what(), "no spot lights here");
    }
    EXPECT_THROW(render("exit 3 # {scene} {out}"), RendererNotSupported);
    // Any other status, and a crash, are failures.
    EXPECT_THROW(render("exit 2 # {scene} {out}"), RendererFailure);
}

TEST(CommandRenderer, WritesOutsideItsFolderAreRefused) {
    const ReferenceCopy known;
    const auto outside = std::filesystem::temp_directory_path() / "crosscheck-command-escape";
    std::filesystem::remove(outside);
    const std::string copy = "cp '" + known.path() + "' {out} # {scene}";
    // A program that fails on the refusal is told where it may write, with its stderr.
    const std::string failure = failure_of("touch '" + outside.string() + "' && " + copy);
    EXPECT_NE(failure.find("exited with status 1 (it may write only in its work folder"),
              std::string::npos)
        << failure;
    EXPECT_NE(failure.find("Read-only file system"), std::string::npos) << failure;
    EXPECT_FALSE(std::filesystem::exists(outside));
    // One that goes on after the refusal and writes a correct image is judged on its image:
    // nothing it wrote reached outside.
    EXPECT_TRUE(
        same_pixels(render("touch '" + outside.string() + "'; " + copy), read_image(kReference)));
    EXPECT_FALSE(std::filesystem::exists(outside));
}

TEST(CommandRenderer, TheWordsReadOnlyFileSystemAreNoEvidence) {
    const ReferenceCopy known;
    // Exits 0 with a correct image, having printed the words itself: a pass.
    EXPECT_TRUE(same_pixels(render("echo 'warning: Read-only file system' >&2; cp '" +
                                   known.path() + "' {out} # {scene}"),
                            read_image(kReference)));
    // Fails for another reason: the failure, without the hint about its work folder.
    const std::string failure =
        failure_of("echo 'Read-only file system' >&2; exit 4 # {scene} {out}");
    EXPECT_NE(failure.find("exited with status 4"), std::string::npos) << failure;
}

TEST(CommandRenderer, TheCommittedReferencesCannotBeRead) {
    // By their absolute path, through a symbolic link left at {out} for crosscheck to follow,
    // and through git.
    const std::string copied = failure_of("cp '" + kReference + "' {out} # {scene}");
    EXPECT_NE(copied.find("exited with status 1"), std::string::npos) << copied;
    EXPECT_NE(copied.find("No such file or directory"), std::string::npos) << copied;
    EXPECT_NE(
        failure_of("cp '" + kReference + "' {out}; : {scene}").find("wrote no image at {out}"),
        std::string::npos);
    EXPECT_NE(failure_of("cat '" + kReference + "' > {out} # {scene}").find("exited with status 1"),
              std::string::npos);
    EXPECT_NE(failure_of("ln -s '" + kReference + "' {out} # {scene}")
                  .find("wrote a symbolic link at {out}"),
              std::string::npos);
    EXPECT_NE(failure_of("git -C '" + kSource.string() +
                         "' show HEAD:references/povray/lambert-point.exr > {out} # {scene}")
                  .find("exited with status"),
              std::string::npos);
    // Nor the scene's folder, the project, or anything in it but the programs the command names.
    const std::string listing =
        failure_of("ls -A '" + kSource.string() + "' '" + kScene.parent_path().string() +
                   "' >&2; exit 4 # {scene} {out}");
    EXPECT_EQ(listing.find("lambert-point.json"), std::string::npos) << listing;
    EXPECT_EQ(listing.find("CMakeLists.txt"), std::string::npos) << listing;
}

// The project is found from the scene: a git worktree's folder, its repository and the
// repository's main checkout (which hold the same references).
TEST(CommandRenderer, TheProjectAroundTheSceneIsHiddenWithEveryCheckout) {
    const test::TempDir dir;
    const auto main = std::filesystem::canonical(dir.path()) / "main";
    const auto wt = std::filesystem::canonical(dir.path()) / "wt";
    std::filesystem::create_directories(main / ".git" / "worktrees" / "wt");
    std::filesystem::create_directories(wt / "scenes" / "sub");
    std::ofstream(wt / ".git") << "gitdir: " << (main / ".git" / "worktrees" / "wt").string()
                               << "\n";
    std::ofstream(main / ".git" / "worktrees" / "wt" / "commondir") << "../..\n";
    std::ofstream(main / ".git" / "worktrees" / "wt" / "gitdir") << (wt / ".git").string() << "\n";
    std::ofstream(wt / "scenes" / "sub" / "s.json") << "{}";
    const auto hidden = folders_to_hide(wt / "scenes" / "sub" / "s.json", {});
    for (const auto& want : {wt / "scenes" / "sub", wt, main, main / ".git"}) {
        EXPECT_NE(std::find(hidden.begin(), hidden.end(), want), hidden.end()) << want;
    }
}

// The engine as the command renders a scene with a mesh file (copied beside the scene's copy)
// exactly as in process: the binary, inside the hidden project, stays runnable because the
// command names it.
TEST(CommandRenderer, TheEngineRendersASceneWithAMeshFile) {
    const std::filesystem::path scene_file = kSource / "scenes" / "smooth-mesh.json";
    const Scene scene = load_scene(scene_file);
    const Image image = render_with_command(
        {std::string(CROSSCHECK_BINARY) + " render {scene} -o {out}", std::chrono::seconds(60)},
        scene_file, scene.image.width, scene.image.height);
    EXPECT_TRUE(same_pixels(image, cc::render(scene)));
}

// Every process the command starts ends with it, one detached with setsid included: when it
// exits, crashes or times out. The test finds the process by a marker in its command line.
TEST(CommandRenderer, EveryProcessItStartsEndsWithIt) {
    const ReferenceCopy known;
    for (const std::string& then : {"cp '" + known.path() + "' {out}", std::string("kill -SEGV $$"),
                                    std::string("sleep 60")}) {
        const test::TempDir scratch;
        const std::string marker = test::unique_marker("renderer-orphan");
        test::MarkedProcessWatch watch(marker, scratch.path() / "seen");
        const std::string command = "setsid sh -c \"sleep 60; : \"" +
                                    test::split_shell_word(marker) + " & while [ ! -e '" +
                                    (scratch.path() / "seen").string() +
                                    "' ]; do sleep 0.02; done; " + then + " # {scene} {out}";
        std::string failure = "none";
        try {
            render(command, then == "sleep 60" ? 2 : 30);
        } catch (const RendererFailure& e) {
            failure = e.what();
        }
        const bool gone_at_return = watch.pid() > 0 && test::process_gone(watch.pid());
        watch.stop();
        ASSERT_GT(watch.pid(), 0) << then << ": the setsid process was never seen; " << failure;
        EXPECT_TRUE(gone_at_return) << then << ": " << watch.pid() << " outlived the renderer";
        if (then == "sleep 60") {
            EXPECT_NE(failure.find("timed out"), std::string::npos);
        }
        if (then == "kill -SEGV $$") {
            EXPECT_NE(failure.find("signal 11"), std::string::npos);
        }
        if (then.rfind("cp ", 0) == 0) {
            EXPECT_EQ(failure, "none");
        }
    }
}

// {out} is read only when it is a regular file: a FIFO (which would block the read), a folder,
// a device behind a symbolic link fail at once, named.
TEST(CommandRenderer, AnOutputThatIsNotARegularFileFails) {
    for (const auto& [command, kind] :
         {std::pair<std::string, std::string>{"mkfifo {out} # {scene}", "a FIFO"},
          {"mkdir {out} # {scene}", "a directory"},
          {"ln -s /dev/zero {out} # {scene}", "a symbolic link"}}) {
        const auto start = std::chrono::steady_clock::now();
        const std::string failure = failure_of(command, 5);
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << command;
        EXPECT_NE(failure.find("wrote " + kind + " at {out} ("), std::string::npos) << failure;
        EXPECT_NE(failure.find("out.exr), expected a regular file"), std::string::npos) << failure;
    }
}

// The template is substituted in one pass: a scene path holding "{out}" or "{scene}" reaches
// the program as it is.
TEST(CommandRenderer, PlaceholdersInTheScenePathAreNotSubstitutedAgain) {
    EXPECT_EQ(substitute_command("r {scene} -o {out}", "/a{out}b/{scene}.json", "/o/{scene}"),
              "r /a{out}b/{scene}.json -o /o/{scene}");
    const test::TempDir dir;
    const auto folder = dir.path() / "a{out}b";
    std::filesystem::create_directories(folder);
    const auto scene = folder / "x{scene}y{out}.json";
    std::filesystem::copy_file(kScene, scene);
    const ReferenceCopy known;
    // The program compares the name it is given with the one spelled without braces ({ is
    // \173, } is \175), so that the template holds no placeholder but its own two.
    const std::string want = "$(printf 'x\\173scene\\175y\\173out\\175.json')";
    const Image image = render_with_command({"test -f {scene} && [ \"$(basename {scene})\" = \"" +
                                                 want + "\" ] && cp '" + known.path() + "' {out}",
                                             std::chrono::seconds(30)},
                                            scene, kWidth, kHeight);
    EXPECT_TRUE(same_pixels(image, read_image(kReference)));
}

// The engine run as the command on the attribution variants, written as scene files, renders
// exactly what it renders of the models in process: no part carries any difference. The scenes
// between them have ambient, background, mirrors, highlights, several lights and an environment
// map (which a variant names by its absolute path in the project: the program reads the copy
// beside its scene).
TEST(CommandRenderer, WrittenVariantScenesRenderAsTheirModels) {
    const CommandRenderer engine{std::string(CROSSCHECK_BINARY) + " render {scene} -o {out}"};
    for (const char* name :
         {"complete-colored", "mirror-recursion", "orthographic-nonsquare", "env-lambert-forest"}) {
        const Scene scene = load_scene(kSource / "scenes" / (std::string(name) + ".json"));
        std::size_t runs = 0;
        const auto tested = [&](const std::vector<const Scene*>& variants) {
            runs += variants.size();
            return render_scenes_with_command(engine, variants);
        };
        const auto in_process = [](const std::vector<const Scene*>& variants) {
            std::vector<Image> images;
            for (const Scene* v : variants) images.push_back(cc::render(*v));
            return images;
        };
        const Attribution a = attribute(scene, tested, in_process, 0);
        EXPECT_EQ(runs, attribution_runs(scene)) << name;
        EXPECT_FALSE(a.by_term.empty()) << name;
        for (const auto* shares : {&a.by_term, &a.by_light, &a.shadows}) {
            for (const Share& s : *shares) EXPECT_EQ(s.max_error, 0) << name << ": " << s.part;
        }
    }
}

// The runs attribution asks of a renderer under test are bounded by the scene: at most twice its
// lights + 10, for every canonical scene. complete-colored's shadow toggles are lights without
// shadows in a scene with highlights, which POV-Ray cannot reproduce: left out, 7 runs.
TEST(CommandRenderer, AttributionRunsAreAtMostTwiceTheLightsPlusTen) {
    for (const auto& entry : std::filesystem::directory_iterator(kSource / "scenes")) {
        if (entry.path().extension() != ".json") continue;
        const Scene scene = load_scene(entry.path());
        EXPECT_GE(attribution_runs(scene), scene.lights.size()) << entry.path();
        EXPECT_LE(attribution_runs(scene), 2 * scene.lights.size() + 10) << entry.path();
    }
    const Scene colored = load_scene(kSource / "scenes" / "complete-colored.json");
    EXPECT_EQ(attribution_runs(colored), 10u);
    const auto povray = [](const Scene& s) {
        try {
            reference_renderer_kind("povray").require_exact(s);
            return true;
        } catch (const std::exception&) {
            return false;
        }
    };
    EXPECT_EQ(attribution_runs(colored, povray), 7u);
}

TEST(CommandRenderer, TheTemplateNeedsBothPlaceholders) {
    EXPECT_THROW(validate_command_template("render {scene}"), std::invalid_argument);
    EXPECT_THROW(validate_command_template("render -o {out}"), std::invalid_argument);
    EXPECT_NO_THROW(validate_command_template("render {scene} -o {out}"));
}

}  // namespace
}  // namespace cc
