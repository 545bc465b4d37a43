#include "harness/compare/measured_twin.h"

#include "core/atomic_file.h"
#include "core/sha256.h"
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
    std::filesystem::create_directories(dir / "tables");
    for (const Material& m : twin.analytic.materials) {
        if (m.glossy) write_merl_table(table_of(*m.glossy), dir / "tables" / (m.name + ".binary"));
    }
    const std::filesystem::path file = dir / analytic_file.filename();
    write_text_file(file, twin_json.dump(2));
    twin.measured = load_scene(file);
    return twin;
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
