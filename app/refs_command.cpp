#include "app/refs_command.h"

#include <cstdio>
#include <memory>

#include "app/exit_codes.h"
#include "engine/scene_loader.h"
#include "exporters/blender/blender_exporter.h"
#include "exporters/povray/povray_exporter.h"
#include "harness/blender_renderer.h"
#include "harness/compare.h"
#include "harness/povray_renderer.h"
#include "harness/progress.h"
#include "harness/reference_store.h"
#include "harness/suite.h"

namespace cc::app {
namespace {

struct RefsArgs {
    std::string renderer = "povray";
    std::vector<std::string> scenes;
    std::string scenes_dir = "scenes";
    std::string references = "references";
    std::string povray = "povray";
    std::string blender = "blender";
    int timeout = 300;
    bool check = false;
    bool force = false;
};

// The inputs a reference depends on: when all match, regeneration is skipped.
bool unchanged(const nlohmann::json& old, const nlohmann::json& fresh_key) {
    for (const auto& [key, value] : fresh_key.items()) {
        if (!old.contains(key) || old[key] != value) return false;
    }
    return true;
}

void run_blender_refs(const RefsArgs& args, const std::vector<Scene>& scenes);

void run_refs(const RefsArgs& args) {
    std::vector<std::filesystem::path> files;
    if (args.scenes.empty()) {
        files = list_scenes(args.scenes_dir);
    } else {
        files.assign(args.scenes.begin(), args.scenes.end());
    }
    // Validate every scene before rendering anything: bad input fails fast and writes nothing.
    std::vector<Scene> scenes;
    for (const auto& f : files) scenes.push_back(load_scene(f));
    if (args.renderer == "blender") {
        run_blender_refs(args, scenes);
        return;
    }

    PovrayOptions options;
    options.executable = args.povray;
    options.timeout = std::chrono::seconds(args.timeout);
    const std::string version = povray_version(options);

    Progress progress(static_cast<int>(scenes.size()));
    int written = 0, skipped = 0, drifted = 0, failed = 0;
    for (const Scene& scene : scenes) {
        const std::string name = scene_name(scene.source);
        const ReferencePaths paths = reference_paths(args.references, args.renderer, name);
        progress.step(name + ": povray");
        const nlohmann::json key = {{"renderer_version", version},
                                    {"scene_sha256", scene.source_sha256},
                                    {"exporter_version", kPovrayExporterVersion}};
        try {
            if (args.check) {
                const auto committed = read_reference(paths);
                if (!committed) {
                    progress.done();
                    std::printf("%s: no committed reference at %s\n", name.c_str(),
                                paths.image.c_str());
                    ++failed;
                    continue;
                }
                const Reference fresh = render_povray_reference(scene, options);
                // Drift: any difference beyond one encoding step of the committed reference.
                const double step = committed->provenance.value("encoding_step", 0.0);
                CompareThresholds t;
                t.fail = step;
                t.warn = step;
                const bool same_size = fresh.image.width == committed->image.width &&
                                       fresh.image.height == committed->image.height;
                const CompareResult r =
                    same_size ? compare_images(fresh.image, committed->image, t) : CompareResult{};
                progress.done();
                if (!same_size || r.n_fail > 0) {
                    std::printf("%s: DRIFT: %s\n", name.c_str(),
                                same_size
                                    ? ("max difference " + std::to_string(r.max_error) + " at (" +
                                       std::to_string(r.max_x) + ", " + std::to_string(r.max_y) +
                                       "), " + std::to_string(r.n_fail) + " pixels over one step " +
                                       std::to_string(step))
                                          .c_str()
                                    : "image size changed");
                    ++drifted;
                } else {
                    std::printf("%s: reproduced (max difference %.3g, step %.3g)\n", name.c_str(),
                                r.max_error, step);
                }
                continue;
            }
            if (repair_sidecar(paths)) {
                progress.done();
                std::printf("%s: sidecar rewritten from the reference's embedded provenance\n",
                            name.c_str());
            }
            const auto old = read_provenance(paths);
            if (!args.force && old && unchanged(*old, key)) {
                ++skipped;
                continue;
            }
            Reference ref = render_povray_reference(scene, options);
            write_reference(paths, ref);
            ++written;
        } catch (const UnsupportedFeature& e) {
            progress.done();
            std::fprintf(stderr, "%s: cannot export to POV-Ray exactly: %s\n", name.c_str(),
                         e.what());
            ++failed;
        } catch (const RendererFailure& e) {
            progress.done();
            std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
            ++failed;
        }
    }
    progress.done();
    if (args.check) {
        std::printf("refs --check: %zu scene(s), %d drifted, %d failed\n", scenes.size(), drifted,
                    failed);
    } else {
        std::printf("refs: %d written, %d unchanged, %d failed (references in %s/%s)\n", written,
                    skipped, failed, args.references.c_str(), args.renderer.c_str());
    }
    if (drifted > 0 || failed > 0) throw ExitWith{kExitFailure};
}

// The Blender references: same rules as POV-Ray's (skip when the inputs are unchanged, --check
// re-renders into a temporary folder), the inputs including the render script's hash. A scene
// Blender cannot reproduce exactly is reported when named explicitly, and skipped silently when
// the whole folder is processed (it is a POV-Ray-only scene).
void run_blender_refs(const RefsArgs& args, const std::vector<Scene>& scenes) {
    BlenderOptions options;
    options.executable = args.blender;
    options.timeout = std::chrono::seconds(args.timeout);
    const std::string version = blender_version(options);
    const std::string script = blender_script_sha256(options);
    Progress progress(static_cast<int>(scenes.size()));
    int written = 0, skipped = 0, drifted = 0, failed = 0, refused = 0;
    for (const Scene& scene : scenes) {
        const std::string name = scene_name(scene.source);
        const ReferencePaths paths = reference_paths(args.references, "blender", name);
        try {
            export_blender(scene);
        } catch (const UnsupportedFeature& e) {
            if (!args.scenes.empty()) {
                progress.done();
                std::fprintf(stderr, "%s: cannot export to Blender exactly: %s\n", name.c_str(),
                             e.what());
                ++failed;
            } else {
                ++refused;
            }
            continue;
        }
        progress.step(name + ": blender");
        const nlohmann::json key = {{"renderer_version", version},
                                    {"scene_sha256", scene.source_sha256},
                                    {"exporter_version", kBlenderExporterVersion},
                                    {"script_sha256", script}};
        try {
            if (args.check) {
                const auto committed = read_reference(paths);
                if (!committed) {
                    progress.done();
                    std::printf("%s: no committed reference at %s\n", name.c_str(),
                                paths.image.c_str());
                    ++failed;
                    continue;
                }
                const BlenderReference fresh = render_blender_reference(scene, options);
                // Cycles is deterministic for a given seed (conventions §2): a re-render must
                // reproduce the committed image to within float rounding of the sum, 1e-6 of
                // the maximum, far below the encoding step.
                const double bound = 1e-6 * max_value(committed->image);
                CompareThresholds t;
                t.fail = bound;
                t.warn = bound;
                const bool same_size = fresh.reference.image.width == committed->image.width &&
                                       fresh.reference.image.height == committed->image.height;
                const CompareResult r =
                    same_size ? compare_images(fresh.reference.image, committed->image, t)
                              : CompareResult{};
                progress.done();
                if (!same_size || r.n_fail > 0) {
                    std::printf("%s: DRIFT: max difference %.3g, %lld pixels over %.3g\n",
                                name.c_str(), r.max_error, r.n_fail, bound);
                    ++drifted;
                } else {
                    std::printf("%s: reproduced (max difference %.3g, bound %.3g)\n", name.c_str(),
                                r.max_error, bound);
                }
                continue;
            }
            if (repair_sidecar(paths)) {
                progress.done();
                std::printf("%s: sidecar rewritten from the reference's embedded provenance\n",
                            name.c_str());
            }
            const auto old = read_provenance(paths);
            if (!args.force && old && unchanged(*old, key)) {
                ++skipped;
                continue;
            }
            write_blender_reference(paths, render_blender_reference(scene, options));
            ++written;
        } catch (const RendererFailure& e) {
            progress.done();
            std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
            ++failed;
        }
    }
    progress.done();
    if (args.check) {
        std::printf("refs --check --renderer blender: %zu scene(s), %d drifted, %d failed\n",
                    scenes.size() - static_cast<std::size_t>(refused), drifted, failed);
    } else {
        std::printf(
            "refs: %d written, %d unchanged, %d failed, %d not expressible in Blender "
            "(references in %s/blender)\n",
            written, skipped, failed, refused, args.references.c_str());
    }
    if (drifted > 0 || failed > 0) throw ExitWith{kExitFailure};
}

}  // namespace

void add_refs_command(CLI::App& app) {
    auto args = std::make_shared<RefsArgs>();
    CLI::App* cmd = app.add_subcommand("refs", "Regenerate or check reference renders");
    cmd->add_option("scenes", args->scenes, "Scene files (default: every scene in --scenes-dir)");
    cmd->add_option("--renderer", args->renderer, "Reference renderer")
        ->check(CLI::IsMember({"povray", "blender"}));
    cmd->add_option("--scenes-dir", args->scenes_dir, "Folder of the canonical scenes");
    cmd->add_option("--references", args->references, "Folder of the references");
    cmd->add_option("--povray", args->povray, "POV-Ray executable (default: povray on PATH)");
    cmd->add_option("--blender", args->blender, "Blender executable (default: blender on PATH)");
    cmd->add_option("--timeout", args->timeout, "Seconds before a renderer is killed")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--check", args->check,
                  "Re-render into a temporary folder and compare with the committed references");
    cmd->add_flag("--force", args->force, "Regenerate even when the inputs are unchanged");
    cmd->callback([args] { run_refs(*args); });
}

}  // namespace cc::app
