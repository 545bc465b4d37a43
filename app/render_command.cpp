#include "app/render_command.h"

#include <cstdio>
#include <memory>
#include <regex>

#include "app/exit_codes.h"
#include "app/fault_option.h"
#include "app/image_option.h"
#include "app/number_option.h"
#include "app/watchdog.h"
#include "engine/integrator.h"
#include "harness/compare/statistical.h"  // with_seed_offset
#include "image/image_io.h"
#include "scene/ray_budget.h"
#include "scene/scene_loader.h"

namespace cc::app {
namespace {

struct RenderArgs {
    std::string scene;
    std::string output;
    int spp = 0;
    int threads = 0;
    bool no_robust = false;
    bool allow_outside = false;
    std::string without_term;
    std::string fault;        // --inject-fault
    unsigned seed = 1;        // --seed: 1 renders the scene's seeds as written
    std::string cache_bound;  // --shadow-cache-bound: where to write shadow_cache_bound's image
    double timeout = 0;       // seconds; 0: none
};

// --without-term TERM[:LIGHT]: the engine with a term (diffuse or highlight) left out for one
// light, "environment" for the environment (every light and the environment without LIGHT). A
// renderer with a known fault, for the worked example of docs/testing-your-renderer.md.
FaultInjection without_term(const std::string& spec) {
    FaultInjection f;
    if (spec.empty()) return f;
    static const std::regex form(R"((diffuse|highlight)(:(.+))?)");
    std::smatch m;
    if (!std::regex_match(spec, m, form)) {
        throw BadInput("--without-term " + spec + ": expected diffuse|highlight[:LIGHT]");
    }
    f.kind = FaultInjection::Kind::kScaleTerm;
    f.term = m[1] == "diffuse" ? kTermDiffuse : kTermGlossy;
    f.light = m[3];
    f.factor = 0;
    return f;
}

void run_render(const RenderArgs& args) {
    Watchdog watchdog(args.timeout, "render " + args.scene);
    LoadOptions load;
    load.allow_paths_outside_scene_dir = args.allow_outside;
    if (!args.without_term.empty() && !args.fault.empty()) {
        throw BadInput("--without-term and --inject-fault: give one fault at a time");
    }
    // Run `seed` of a seeded estimate: every sampled seed + seed − 1, so that seeds 1..8 are the
    // engine's own seeded runs (harness/compare/statistical.h).
    const Scene scene = with_seed_offset(load_scene(args.scene, load), args.seed - 1);
    // The loader held the scene's own supersampling to the cost bound; --spp replaces it.
    if (args.spp > 0) require_within_ray_budget(scene, args.spp);
    RenderOptions options;
    options.supersampling = args.spp;
    options.threads = args.threads;
    options.embree.robust = !args.no_robust;
    options.fault = args.fault.empty() ? without_term(args.without_term) : parse_fault(args.fault);
    RenderStats stats;
    const Image image = render(scene, options, &stats);
    Image cache_bound;
    if (!args.cache_bound.empty()) cache_bound = shadow_cache_bound(scene, options);
    watchdog.disarm();
    const int n = args.spp > 0 ? args.spp : scene.image.supersampling;
    write_image(image, args.output,
                {{"crosscheck:version", CROSSCHECK_VERSION},
                 {"crosscheck:scene", scene.source.filename().string()},
                 {"crosscheck:scene_sha256", scene.source_sha256},
                 {"crosscheck:settings", "supersampling=" + std::to_string(n) +
                                             " robust=" + (options.embree.robust ? "on" : "off")}},
                // Uncompressed: ZIP would take longer than the render (image_io.h).
                {.exr = ExrCompression::kNone});
    if (!args.cache_bound.empty()) {
        write_image(cache_bound, args.cache_bound,
                    {{"crosscheck:version", CROSSCHECK_VERSION},
                     {"crosscheck:scene", scene.source.filename().string()},
                     {"crosscheck:content", "shadow_cache_bound (engine/integrator.h)"}},
                    {.exr = ExrCompression::kNone});
    }
    const double mrays =
        stats.seconds > 0 ? static_cast<double>(stats.total_rays()) / stats.seconds / 1e6 : 0;
    std::printf(
        "%s: %dx%d, %dx%d rays/pixel, build %.3f s, render %.3f s, %llu rays "
        "(%llu primary, %llu shadow, %llu reflection), %.1f Mrays/s -> %s\n",
        args.scene.c_str(), image.width, image.height, n, n, stats.build_seconds, stats.seconds,
        static_cast<unsigned long long>(stats.total_rays()),
        static_cast<unsigned long long>(stats.primary_rays),
        static_cast<unsigned long long>(stats.shadow_rays),
        static_cast<unsigned long long>(stats.reflection_rays), mrays, args.output.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene file with the engine");
    cmd->add_option("scene", args->scene, "Scene file (JSON, see docs/scene-format.md)")
        ->required();
    cmd->add_option("-o,--output", args->output,
                    "Output image: .exr (linear float, uncompressed) or .png (sRGB 8-bit)")
        ->required()
        ->check(writable_image());
    cmd->add_option("--spp", args->spp, "Override the scene's supersampling: N×N rays per pixel")
        ->check(CLI::Range(1, 16));
    cmd->add_option("--threads", args->threads, "Worker threads (default: every core)")
        ->check(CLI::Range(1, 1024));
    cmd->add_flag("--no-robust", args->no_robust, "Build the Embree scene without ROBUST");
    cmd->add_flag("--allow-outside-paths", args->allow_outside,
                  "Allow mesh files outside the scene's folder");
    cmd->add_option("--without-term", args->without_term,
                    "Testing aid: leave out a term (diffuse|highlight[:LIGHT], LIGHT a light's "
                    "name or environment for the environment; every light without LIGHT), a "
                    "renderer with a known fault");
    cmd->add_option("--inject-fault", args->fault,
                    "Testing aid: break the engine on purpose (unclamped-n-dot-l, or "
                    "scale:diffuse|highlight:LIGHT:FACTOR, LIGHT a light's name, environment for "
                    "the environment or * for all), as report --inject-fault does");
    cmd->add_option("--seed", args->seed,
                    "Run S of a seeded estimate: every sampled light's, the environment's and the "
                    "paths' seed + S - 1 (default 1: the scene's seeds); distinct seeds give "
                    "independent images, for check/report --renderer-command '... --seed {seed}'")
        ->check(CLI::Range(1u, 1u << 30));
    cmd->add_option("--shadow-cache-bound", args->cache_bound,
                    "Also write, per pixel, how much darker POV-Ray's image may be where its "
                    "last-occluder shadow cache can block a shadow ray (linear EXR)")
        ->check(writable_image());
    cmd->add_option("--timeout", args->timeout,
                    "Give up after S seconds (exit 1, nothing written); default: no limit")
        ->check(finite_number(1e-3));
    cmd->callback([args] { run_render(*args); });
}

}  // namespace cc::app
