#include "app/refs_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "app/exit_codes.h"
#include "harness/common/progress.h"
#include "harness/compare/compare.h"
#include "harness/references/povray_renderer.h"  // RendererFailure
#include "harness/references/reference_renderer.h"
#include "harness/references/suite.h"
#include "harness/store/reference_store.h"

namespace cc::app {
namespace {

struct RefsArgs {
    std::vector<std::string> renderers;  // empty: every renderer a scene declares
    std::vector<std::string> scenes;
    std::string scenes_dir = "scenes";
    std::string references = "references";
    std::string povray = "povray";
    std::string blender = "blender";
    int timeout = 300;
    int jobs = 0;
    bool check = false;
    bool force = false;
};

// What one renderer's pass did, for the summary line.
struct Tally {
    int written = 0, unchanged = 0, reproduced = 0, drifted = 0, failed = 0;
};

// The inputs a reference depends on: when all match, regeneration is skipped.
bool unchanged(const nlohmann::json& old, const nlohmann::json& fresh_key) {
    for (const auto& [key, value] : fresh_key.items()) {
        if (!old.contains(key) || old[key] != value) return false;
    }
    return true;
}

// One renderer's share of the run: the scenes that declare it, and what to do with each.
struct RendererPass {
    const ReferenceRendererKind* kind = nullptr;
    std::unique_ptr<ReferenceRenderer> renderer;
    std::vector<const Scene*> todo;  // to render
    // --check: the reference each re-render is held to and, for a statistical one, its first
    // run's image, which is what the re-render is compared with
    std::vector<Reference> committed;
    std::vector<std::optional<Image>> committed_first_run;
    Tally tally;
};

void report_failure(const std::string& scene, const std::string& renderer, const std::string& why,
                    Tally& tally) {
    std::fprintf(stderr, "%s (%s): %s\n", scene.c_str(), renderer.c_str(), why.c_str());
    ++tally.failed;
}

// Decides what `pass` renders: every declaring scene for --check (those with a committed
// reference), and for regeneration those whose inputs changed (all with --force).
void plan(RendererPass& pass, const std::vector<const Scene*>& scenes, const RefsArgs& args) {
    const std::string name(pass.kind->name);
    nlohmann::json inputs;
    try {
        inputs = pass.renderer->inputs();
    } catch (const RendererFailure& e) {
        for (const Scene* s : scenes) {
            report_failure(scene_name(s->source), name, e.what(), pass.tally);
        }
        return;
    }
    for (const Scene* s : scenes) {
        const Scene& scene = *s;
        const ReferencePaths paths =
            reference_paths(args.references, name, scene_name(scene.source));
        if (args.check) {
            std::optional<Reference> committed = read_reference(paths);
            if (!committed) {
                report_failure(scene_name(scene.source), name,
                               "no committed reference at " + paths.image.string() +
                                   "; run: crosscheck refs " + scene.source.string(),
                               pass.tally);
                continue;
            }
            std::optional<Image> first_run;
            if (committed->provenance.value("statistical", false)) {
                try {
                    first_run = read_first_run(paths, committed->provenance);
                } catch (const std::exception& e) {
                    report_failure(scene_name(scene.source), name, e.what(), pass.tally);
                    continue;
                }
            }
            pass.todo.push_back(&scene);
            pass.committed.push_back(std::move(*committed));
            pass.committed_first_run.push_back(std::move(first_run));
            continue;
        }
        if (repair_sidecar(paths)) {
            std::printf("%s (%s): sidecar rewritten from the reference's embedded provenance\n",
                        scene_name(scene.source).c_str(), name.c_str());
        }
        nlohmann::json key = inputs;
        key["scene_sha256"] = scene.source_sha256;
        key.update(pass.renderer->scene_inputs(scene));
        const auto old = read_provenance(paths);
        if (!args.force && old && unchanged(*old, key)) {
            ++pass.tally.unchanged;
            continue;
        }
        pass.todo.push_back(&scene);
    }
}

// Drift: any difference beyond the renderer's bound, or a changed size.
void check_one(const std::string& scene, const std::string& renderer, const Image& fresh,
               const Image& committed, double bound, Tally& tally) {
    const bool same_size = fresh.width == committed.width && fresh.height == committed.height;
    if (!same_size) {
        std::printf("%s (%s): DRIFT: image size changed\n", scene.c_str(), renderer.c_str());
        ++tally.drifted;
        return;
    }
    CompareThresholds t;
    t.fail = bound;
    t.warn = bound;
    const CompareResult r = compare_images(fresh, committed, t);
    if (r.n_fail > 0) {
        std::printf("%s (%s): DRIFT: max difference %.3g at (%d, %d), %lld pixels over %.3g\n",
                    scene.c_str(), renderer.c_str(), r.max_error, r.max_x, r.max_y, r.n_fail,
                    bound);
        ++tally.drifted;
    } else {
        std::printf("%s (%s): reproduced (max difference %.3g, bound %.3g)\n", scene.c_str(),
                    renderer.c_str(), r.max_error, bound);
        ++tally.reproduced;
    }
}

void run_pass(RendererPass& pass, const RefsArgs& args, Progress& progress) {
    if (pass.todo.empty()) return;
    const std::string name(pass.kind->name);
    std::vector<const Reference*> held_to;
    if (args.check) {
        for (const Reference& r : pass.committed) held_to.push_back(&r);
    }
    const auto outcomes = pass.renderer->render(
        pass.todo, [&](const std::string& what) { progress.step(what); }, held_to);
    progress.done();
    for (std::size_t i = 0; i < pass.todo.size(); ++i) {
        const std::string scene = scene_name(pass.todo[i]->source);
        const ReferenceOutcome& o = outcomes[i];
        if (!o.reference) {
            report_failure(scene, name, o.failure, pass.tally);
            continue;
        }
        if (args.check) {
            // A statistical reference is checked on its first run, which is all drift_check
            // asks the renderer for.
            const std::optional<Image>& first_run = pass.committed_first_run[i];
            if (first_run && !o.reference->first_run) {
                report_failure(scene, name, "the renderer gave no first-run image", pass.tally);
                continue;
            }
            check_one(scene, name,
                      first_run ? *o.reference->first_run : o.reference->reference.image,
                      first_run ? *first_run : pass.committed[i].image,
                      pass.renderer->drift_bound(pass.committed[i]), pass.tally);
            continue;
        }
        write_rendered_reference(reference_paths(args.references, name, scene), *o.reference);
        ++pass.tally.written;
    }
}

void run_refs(const RefsArgs& args) {
    std::vector<std::filesystem::path> files;
    if (args.scenes.empty()) {
        files = list_scenes(args.scenes_dir);
    } else {
        files.assign(args.scenes.begin(), args.scenes.end());
    }
    // Validate every scene before rendering anything: bad input fails fast and writes nothing.
    std::vector<Scene> scenes;
    for (const auto& f : files) scenes.push_back(load_suite_scene(f));

    ReferenceRendererSettings settings;
    settings.povray = args.povray;
    settings.blender = args.blender;
    settings.timeout = std::chrono::seconds(args.timeout);
    settings.jobs = args.jobs;
    settings.drift_check = args.check;
    std::vector<RendererPass> passes;
    for (const auto& kind : reference_renderer_kinds()) {
        const std::string name(kind.name);
        if (!args.renderers.empty() &&
            std::find(args.renderers.begin(), args.renderers.end(), name) == args.renderers.end()) {
            continue;
        }
        // Only the scenes that declare this renderer: no other is asked or counted.
        std::vector<const Scene*> declaring;
        for (const Scene& s : scenes) {
            const auto& refs = s.meta.references;
            if (std::find(refs.begin(), refs.end(), name) != refs.end()) declaring.push_back(&s);
        }
        if (declaring.empty()) continue;
        RendererPass pass;
        pass.kind = &kind;
        pass.renderer = kind.make(settings);
        plan(pass, declaring, args);
        passes.push_back(std::move(pass));
    }

    int steps = 0;
    for (const auto& p : passes) {
        for (const Scene* s : p.todo) steps += p.renderer->steps(*s);
    }
    Progress progress(steps);
    for (auto& p : passes) run_pass(p, args, progress);

    std::string summary = args.check ? "refs --check:" : "refs:";
    bool bad = false;
    for (std::size_t i = 0; i < passes.size(); ++i) {
        const Tally& t = passes[i].tally;
        char line[160];
        if (args.check) {
            std::snprintf(line, sizeof line, " %s %d reproduced, %d drifted, %d failed",
                          std::string(passes[i].kind->name).c_str(), t.reproduced, t.drifted,
                          t.failed);
        } else {
            std::snprintf(line, sizeof line, " %s %d written, %d unchanged, %d failed",
                          std::string(passes[i].kind->name).c_str(), t.written, t.unchanged,
                          t.failed);
        }
        summary += (i > 0 ? ";" : "") + std::string(line);
        bad = bad || t.drifted > 0 || t.failed > 0;
    }
    if (passes.empty()) summary += " no scene declares a selected renderer";
    if (!args.check) summary += " (references in " + args.references + ")";
    std::printf("%s\n", summary.c_str());
    if (bad) throw ExitWith{kExitFailure};
}

}  // namespace

void add_refs_command(CLI::App& app) {
    auto args = std::make_shared<RefsArgs>();
    CLI::App* cmd = app.add_subcommand(
        "refs", "Regenerate or check the reference renders of every renderer a scene declares");
    cmd->add_option("scenes", args->scenes, "Scene files (default: every scene in --scenes-dir)");
    std::vector<std::string> names;
    for (const auto& kind : reference_renderer_kinds()) names.emplace_back(kind.name);
    cmd->add_option("--renderer", args->renderers,
                    "Only this reference renderer (repeatable; default: every renderer each "
                    "scene declares in meta.references)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->allow_extra_args(false)
        ->check(CLI::IsMember(names));
    cmd->add_option("--scenes-dir", args->scenes_dir, "Folder of the canonical scenes");
    cmd->add_option("--references", args->references, "Folder of the references");
    cmd->add_option("--povray", args->povray, "POV-Ray executable (default: povray on PATH)");
    cmd->add_option("--blender", args->blender, "Blender executable (default: blender on PATH)");
    cmd->add_option("--timeout", args->timeout, "Seconds per scene before a renderer is killed")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--jobs", args->jobs,
                    "POV-Ray processes at once (default: one per core, each with the cores left)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag(
        "--check", args->check,
        "Re-render into a temporary folder and compare with the committed references (of a "
        "statistical reference, its first seeded run)");
    cmd->add_flag("--force", args->force, "Regenerate even when the inputs are unchanged");
    cmd->callback([args] { run_refs(*args); });
}

}  // namespace cc::app
