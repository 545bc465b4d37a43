#include "harness/compare/measured_twin.h"

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "harness/store/reference_store.h"
#include "scene/scene_loader.h"

namespace cc {

nlohmann::json measured_twin_json(const std::filesystem::path& analytic_file,
                                  const std::string& lookup) {
    nlohmann::json j = nlohmann::json::parse(read_file_bytes(analytic_file));
    j["crosscheck_scene"] = 4;
    j["meta"] = {{"description", "the measured twin of " + analytic_file.stem().string() +
                                     ": each glossy lobe read from a MERL table of itself (" +
                                     lookup + " lookup)"}};
    for (auto& [name, m] : j["materials"].items()) {
        if (!m.contains("glossy")) continue;
        m["measured"] = {{"file", "tables/" + name + ".binary"},
                         {"lookup", lookup},
                         {"weight", m["glossy"]["weight"]}};
        m.erase("glossy");
    }
    return j;
}

const Image& MeasuredTwin::bound(const RenderOptions& engine) {
    if (!bound_) {
        Scene s = measured;
        for (std::size_t i = 0; i < s.materials.size(); ++i) {
            auto& me = s.materials[i].measured;
            if (!me) continue;
            const Glossy& g = *analytic.materials[i].glossy;
            me->table = std::make_shared<const MerlTable>(
                tabulation_bound(g, tabulate(g), me->lookup, subdivisions));
            me->lookup = MeasuredLookup::kNearest;
        }
        RenderOptions o = engine;
        o.terms = kTermGlossy;
        bound_ = render(s, o);
    }
    return *bound_;
}

MeasuredTwin make_measured_twin(const std::filesystem::path& analytic_file,
                                const nlohmann::json& twin_json, const std::filesystem::path& dir,
                                const std::function<MerlTable(const Glossy&)>& table_of) {
    MeasuredTwin twin;
    twin.analytic = load_scene(analytic_file);
    LoadOptions tables;
    for (const Material& m : twin.analytic.materials) {
        if (m.glossy) {
            tables.merl_tables["tables/" + m.name + ".binary"] =
                std::make_shared<const MerlTable>(table_of(*m.glossy));
        }
    }
    const std::filesystem::path file = dir / analytic_file.filename();
    write_text_file(file, twin_json.dump(2));
    twin.measured = load_scene(file, tables);
    return twin;
}

void write_measured_twin_tables(const MeasuredTwin& twin, const std::filesystem::path& dir) {
    for (const Material& m : twin.measured.materials) {
        if (!m.measured) continue;
        std::filesystem::create_directories((dir / m.measured->file).parent_path());
        write_merl_table(*m.measured->table, dir / m.measured->file);
    }
}

std::string twin_bound_inputs_sha256(const std::filesystem::path& analytic_file,
                                     MeasuredLookup lookup, int subdivisions) {
    return sha256_hex(read_file_bytes(analytic_file) + "\nlookup " + measured_lookup_name(lookup) +
                      "\nsubdivisions " + std::to_string(subdivisions));
}

namespace {
constexpr const char* kTwinBounds = "measured-twins";
}

std::filesystem::path twin_bound_path(const std::filesystem::path& references,
                                      const std::string& scene_name) {
    return reference_paths(references, kTwinBounds, scene_name).image;
}

std::optional<Image> read_twin_bound(const std::filesystem::path& references,
                                     const std::filesystem::path& analytic_file,
                                     MeasuredLookup lookup, int subdivisions) {
    auto recorded =
        read_reference(reference_paths(references, kTwinBounds, analytic_file.stem().string()));
    if (!recorded || recorded->provenance.value("inputs_sha256", "") !=
                         twin_bound_inputs_sha256(analytic_file, lookup, subdivisions)) {
        return std::nullopt;
    }
    return std::move(recorded->image);
}

void write_twin_bound(const std::filesystem::path& references,
                      const std::filesystem::path& analytic_file, MeasuredLookup lookup,
                      int subdivisions, const Image& bound) {
    const ReferencePaths paths =
        reference_paths(references, kTwinBounds, analytic_file.stem().string());
    std::filesystem::create_directories(paths.image.parent_path());
    write_reference(
        paths, {bound,
                {{"what",
                  "the tabulation bound of the scene's measured twin, the "
                  "engine's default options (harness/compare/measured_twin.h)"},
                 {"scene", analytic_file.stem().string()},
                 {"lookup", measured_lookup_name(lookup)},
                 {"subdivisions", subdivisions},
                 {"inputs_sha256", twin_bound_inputs_sha256(analytic_file, lookup, subdivisions)},
                 {"crosscheck_version", CROSSCHECK_VERSION}}});
}

DifferenceBound measured_twin_bound(MeasuredTwin& twin, const RenderOptions& options) {
    return [&twin, options] {
        return ComputedBound{twin.bound(options), true, "the tabulation bound"};
    };
}

SceneCheck check_measured_twin(MeasuredTwin& twin, const Image& engine, const Reference& reference,
                               const RenderOptions& options) {
    return check_against(twin.analytic, engine, reference, measured_twin_bound(twin, options));
}

}  // namespace cc
