#include "app/twin_bounds_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "app/exit_codes.h"
#include "harness/common/progress.h"
#include "harness/compare/measured_twin.h"
#include "harness/process/work_dir.h"
#include "harness/references/suite.h"

namespace cc::app {
namespace {

struct TwinBoundsArgs {
    std::string scenes_dir = "scenes";
    std::string references = "references";
    bool check = false;
};

void run_twin_bounds(const TwinBoundsArgs& args) {
    std::vector<Scene> scenes;
    for (const auto& file : list_scenes(args.scenes_dir)) {
        Scene s = load_suite_scene(file);
        if (s.meta.measured_twin) scenes.push_back(std::move(s));
    }
    int written = 0, current = 0, stale = 0;
    Progress progress(static_cast<int>(scenes.size()));
    for (const Scene& scene : scenes) {
        const std::string name = scene_name(scene.source);
        progress.step("twin bound: " + name);
        const MeasuredLookup lookup = *scene.meta.measured_twin;
        const WorkDir dir("measured-twin");
        MeasuredTwin twin = make_measured_twin(
            scene.source, measured_twin_json(scene.source, measured_lookup_name(lookup)),
            dir.path());
        const Image& bound = twin.bound();
        const auto path = twin_bound_path(args.references, name);
        if (!args.check) {
            write_twin_bound(args.references, scene.source, lookup, twin.subdivisions, bound);
            std::printf("twin-bounds: %s -> %s\n", name.c_str(), path.c_str());
            ++written;
            continue;
        }
        const auto recorded =
            read_twin_bound(args.references, scene.source, lookup, twin.subdivisions);
        if (recorded && recorded->width == bound.width && recorded->height == bound.height &&
            recorded->pixels == bound.pixels) {
            ++current;
            continue;
        }
        ++stale;
        std::printf("  STALE %s: %s; run: crosscheck twin-bounds\n", name.c_str(),
                    recorded ? "the recorded bound differs from the one computed now"
                             : "no bound recorded for the scene's inputs");
    }
    if (args.check) {
        std::printf("twin-bounds --check: %d current, %d stale (%s)\n", current, stale,
                    args.references.c_str());
        if (stale > 0) throw ExitWith{kExitFailure};
    } else {
        std::printf("twin-bounds: %d written\n", written);
    }
}

}  // namespace

void add_twin_bounds_command(CLI::App& app) {
    auto args = std::make_shared<TwinBoundsArgs>();
    CLI::App* cmd = app.add_subcommand(
        "twin-bounds",
        "Compute the tabulation bound of each scene's measured twin (meta.measured_twin) and "
        "record it with the references, or check the recorded ones bit for bit");
    cmd->add_option("--scenes-dir", args->scenes_dir, "Folder of the canonical scenes");
    cmd->add_option("--references", args->references, "Folder of the references");
    cmd->add_flag("--check", args->check,
                  "Recompute and compare with the recorded bounds; exit 1 if one differs");
    cmd->callback([args] { run_twin_bounds(*args); });
}

}  // namespace cc::app
