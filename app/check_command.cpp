#include "app/check_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "app/exit_codes.h"
#include "app/image_option.h"
#include "app/print_compare.h"
#include "app/renderer_command_option.h"
#include "engine/integrator.h"
#include "harness/compare/scene_check.h"
#include "harness/compare/statistical.h"
#include "harness/references/blender_renderer.h"
#include "harness/references/command_estimate.h"
#include "harness/references/command_renderer.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "harness/references/suite.h"
#include "harness/store/reference_store.h"
#include "image/image_io.h"

namespace cc::app {
namespace {

struct CheckArgs {
    std::string scene;
    std::string renderer;  // empty: every renderer the scene declares
    std::string references = "references";
    std::string diff;
    std::string image;             // --image: an existing image under test instead of the engine
    std::string renderer_command;  // --renderer-command: another program under test
    int timeout = 300;             // seconds, for --renderer-command
    int runs = 0;                  // --runs, for --renderer-command with {seed}; 0: 8
    HeldTolerance held;            // --tolerance-scale, for --image and --renderer-command
};

// What is under test: the engine (empty), or an image from elsewhere, named for messages, and
// the command that made it (with its seeded runs, for a statistical reference).
struct UnderTest {
    std::optional<Image> image;
    std::string name = "engine";
    std::optional<CommandRenderer> command;
};

// A sampled reference: the engine's seeded estimate, the renderer under test's seeded runs or
// one image under test (harness/references/command_estimate.h), z-tested against the reference
// with both means' variances (harness/compare/statistical.h). Returns false when it fails.
bool run_statistical_check(const CheckArgs& args, const Scene& scene, const Reference& reference,
                           const UnderTest& under_test) {
    SampledReference sampled;
    try {
        sampled.variance =
            read_variance(reference_paths(args.references, args.renderer, scene_name(scene.source)),
                          reference.provenance);
        sampled.runs = reference.provenance.value("runs", 1);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
    MeanVariance estimate;
    std::string test = "statistical, " + std::to_string(kEngineSeeds) + " engine seeds";
    if (under_test.command) {
        try {
            const CommandEstimate m =
                estimate_with_command(*under_test.command, scene.source, scene.image.width,
                                      scene.image.height, sampled, under_test.image);
            estimate = m.estimate;
            test = m.test;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: %s\n", args.scene.c_str(), e.what());
            throw ExitWith{kExitFailure};
        }
    } else if (under_test.image) {
        estimate = one_draw_estimate(*under_test.image, sampled.variance, sampled.runs);
        test = command_estimate_test(false, 1, sampled.runs);
    } else {
        estimate = seeded_engine_estimate(scene);
    }
    if (estimate.mean.width != reference.image.width ||
        estimate.mean.height != reference.image.height) {
        throw BadInput(scene.source.string() + ": the reference's size differs; regenerate it");
    }
    const ZTestResult r =
        z_test(estimate.mean, estimate.variance, reference.image, sampled.variance);
    std::printf("%s vs %s (%s): %s\n", scene_name(scene.source).c_str(), args.renderer.c_str(),
                test.c_str(), r.summary().c_str());
    return r.pass();
}

// The image under test against one renderer's reference; returns false when the comparison
// fails.
bool check_renderer(const CheckArgs& args, const Scene& scene, const UnderTest& under_test) {
    const std::string name = scene_name(scene.source);
    std::optional<Reference> reference;
    try {
        reference = read_reference(reference_paths(args.references, args.renderer, name));
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
    if (!reference) {
        throw BadInput(name + ": no " + args.renderer + " reference in " + args.references +
                       "; run: crosscheck refs --renderer " + args.renderer + " " + args.scene);
    }
    if (reference->provenance.value("statistical", false)) {
        return run_statistical_check(args, scene, *reference, under_test);
    }
    const Image engine = under_test.image ? *under_test.image : render(scene);
    // An image under test is held to the scene's tolerance or to the stated looser one.
    const Scene held = under_test.image ? held_to(scene, args.held) : scene;
    SceneCheck c;
    try {
        c = check_against(held, engine, *reference, known_bound(scene, args.renderer));
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
    std::printf("%s vs %s (%s; tolerance: %s)\n", name.c_str(), args.renderer.c_str(),
                under_test.name.c_str(), held.meta.tolerance->reason.c_str());
    if (c.explained.pixels > 0) {
        std::printf(
            "  %lld pixels over fail explained by %s (largest error %g), left out of the "
            "figures below\n",
            c.explained.pixels, c.explained.by.c_str(), c.explained.max_error);
    }
    print_compare(c.result, c.thresholds, engine, reference->image);
    if (!args.diff.empty()) {
        write_difference_map(engine, reference->image, c.thresholds.fail * 4, args.diff);
    }
    return c.result.verdict != Verdict::kFail;
}

void run_check(const CheckArgs& args) {
    const Scene scene = load_suite_scene(args.scene);
    const auto& declared = scene.meta.references;
    if (!args.renderer.empty() &&
        std::find(declared.begin(), declared.end(), args.renderer) == declared.end()) {
        throw BadInput(args.scene + ": /meta/references does not name \"" + args.renderer +
                       "\"; the scene is not compared with it");
    }
    if (declared.empty()) {
        throw BadInput(args.scene +
                       ": /meta: no tolerance and references; nothing to check against");
    }
    if (args.runs != 0 && args.renderer_command.empty()) {
        throw BadInput("--runs " + std::to_string(args.runs) + ": only with --renderer-command");
    }
    held_tolerance(args.held);
    if (args.held.loosened() && args.renderer_command.empty() && args.image.empty()) {
        throw BadInput(
            "--tolerance-scale: only with --image or --renderer-command (the engine "
            "is held to the scene's tolerance)");
    }
    UnderTest under_test;
    if (!args.image.empty()) {
        // The header is checked against the scene's size before any pixel is decoded.
        const int width = scene.image.width, height = scene.image.height;
        try {
            under_test.image = read_image(args.image, ImageLimits::exactly(width, height));
        } catch (const ImageSizeMismatch& e) {
            throw BadInput(args.image + ": the image under test is " + std::to_string(e.width) +
                           "x" + std::to_string(e.height) + ", the scene's image (" + args.scene +
                           " /image) is " + std::to_string(width) + "x" + std::to_string(height) +
                           "; check an image rendered at the scene's size");
        } catch (const NonFinitePixel& e) {
            // Not bad input: the renderer under test made a value no reference can match.
            std::printf("%s: the image under test fails: %s\n", args.scene.c_str(), e.what());
            throw ExitWith{kExitFailure};
        } catch (const std::exception& e) {
            throw BadInput(e.what());
        }
        under_test.name = args.image;
    } else if (!args.renderer_command.empty()) {
        // A renderer under test that fails is the check's failure (exit 1), with its stderr.
        // One that declines the scene is neither: exit 3, as it did, with its reason.
        under_test.command = CommandRenderer{args.renderer_command,
                                             std::chrono::seconds(args.timeout),
                                             {args.references},
                                             seeded_runs(args.renderer_command, args.runs)};
        try {
            under_test.image = render_with_command(*under_test.command, args.scene,
                                                   scene.image.width, scene.image.height);
        } catch (const RendererFailure& e) {
            std::fprintf(stderr, "%s: %s\n", args.scene.c_str(), e.what());
            throw ExitWith{kExitFailure};
        } catch (const RendererNotSupported& e) {
            std::printf("%s: not supported by the renderer under test: %s\n", args.scene.c_str(),
                        e.what());
            throw ExitWith{kExitNotSupported};
        }
        under_test.name = "the renderer under test";
    }
    const bool several = args.renderer.empty() && declared.size() > 1;
    bool pass = true;
    for (const auto& r : declared) {
        if (!args.renderer.empty() && r != args.renderer) continue;
        CheckArgs one = args;
        one.renderer = r;
        if (several && !args.diff.empty()) {  // one heat map per renderer: OUT.<renderer>.png
            std::filesystem::path diff = args.diff;
            diff.replace_filename(diff.stem().string() + "." + r + diff.extension().string());
            one.diff = diff.string();
        }
        pass = check_renderer(one, scene, under_test) && pass;
    }
    if (!pass) throw ExitWith{kExitFailure};
}

}  // namespace

void add_check_command(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand(
        "check", "Render a scene and compare it with its reference under the scene's tolerance");
    cmd->add_option("scene", args->scene, "Scene file")->required();
    cmd->add_option("--renderer", args->renderer,
                    "Only this reference renderer (default: every one the scene declares)")
        ->check(CLI::IsMember({"povray", "blender"}));
    cmd->add_option("--references", args->references, "Folder of the references");
    cmd->add_option("--diff", args->diff,
                    "Write a heat map of |engine - reference| (OUT.<renderer>.png for each of "
                    "several renderers)")
        ->check(writable_image());
    auto* image = cmd->add_option("--image", args->image,
                                  "Check this image (linear float EXR) instead of the engine's "
                                  "render: for renderers that cannot be run from a command line");
    cmd->add_option(
           "--renderer-command", args->renderer_command,
           "Check another renderer: CMD with {scene} (the scene file) and {out} (the "
           "EXR it must write), run confined in a fresh folder; its exit status 3 declines the "
           "scene (not supported: exit 3)")
        ->excludes(image)
        ->check(renderer_command_template());
    cmd->add_option("--timeout", args->timeout, "Seconds before --renderer-command is killed")
        ->check(CLI::PositiveNumber);
    add_runs_option(*cmd, args->runs);
    add_tolerance_options(*cmd, args->held);
    cmd->callback([args] { run_check(*args); });
}

}  // namespace cc::app
