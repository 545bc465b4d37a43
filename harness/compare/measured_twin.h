// The measured twin of a scene with isotropic glossy lobes: each lobe replaced by a measured lobe
// reading a MERL table the engine tabulates from it (engine/merl_tabulation.h). The twin is
// cross-validated transitively against the analytic scene's references, under its tolerance, with
// the tabulation bound B as a two-sided computed bound (explained.h):
//   |E_twin − R| ≤ |E_twin − E_analytic| + |E_analytic − R| ≤ B + the tolerance,
// the first from the bound, the second the analytic scene's own check.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/integrator.h"
#include "engine/merl_tabulation.h"
#include "harness/compare/scene_check.h"

namespace cc {

// The twin's scene JSON: the analytic scene at format 4, each glossy lobe of material M replaced
// by {"measured": {"file": "tables/M.binary", "lookup": lookup, "weight": the lobe's weight}}; its
// meta keeps the description alone (the twin is compared through the analytic scene's meta).
nlohmann::json measured_twin_json(const std::filesystem::path& analytic_file,
                                  const std::string& lookup);

struct MeasuredTwin {
    Scene analytic;  // the scene the twin tabulates
    Scene measured;  // the twin, loaded from its folder
    int subdivisions = 2;

    // The per-pixel bound B of |measured − analytic|, rendered on first use: the twin with each
    // measured lobe reading the bound table of its lobe's exact tabulation (tabulation_bound)
    // with the nearest lookup, the highlight term alone, through the same rays, lights and
    // shadows.
    const Image& bound(const RenderOptions& engine = {});
    // Takes a bound computed before for the same inputs (read_twin_bound) in its place.
    void set_bound(Image b) { bound_ = std::move(b); }

  private:
    std::optional<Image> bound_;
};

// Makes the twin in `dir` (which must exist): its scene file, loaded with each glossy lobe's
// table handed to the loader in memory (LoadOptions::merl_tables, under the name the scene file
// gives it, tables/<material>.binary), not written: a table is 35 MB, and writing, hashing and
// parsing four of them costs several times their tabulation (docs/performance.md §9).
// `table_of` makes a lobe's table (tabulate, or a perturbed one for discrimination tests); the
// bound is always that of the exact tabulation, for the lookup the twin names, so a perturbed
// table shows as differences beyond it.
MeasuredTwin make_measured_twin(
    const std::filesystem::path& analytic_file, const nlohmann::json& twin_json,
    const std::filesystem::path& dir,
    const std::function<MerlTable(const Glossy&)>& table_of = [](const Glossy& g) {
        return tabulate(g);
    });

// Writes the twin's tables where its scene file names them, relative to `dir` (the twin's
// folder): the folder is then a scene that loads from its files alone.
void write_measured_twin_tables(const MeasuredTwin& twin, const std::filesystem::path& dir);

// The bound is recorded with the references, as a computed bound is: references/measured-twins/
// <scene>.exr, the bound image of the engine's default options, its provenance naming the hash
// of what it is computed from (the analytic scene file's bytes, the lookup, the subdivisions).
// `crosscheck twin-bounds` writes them and, with --check, recomputes and compares them bit for
// bit (CTest measured.twin-bounds-current), so a bound that the engine would now compute
// otherwise fails there.
std::string twin_bound_inputs_sha256(const std::filesystem::path& analytic_file,
                                     MeasuredLookup lookup, int subdivisions);
std::filesystem::path twin_bound_path(const std::filesystem::path& references,
                                      const std::string& scene_name);
// The recorded bound, or nullopt when there is none or it was computed from other inputs.
std::optional<Image> read_twin_bound(const std::filesystem::path& references,
                                     const std::filesystem::path& analytic_file,
                                     MeasuredLookup lookup, int subdivisions);
void write_twin_bound(const std::filesystem::path& references,
                      const std::filesystem::path& analytic_file, MeasuredLookup lookup,
                      int subdivisions, const Image& bound);

// The twin's bound, two-sided (explained.h): what check_measured_twin explains with.
DifferenceBound measured_twin_bound(MeasuredTwin& twin, const RenderOptions& options = {});

// The twin's image `engine` against the analytic scene's reference, under the analytic scene's
// tolerance, the tabulation bound explaining what it can (two-sided).
SceneCheck check_measured_twin(MeasuredTwin& twin, const Image& engine, const Reference& reference,
                               const RenderOptions& options = {});

}  // namespace cc
