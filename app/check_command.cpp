#include "app/check_command.h"

#include <cstdio>
#include <memory>

#include "app/exit_codes.h"
#include "app/image_option.h"
#include "app/print_compare.h"
#include "engine/integrator.h"
#include "engine/scene_loader.h"
#include "harness/blender_renderer.h"
#include "harness/reference_store.h"
#include "harness/scene_check.h"
#include "harness/statistical.h"
#include "harness/suite.h"

namespace cc::app {
namespace {

struct CheckArgs {
    std::string scene;
    std::string renderer = "povray";
    std::string references = "references";
    std::string diff;
};

// A sampled reference (harness/statistical.h): the engine renders the scene with
// kEngineRuns seeds (each rect_area light's seed + 0..kEngineRuns−1), and the mean of those
// renders is z-tested against the reference with both means' variances.
constexpr int kEngineRuns = 8;

void run_statistical_check(const CheckArgs& args, const Scene& scene, const Reference& reference) {
    Image variance;
    try {
        variance =
            read_variance(reference_paths(args.references, args.renderer, scene_name(scene.source)),
                          reference.provenance);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
    std::vector<Image> renders;
    for (int run = 0; run < kEngineRuns; ++run) {
        Scene s = scene;
        for (Light& l : s.lights) {
            if (auto* r = std::get_if<RectAreaLight>(&l.kind))
                r->seed += static_cast<unsigned>(run);
        }
        renders.push_back(render(s));
    }
    const MeanVariance engine = mean_and_variance(renders);
    if (engine.mean.width != reference.image.width ||
        engine.mean.height != reference.image.height) {
        throw BadInput(scene.source.string() + ": the reference's size differs; regenerate it");
    }
    const ZTestResult r = z_test(engine.mean, engine.variance, reference.image, variance);
    std::printf("%s vs %s (statistical, %d engine seeds): %s\n", scene_name(scene.source).c_str(),
                args.renderer.c_str(), kEngineRuns, r.summary().c_str());
    if (!r.pass()) throw ExitWith{kExitFailure};
}

void run_check(const CheckArgs& args) {
    const Scene scene = load_scene(args.scene);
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
        run_statistical_check(args, scene, *reference);
        return;
    }
    const Image engine = render(scene);
    SceneCheck c;
    try {
        c = check_against(scene, engine, *reference);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
    std::printf("%s vs %s (tolerance: %s)\n", name.c_str(), args.renderer.c_str(),
                scene.meta.tolerance->reason.c_str());
    print_compare(c.result, c.thresholds, engine, reference->image);
    if (!args.diff.empty()) {
        write_difference_map(engine, reference->image, c.thresholds.fail * 4, args.diff);
    }
    if (c.result.verdict == Verdict::kFail) throw ExitWith{kExitFailure};
}

}  // namespace

void add_check_command(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand(
        "check", "Render a scene and compare it with its reference under the scene's tolerance");
    cmd->add_option("scene", args->scene, "Scene file")->required();
    cmd->add_option("--renderer", args->renderer, "Reference renderer")
        ->check(CLI::IsMember({"povray", "blender"}));
    cmd->add_option("--references", args->references, "Folder of the references");
    cmd->add_option("--diff", args->diff, "Write a heat map of |engine - reference|")
        ->check(writable_image());
    cmd->callback([args] { run_check(*args); });
}

}  // namespace cc::app
