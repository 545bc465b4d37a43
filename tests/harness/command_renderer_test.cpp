// A renderer under test run as a command (harness/references/command_renderer.h): its image is read
// back; a crash, a hang, no image, an unreadable one or one of the wrong size is a RendererFailure
// with its stderr; exit status 3 declines the scene (not supported); it can write only inside its
// own work folder.
#include "harness/references/command_renderer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "engine/integrator.h"
#include "harness/attribution/attribution.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "image/image_io.h"
#include "scene/scene_loader.h"

namespace cc {
namespace {

const std::filesystem::path kSource = CROSSCHECK_SOURCE_DIR;
const std::filesystem::path kScene = kSource / "scenes" / "lambert-point.json";
const std::string kReference = (kSource / "references" / "povray" / "lambert-point.exr").string();

// lambert-point's image size.
constexpr int kWidth = 160, kHeight = 120;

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
    const Image image = render("test -f {scene} && cp '" + kReference + "' {out}");
    const Image want = read_image(kReference);
    ASSERT_EQ(image.pixels.size(), want.pixels.size());
    EXPECT_EQ(
        std::memcmp(image.pixels.data(), want.pixels.data(), want.pixels.size() * sizeof(float)),
        0);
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
    const std::string other = (kSource / "references" / "povray" / "phong-ramp.exr").string();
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

TEST(CommandRenderer, WritesOutsideItsFolderAreRefusedAndFail) {
    const auto outside = std::filesystem::temp_directory_path() / "crosscheck-command-escape";
    std::filesystem::remove(outside);
    const std::string copy = "cp '" + kReference + "' {out} # {scene}";
    for (const std::string& command : {"touch '" + outside.string() + "' && " + copy,
                                       // One that goes on after the refusal and writes a
                                       // correct image still fails.
                                       "touch '" + outside.string() + "'; " + copy}) {
        const std::string failure = failure_of(command);
        EXPECT_NE(failure.find("tried to write outside its work folder"), std::string::npos)
            << failure;
        EXPECT_NE(failure.find("Read-only file system"), std::string::npos) << failure;
        EXPECT_FALSE(std::filesystem::exists(outside));
    }
}

// The engine run as the command on the attribution variants, written as scene files, renders
// exactly what it renders of the models in process: no part carries any difference. The scenes
// between them have ambient, background, mirrors, highlights and several lights.
TEST(CommandRenderer, WrittenVariantScenesRenderAsTheirModels) {
    const CommandRenderer engine{std::string(CROSSCHECK_BINARY) + " render {scene} -o {out}"};
    for (const char* name : {"complete-colored", "mirror-recursion", "orthographic-nonsquare"}) {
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
        for (const auto* shares : {&a.by_term, &a.by_light}) {
            for (const Share& s : *shares) EXPECT_EQ(s.max_error, 0) << name << ": " << s.part;
        }
    }
}

// The runs attribution asks of a renderer under test are bounded by the scene: at most its lights
// + 8, for every canonical scene.
TEST(CommandRenderer, AttributionRunsAreAtMostTheLightsPlusEight) {
    for (const auto& entry : std::filesystem::directory_iterator(kSource / "scenes")) {
        if (entry.path().extension() != ".json") continue;
        const Scene scene = load_scene(entry.path());
        EXPECT_GE(attribution_runs(scene), scene.lights.size()) << entry.path();
        EXPECT_LE(attribution_runs(scene), scene.lights.size() + 8) << entry.path();
    }
    EXPECT_EQ(attribution_runs(load_scene(kSource / "scenes" / "complete-colored.json")), 7u);
}

TEST(CommandRenderer, TheTemplateNeedsBothPlaceholders) {
    EXPECT_THROW(validate_command_template("render {scene}"), std::invalid_argument);
    EXPECT_THROW(validate_command_template("render -o {out}"), std::invalid_argument);
    EXPECT_NO_THROW(validate_command_template("render {scene} -o {out}"));
}

}  // namespace
}  // namespace cc
