#include "app/tabulate_command.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "app/exit_codes.h"
#include "app/number_option.h"
#include "engine/merl_tabulation.h"

namespace cc::app {
namespace {

struct TabulateArgs {
    std::string model;
    std::optional<double> roughness, alpha;
    std::string output;
    std::string bound;
    std::string lookup = "trilinear";
    int subdivisions = 2;
};

void run_tabulate(const TabulateArgs& args) {
    Glossy g;
    if (args.model == "ggx") {
        g.model = GlossyModel::kGgx;
    } else if (args.model == "beckmann") {
        g.model = GlossyModel::kBeckmann;
    } else {
        g.model = GlossyModel::kWard;
    }
    if (args.roughness.has_value() == args.alpha.has_value()) {
        throw BadInput(
            "tabulate: give exactly one of --roughness (alpha = roughness^2) and --alpha");
    }
    if (args.roughness && g.model == GlossyModel::kWard) {
        throw BadInput("tabulate: Ward's model takes --alpha");
    }
    g.roughness = args.roughness;
    g.alpha_x = g.alpha_y = args.roughness ? *args.roughness * *args.roughness : *args.alpha;
    const MerlTable table = tabulate(g);
    write_merl_table(table, args.output);
    std::printf("tabulate: %s, alpha %.17g -> %s\n", args.model.c_str(), g.alpha_x,
                args.output.c_str());
    if (!args.bound.empty()) {
        const MeasuredLookup lookup =
            args.lookup == "nearest" ? MeasuredLookup::kNearest : MeasuredLookup::kTrilinear;
        write_merl_table(tabulation_bound(g, table, lookup, args.subdivisions), args.bound);
        std::printf("tabulate: its bound for the %s lookup, %d subdivisions per cell -> %s\n",
                    args.lookup.c_str(), args.subdivisions, args.bound.c_str());
    }
}

}  // namespace

void add_tabulate_command(CLI::App& app) {
    auto args = std::make_shared<TabulateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "tabulate",
        "Write a MERL table (90x90x180, the published scales) of one of the engine's isotropic "
        "lobes, and optionally its tabulation bound (engine/merl_tabulation.h)");
    cmd->add_option("model", args->model, "ggx, beckmann or ward")
        ->required()
        ->check(CLI::IsMember({"ggx", "beckmann", "ward"}));
    cmd->add_option("--roughness", args->roughness,
                    "Blender's roughness r, alpha = r^2 (GGX and Beckmann)")
        ->check(finite_number(0, 1));
    cmd->add_option("--alpha", args->alpha, "The lobe's alpha")->check(finite_number(1e-4, 1));
    cmd->add_option("-o,--output", args->output, "The table (MERL binary)")->required();
    cmd->add_option("--bound", args->bound,
                    "Also write the tabulation bound per cell (engine/merl_tabulation.h) as a MERL "
                    "table: read with the nearest lookup, it renders the per-pixel bound");
    cmd->add_option("--lookup", args->lookup, "The lookup the bound is for")
        ->check(CLI::IsMember({"nearest", "trilinear"}));
    cmd->add_option("--subdivisions", args->subdivisions,
                    "Sub-grid intervals per cell edge for the bound")
        ->check(CLI::Range(1, 16));
    cmd->callback([args] { run_tabulate(*args); });
}

}  // namespace cc::app
