#include "app/export_command.h"

#include <cstdio>
#include <memory>

#include "app/exit_codes.h"
#include "core/atomic_file.h"
#include "exporters/blender/blender_exporter.h"
#include "exporters/povray/povray_exporter.h"
#include "image/image_io.h"
#include "scene/scene_loader.h"

namespace cc::app {
namespace {

struct ExportArgs {
    std::string scene;
    std::string output;
    double light_scale = 1;
    int samples = 1;
    int seed = 0;
};

void run_blender_export(const ExportArgs& args) {
    const Scene scene = load_scene(args.scene);
    nlohmann::json data;
    try {
        data = export_blender(scene, {args.samples, args.seed});
    } catch (const UnsupportedFeature& e) {
        throw BadInput(args.scene + ": cannot export to Blender exactly: " + e.what());
    }
    write_text_file(args.output, data.dump(1) + "\n");
    if (scene.environment) {
        // The data names the map by a plain file name of the folder Blender runs in (the script
        // opens no other): the loaded texels are written beside the data under that name.
        const std::filesystem::path map = std::filesystem::path(args.output).parent_path() /
                                          data["environment"]["file"].get<std::string>();
        write_image(scene.environment->map, map);
        std::printf("environment map: %s\n", map.string().c_str());
    }
}

void run_povray_export(const ExportArgs& args) {
    const Scene scene = load_scene(args.scene);
    PovrayExport result;
    try {
        result = export_povray(scene, {args.light_scale});
    } catch (const UnsupportedFeature& e) {
        throw BadInput(args.scene + ": cannot export to POV-Ray exactly: " + e.what());
    }
    write_text_file(args.output, result.text);
    for (const auto& a : result.approximations) {
        std::printf("approximation: %s; relative error <= %.3g\n", a.what.c_str(),
                    a.relative_bound);
    }
}

}  // namespace

void add_export_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("export", "Write a scene for a reference renderer");
    cmd->require_subcommand(1);
    auto args = std::make_shared<ExportArgs>();
    CLI::App* pov = cmd->add_subcommand("povray", "Write an equivalent POV-Ray 3.7 scene");
    pov->add_option("scene", args->scene, "Scene file")->required();
    pov->add_option("-o,--output", args->output, "Output .pov file")->required();
    pov->add_option("--light-scale", args->light_scale,
                    "Multiply every light, the ambient light and the background by this")
        ->check(CLI::PositiveNumber);
    pov->callback([args] { run_povray_export(*args); });
    CLI::App* blender = cmd->add_subcommand(
        "blender",
        "Write the scene as data for exporters/blender/render_scene.py (Blender 3.4 Cycles)");
    blender->add_option("scene", args->scene, "Scene file")->required();
    blender->add_option("-o,--output", args->output, "Output .json data file")->required();
    blender->add_option("--samples", args->samples, "Cycles samples per pixel (default 1)")
        ->check(CLI::PositiveNumber);
    blender->add_option("--seed", args->seed, "Cycles seed (default 0)")
        ->check(CLI::NonNegativeNumber);
    blender->callback([args] { run_blender_export(*args); });
}

}  // namespace cc::app
