// Renders every selected canonical scene with the engine and compares it with every available
// reference: the rows of the report. Failing and warning rows get error attribution (which term,
// which light) and an edge/shading split of the differing pixels.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/integrator.h"
#include "harness/common/stage_clock.h"
#include "harness/compare/held_tolerance.h"
#include "harness/references/command_renderer.h"
#include "harness/references/povray_renderer.h"
#include "harness/report/entry.h"
#include "harness/report/local_global.h"

namespace cc {

// Which canonical scenes a report runs (report --profile).
enum class SceneProfile {
    kAll,
    kPhysical,  // the scenes in_physical_profile() admits (scene/physical_profile.h)
};

struct ReportOptions {
    std::filesystem::path scenes_dir = "scenes";
    std::filesystem::path references = "references";
    std::string scene_glob = "*";               // on scene names (fnmatch)
    SceneProfile profile = SceneProfile::kAll;  // of the scenes the glob selects
    std::vector<std::string> renderers;         // empty: every renderer each scene declares
    int shard_index = 1, shard_count = 1;  // this shard takes scenes i, i+n, i+2n, … (1-based)
    bool attribution = true;               // needs the reference renderer on PATH
    PovrayOptions povray;
    RenderOptions engine;  // a deliberate fault here shows what the report attributes
    // Another renderer in the engine's place (report --renderer-command), run on each scene file.
    std::optional<CommandRenderer> under_test;
    // The tolerance it is held to: the scene's, or a looser one stated with its reason
    // (report --tolerance-scale, harness/compare/held_tolerance.h).
    HeldTolerance held;
    // When set, each scene's entry of the report's local-and-global section is made with its
    // rows and kept here by scene name (the engine's own options only: no fault, every term and
    // light): its global image is the row's render and its PNG the row's, the Cycles reference's
    // PNG the Blender row's, and the local image is rendered in the scene's task. The section then
    // loads and renders none of these scenes again.
    LocalGlobalMade* local_global = nullptr;
    // Scenes worked on at once (report --jobs); 0: as many as the cores TBB may use. The rows and
    // their figures do not depend on it.
    int jobs = 0;
    // When set, each scene's time by stage is appended here (report --timings).
    std::vector<StageTimes>* stage_times = nullptr;
};

// Throws SceneError for a malformed scene (before rendering anything).
std::vector<ReportEntry> run_report(const ReportOptions& options);

}  // namespace cc
